"""The Octave back end (docs/Octave.md) against independent references: the
generated function files (``ilkc --target octave``), run by GNU Octave in its
default and ``--traditional`` (MATLAB-compatible) modes, against the compiled
C++ package (``ilkc --python``), PyKDL, and the seed's UR5 dataset; and a
lint of the MATLAB-incompatible constructs. Skipped when octave-cli is
missing (scripts/test.sh installs octave)."""
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

from conftest import CPP_ROBOTS, DATA, ROBOTS, ROOT, TOOLS, model_path, run
from kdl_chain import kdl_chain, kdl_forward
from test_python_targets import (URDF_QUERIES, configurations, max_rel,
                                 trac_ik_targets)

OCTAVE = shutil.which('octave-cli')
pytestmark = pytest.mark.skipif(
    OCTAVE is None, reason='octave-cli is not installed (the README\'s test '
    'command, scripts/test.sh, installs the Debian package octave)')

RNG = np.random.default_rng(35)
#: Configurations per robot, and how many of them are also single calls.
COUNT, SINGLE = 1000, 25


@pytest.fixture(scope='session')
def octave_dir(tmp_path_factory):
    return str(tmp_path_factory.mktemp('octave'))


def octave_package(base, name, model, query, extra=()):
    out = os.path.join(base, name)
    if not os.path.isdir(out):
        run([os.path.join(TOOLS, 'ilkc'), model, query, '--target', 'octave',
             '-o', out] + list(extra))
    return out


def signature(pkg, fn):
    """(outputs, arguments) of function file fn."""
    with open(os.path.join(pkg, fn + '.m')) as f:
        line = f.readline()
    m = re.match(r'function (?:\[(.*)\] = )?(\w+)\((.*)\)', line)
    assert m and m.group(2) == fn, line
    split = lambda s: [x.strip() for x in s.split(',') if x.strip()]
    return split(m.group(1) or ''), split(m.group(3))


def call(pkg, fn, args, traditional=False, single=0):
    """Runs fn of package pkg on args (name -> (n, N) arrays, one column per
    configuration, or (r, c, N) pages) in one Octave session: the batch,
    then the first ``single`` configurations one call each. Returns the
    outputs as flat column-major arrays: [batched outputs], [[outputs of
    call k]]."""
    outs, names = signature(pkg, fn)
    names = [a for a in names if a in args]
    lhs = '[' + ', '.join('o%d' % i for i in range(len(outs))) + ']'
    write = ''.join(" fwrite(f, o%d, 'double');" % i for i in range(len(outs)))
    one = ', '.join(('%s(:, k)' if args[a].ndim == 2 else '%s(:, :, k)') % a
                    for a in names)
    body = ('%s = %s(%s);%s\nfor k = 1:%d\n  %s = %s(%s);%s\nend' % (
        lhs, fn, ', '.join(names), write, single, lhs, fn, one, write))
    return octave_run(pkg, {a: args[a] for a in names}, body, traditional)


def unpack(flat, shapes, count, single):
    """Splits call()'s output by the outputs' per-configuration shapes:
    (batched list of (count, *shape) arrays, single list of lists)."""
    pos, batched = 0, []
    for s in shapes:
        n = int(np.prod(s, dtype=int)) * count
        a = flat[pos:pos + n].reshape(tuple(s) + (count,), order='F')
        batched.append(np.moveaxis(a, -1, 0))
        pos += n
    singles = []
    for _ in range(single):
        one = []
        for s in shapes:
            n = int(np.prod(s, dtype=int))
            one.append(flat[pos:pos + n].reshape(tuple(s), order='F'))
            pos += n
        singles.append(one)
    assert pos == flat.size
    return batched, singles


def rates(q):
    return {'q': q, 'qd': RNG.standard_normal(q.shape),
            'qdd': RNG.standard_normal(q.shape)}


def forward_solvers(pkg):
    """The function files of a package with joint-state arguments only
    (not the IK solvers)."""
    out = []
    for f in sorted(os.listdir(pkg)):
        if f.endswith('.m') and not f.endswith('_info.m'):
            _, args = signature(pkg, f[:-2])
            if set(args) <= {'q', 'qd', 'qdd'}:
                out.append(f[:-2])
    return out


@pytest.mark.parametrize('robot', CPP_ROBOTS)
def test_forward_vs_cpp(packages, octave_dir, robot):
    # Every pose, Jacobian, twist and acceleration output equals the C++
    # package's at 1,000 configurations (1e-12), batched and one
    # configuration per call; robot 'ur5' also under --traditional.
    cpp = packages.cpp(robot)
    model, query, extra = ROBOTS[robot]
    pkg = octave_package(octave_dir, robot, model_path(model),
                         model_path(query),
                         [a if a.startswith('-') else model_path(a)
                          for a in extra])
    names = forward_solvers(pkg)
    assert names
    q = configurations(packages.py(robot), COUNT)
    modes = [False, True] if robot == 'ur5' else [False]
    for name in names:
        outs, args = signature(pkg, name)
        inputs = rates(q)
        ref = getattr(cpp, name)(*[inputs[a] for a in args])
        ref = list(ref) if isinstance(ref, tuple) else [ref]
        assert len(ref) == len(outs)
        shapes = [r.shape[1:] for r in ref]
        for traditional in modes:
            flat = call(pkg, name, {a: inputs[a].T for a in args},
                        traditional, SINGLE)
            batched, singles = unpack(flat, shapes, COUNT, SINGLE)
            for r, b in zip(ref, batched):
                assert max_rel(b, r) <= 1e-12, name
            for k, one in enumerate(singles):
                for r, s in zip(ref, one):
                    assert max_rel(s, r[k]) <= 1e-12, (name, k)


@pytest.mark.parametrize('robot,urdf,base,tip',
                         [u for u in URDF_QUERIES
                          if u[0] not in CPP_ROBOTS and u[0] != 'pendulum'])
def test_forward_vs_kdl(octave_dir, robot, urdf, base, tip):
    # The shared URDF robots without a C++ package here: pose, Jacobian and
    # twist against PyKDL at 1,000 configurations (1e-12), batched and 25 of
    # them one per call.
    pytest.importorskip('PyKDL')
    path = os.path.join(DATA, 'robots', urdf + '.urdf')
    if not os.path.exists(path):
        pytest.skip('%s is not in %s' % (urdf, DATA))
    pkg = octave_package(octave_dir, robot, path,
                         model_path(ROBOTS[robot][1]))
    info = subprocess.run(
        [OCTAVE, '--no-gui', '--norc', '--quiet', '--eval',
         "addpath('%s'); i = %s_info(); fprintf('%%s\\n', "
         "i.joint_names{:}); fprintf('--\\n'); fprintf('%%.17g %%.17g\\n', "
         "[i.lower_limits; i.upper_limits]);" % (pkg, pkg_robot(pkg))],
        stdout=subprocess.PIPE, universal_newlines=True, check=True).stdout
    names_text, lim_text = info.split('--\n')
    joint_names = names_text.split('\n')[:-1]
    dofs = len(joint_names)
    lim = np.array([[float(v) for v in x.split()]
                    for x in lim_text.split('\n') if x])
    chain, joints = kdl_chain(path, base, tip, with_names=True)
    lo = np.where(np.isfinite(lim[:, 0]), lim[:, 0], -np.pi)
    hi = np.where(np.isfinite(lim[:, 1]), lim[:, 1], np.pi)
    q = lo + (hi - lo) * RNG.random((COUNT, dofs))
    qd = RNG.standard_normal(q.shape)
    coords = [joint_names.index(n) for n in joints]
    order = np.argsort(coords)
    flat = call(pkg, 'fk', {'q': q.T, 'qd': qd.T,
                            'qdd': RNG.standard_normal(q.shape).T},
                single=SINGLE)
    n = len(coords)
    (T, J, V, _), singles = unpack(flat, [(4, 4), (6, n), (6,), (6,)], COUNT,
                                   SINGLE)
    for k, (Tk, Jk, Vk) in enumerate(kdl_forward(chain, q, qd, coords,
                                                  order)):
        assert max_rel(T[k][:3], Tk) <= 1e-12
        assert max_rel(J[k], Jk) <= 1e-12
        assert max_rel(V[k], Vk) <= 1e-12
        if k < SINGLE:  # one configuration per call
            Ts, Js, Vs, _ = singles[k]
            assert max_rel(Ts[:3], Tk) <= 1e-12
            assert max_rel(Js, Jk) <= 1e-12
            assert max_rel(Vs, Vk) <= 1e-12


def pkg_robot(pkg):
    """The <robot> of a package's <robot>_info.m."""
    for f in os.listdir(pkg):
        if f.endswith('_info.m'):
            return f[:-len('_info.m')]
    raise AssertionError('no _info.m in ' + pkg)


def test_seed_dataset(octave_dir):
    # The seed's 500 UR5 samples (float32) through the generated code: the
    # pose of the wrist within 1e-6.
    model = os.path.join(DATA, 'kin-gen', 'models', 'ur5', 'ur5-kul.kindsl')
    data = os.path.join(DATA, 'kin-gen', 'sample-queries', 'fk-dataset')
    if not os.path.exists(data):
        pytest.skip('the dataset is not in %s' % DATA)
    pkg = octave_package(octave_dir, 'seed', model, os.path.join(
        ROOT, 'test', 'lit', 'CodeGen', 'Inputs', 'ur5.dtdsl'))
    rec = np.fromfile(data, dtype='<f4').astype(float).reshape(-1, 18)
    assert rec.shape[0] == 500
    flat = call(pkg, 'pose', {'q': rec[:, :6].T})
    (T,), _ = unpack(flat, [(4, 4)], len(rec), 0)
    assert np.abs(T[:, :3, 3] - rec[:, 6:9]).max() <= 1e-6
    assert np.abs(T[:, :3, :3].reshape(-1, 9) - rec[:, 9:]).max() <= 1e-6


#: What Octave reads and MATLAB does not (issue 35): comments, operators,
#: block ends, double-quoted strings, Octave-only functions.
OCTAVE_ONLY = [
    (r'(^|\s)#', "'#' comment"), (r'!=', "'!='"), (r'!(?!=)', "'!'"),
    (r'\+\+|--(?!\S)', "'++' / '--'"), (r'[-+*/]=', 'assignment operator'),
    (r'\*\*', "'**'"),
    (r'\bend(function|if|for|while|switch|_try_catch|_unwind_protect)\b',
     'Octave block end'),
    (r'\bunwind_protect\b|\bdo\b|\buntil\b', 'Octave-only statement'),
    (r'"', 'double-quoted string'),
    (r'\b(printf|puts|fputs|fdisp)\s*\(', 'Octave-only function'),
]


def lint(path):
    """The MATLAB-incompatible constructs of an .m file, outside strings and
    comments' text, as (line, what)."""
    bad = []
    with open(path) as f:
        for no, line in enumerate(f, 1):
            code = re.sub(r"'(?:[^']|'')*'", "''", line.rstrip('\n'))
            if code.lstrip().startswith('%'):
                continue
            code = code.split('%', 1)[0]
            for pat, what in OCTAVE_ONLY:
                if re.search(pat, code):
                    bad.append((no, what))
    return bad


def test_lint_rejects_octave_only_code(tmp_path):
    # The lint catches each construct in a hand-written file.
    src = tmp_path / 'bad.m'
    src.write_text('function y = bad(x)\n# c\n  if x != 1\n    y = "s";\n'
                   '  endif\n  y += 1;\nendfunction\n')
    found = {w for _, w in lint(str(src))}
    assert {"'#' comment", "'!='", 'double-quoted string', 'Octave block end',
            'assignment operator'} <= found


@pytest.mark.parametrize('robot', ['ur5', 'panda'])
def test_generated_code_is_matlab_code(octave_dir, robot):
    # No generated file, runtime included, uses Octave-only syntax.
    if robot not in ROBOTS or not os.path.exists(model_path(ROBOTS[robot][0])):
        pytest.skip('%s is not available' % robot)
    model, query, extra = ROBOTS[robot]
    pkg = octave_package(octave_dir, robot, model_path(model),
                         model_path(query),
                         [a if a.startswith('-') else model_path(a)
                          for a in extra])
    files = []
    for d, _, fs in os.walk(pkg):
        files += [os.path.join(d, f) for f in fs
                  if f.endswith('.m') and '_io' not in d]
    assert len(files) >= 4
    for f in files:
        assert lint(f) == [], f


def test_bad_arguments_are_errors(octave_dir):
    # Wrong sizes, NaN, single precision and a missing argument are errors
    # naming the function and the argument, in both modes.
    model, query, extra = ROBOTS['ur5']
    pkg = octave_package(octave_dir, 'ur5', model_path(model),
                         model_path(query),
                         [a if a.startswith('-') else model_path(a)
                          for a in extra])
    cases = [('fk1(zeros(5, 2))', 'fk1: argument q must be 6xN'),
             ('fk1([NaN; zeros(5, 1)])', 'argument q has NaN'),
             ('fk1(single(zeros(6, 1)))', 'must be a real double array'),
             ('fk1()', 'fk1 takes 1 argument')]
    for mode in ([], ['--traditional']):
        for expr, want in cases:
            r = subprocess.run(
                [OCTAVE, '--no-gui', '--norc', '--quiet'] + mode +
                ['--eval', "addpath('%s'); %s" % (pkg, expr)],
                stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                universal_newlines=True)
            # (--traditional --eval exits 0 after an error.)
            assert want in r.stdout and 'error: ' in r.stdout, (expr, r.stdout)
            assert mode or r.returncode != 0, expr


def test_closed_form_ik(octave_dir, tmp_path):
    # Closed-form IK (method: analytic) of the UR5 in Octave: at 200 random
    # configurations every exact solution reaches the target (the forward
    # pose checked above against the C++ package, 1e-9), each target has
    # 2 to 8 of them (branches beyond the elbow's reach are least-squares
    # ones), and <solver>_nearest returns the configuration the target came
    # from (1e-9), batched.
    query = tmp_path / 'cf.dtdsl'
    query.write_text('FK fk { pose : fr_wrist_3 wrt fr_base }\n'
                     'IKpos ikc { vect: pose frames: fr_wrist_3 wrt fr_base '
                     'method: analytic }\n')
    pkg = octave_package(octave_dir, 'closed_form',
                         os.path.join(ROOT, 'examples', 'ur5', 'ur5.kindsl'),
                         str(query))
    q = RNG.uniform(-3.0, 3.0, (6, 200))
    out = octave_run(pkg, {'q': q}, """T = fk(q);
p = reshape(T(1:3, 4, :), 3, []);
R = T(1:3, 1:3, :);
[s, kinds, n] = ikc(p, R);
worst = 0;
for c = 1:size(q, 2)
  for k = 1:n(c)
    if kinds(k, c) == 0
      e = abs(fk(s(6 * k - 5:6 * k, c)) - T(:, :, c));
      worst = max(worst, max(e(:)));
    end
  end
end
qn = ikc_nearest(p, R, q);
d = atan2(sin(qn - q), cos(qn - q));
fwrite(f, [min(n), max(n), worst, max(abs(d(:)))], 'double');""")
    lo, hi, worst, near = out
    assert 2 <= lo and hi == 8
    assert worst <= 1e-9 and near <= 1e-9, out


def test_dynamics_identities(octave_dir):
    # The dynamics solvers of the UR5 in Octave, batched over 200 states:
    # ID = M qdd + bias (1e-10), FD(ID(qdd)) = qdd (1e-8), gravity = the
    # bias without velocities (1e-12). docs/Dynamics.md lists the
    # references the algorithms themselves are checked against.
    pkg = octave_package(octave_dir, 'dynamics',
                         os.path.join(ROOT, 'examples', 'ur5', 'ur5.kindsl'),
                         os.path.join(ROOT, 'bench', 'robots',
                                      'dynamics.dtdsl'))
    e1, e2, e3 = octave_run(pkg, {}, """rand('seed', 3);
q = rand(6, 200) * 6 - 3; qd = rand(6, 200) * 2 - 1;
qdd = rand(6, 200) * 2 - 1;
tau = id(q, qd, qdd);
M = mm(q);
b = bias(q, qd);
e1 = 0; e2 = 0; e3 = 0;
back = fd(q, qd, tau);
g = grav(q);
b0 = bias(q, zeros(6, 200));
for c = 1:200
  Mc = reshape(M(:, c), 6, 6)';
  e1 = max(e1, max(abs(Mc * qdd(:, c) + b(:, c) - tau(:, c))) / ...
           max(1, max(abs(tau(:, c)))));
end
e2 = max(abs(back(:) - qdd(:)));
e3 = max(abs(g(:) - b0(:)));
fwrite(f, [e1, e2, e3], 'double');""")
    assert e1 <= 1e-10 and e2 <= 1e-8 and e3 <= 1e-12, (e1, e2, e3)


def octave_run(pkg, inputs, body, traditional=False):
    """Runs Octave text ``body`` in package pkg with the arrays ``inputs``
    (name -> array, Octave's dimension order) defined; the text writes
    doubles with fwrite(f, ...). Returns them, flat."""
    work = os.path.join(pkg, '_io')
    os.makedirs(work, exist_ok=True)
    lines = ["addpath('%s');" % pkg]
    for a, x in inputs.items():
        path = os.path.join(work, a + '.bin')
        np.asfortranarray(x).astype('<f8').ravel(order='F').tofile(path)
        lines.append("f = fopen('%s', 'r'); %s = reshape(fread(f, Inf, "
                     "'double'), [%s]); fclose(f);" % (
                         path, a, ' '.join(str(d) for d in x.shape)))
    res = os.path.join(work, 'out.bin')
    lines += ["f = fopen('%s', 'w');" % res, body, 'fclose(f);']
    script = os.path.join(work, 'run.m')
    with open(script, 'w') as f:
        f.write('\n'.join(lines) + '\n')
    cmd = [OCTAVE, '--no-gui', '--norc', '--quiet'] + (
        ['--traditional'] if traditional else []) + [script]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    assert r.returncode == 0, r.stdout
    return np.fromfile(res, dtype='<f8')


def robot_package(octave_dir, robot):
    model, query, extra = ROBOTS[robot]
    return octave_package(octave_dir, robot, model_path(model),
                          model_path(query),
                          [a if a.startswith('-') else model_path(a)
                           for a in extra])


@pytest.mark.parametrize('robot,ik,fk', [('ur5', 'ik2', 'fk__ik1'),
                                         ('panda', 'ik', 'fk__ik')])
def test_position_ik_vs_cpp(packages, octave_dir, robot, ik, fk):
    # Position IK in Octave (the default settings) on the TRAC-IK protocol
    # (500 targets from configurations within the limits, every solve from
    # mid-range): the C++ runtime's converged set, at least 98 % of the
    # targets, the same solutions from the same guess, within the limits,
    # errors within the tolerance; the UR5 also under --traditional.
    py, cpp = packages.py(robot), packages.cpp(robot)
    p, R, guess = trac_ik_targets(py, cpp, fk, 500)
    q_cpp, d_cpp = getattr(cpp, ik)(p, R, guess)
    pkg = robot_package(octave_dir, robot)
    n = guess.shape[1]
    inputs = {'p': p.T, 'R': R.transpose(1, 2, 0), 'g': guess.T}
    body = ("[q, d] = %s(p, R, g); fwrite(f, q, 'double'); "
            "fwrite(f, d.status, 'double'); fwrite(f, d.pos_error, 'double'); "
            "fwrite(f, d.or_error, 'double');" % ik)
    for traditional in ([False, True] if robot == 'ur5' else [False]):
        out = octave_run(pkg, inputs, body, traditional)
        q = out[:500 * n].reshape((n, 500), order='F').T
        status, pe, oe = out[500 * n:].reshape(3, 500)
        conv, conv_cpp = status == 0, d_cpp.status == 0
        assert conv.mean() >= 0.98
        assert np.array_equal(conv, conv_cpp)
        diff = np.abs(q[conv] - q_cpp[conv]).max(axis=1)
        print('%s %s: %.1f %% converged, max |q - q_cpp| %.2g, %.1f %% '
              'within 1e-9' % (robot, 'traditional' if traditional else
                               'default', 100 * conv.mean(), diff.max(),
                               100 * np.mean(diff <= 1e-9)))
        # Octave's sines (libm) and the C++ polynomial's differ in the last
        # bit; a redundant arm may carry that along its null space.
        assert np.mean(diff <= 1e-9) >= (1.0 if robot == 'ur5' else 0.99)
        assert diff.max() <= 1e-6
        lo, hi = np.array(py.LOWER_LIMITS), np.array(py.UPPER_LIMITS)
        assert np.all((q >= lo) & (q <= hi))
        assert np.all(pe[conv] <= 1e-6) and np.all(oe[conv] <= 1e-6)
        # The pose reached is the C++ package's FK of the solution.
        T = outputs_of(getattr(cpp, fk)(q))[0][conv]
        assert max_rel(T[:, :3, 3], p[conv]) <= 1e-5


def outputs_of(r):
    return list(r) if isinstance(r, tuple) else [r]


@pytest.mark.parametrize('robot,ik', [('ur5', 'ik1'), ('panda', 'ikvel')])
def test_velocity_ik_vs_cpp(packages, octave_dir, robot, ik):
    # Damped least squares in Octave equals the C++ runtime (1e-10),
    # diagnostics included, near singularities too.
    py, cpp = packages.py(robot), packages.cpp(robot)
    q = configurations(py, 300)
    q[:20, 1:] = 0.0  # stretched out: singular
    v = RNG.standard_normal((300, 6 if robot == 'panda' else 3))
    ref, rdbg = getattr(cpp, ik)(q, v, debug=True)
    pkg = robot_package(octave_dir, robot)
    body = ("[qd, d] = %s(q, v); fwrite(f, qd, 'double'); "
            "fwrite(f, d.singular_values, 'double'); "
            "fwrite(f, d.rank, 'double'); fwrite(f, d.damping, 'double');"
            % ik)
    out = octave_run(pkg, {'q': q.T, 'v': v.T}, body)
    n, S = q.shape[1], rdbg.singular_values.shape[1]
    got = out[:300 * n].reshape((n, 300), order='F').T
    out = out[300 * n:]
    sv = out[:300 * S].reshape((S, 300), order='F').T
    rank, damping = out[300 * S:].reshape(2, 300)
    assert max_rel(got, ref) <= 1e-10
    assert max_rel(sv ** 2, rdbg.singular_values ** 2) <= 1e-10
    assert np.array_equal(rank, rdbg.rank)
    assert max_rel(damping, rdbg.damping) <= 1e-10
