"""The Python back ends (docs/Python.md) against independent references:
the generated NumPy and PyTorch code (``ilkc --target python``) against the
compiled C++ package (``ilkc --python``), autograd against the geometric
Jacobian, both against PyKDL, and the errors bad inputs get."""
import inspect
import math
import os
import subprocess
import sys

import numpy as np
import pytest
import torch

from conftest import CPP_ROBOTS, DATA, ROBOTS, model_path
from kdl_chain import kdl_chain, kdl_forward

RNG = np.random.default_rng(20261223)


def forward_functions(mod):
    """The forward solvers of a generated package (IK solvers take cfg or
    debug)."""
    out = []
    for name in mod.__all__:
        fn = getattr(mod, name)
        if not inspect.isfunction(fn) or fn.__module__ != mod.__name__:
            continue
        params = inspect.signature(fn).parameters
        if 'cfg' not in params and 'debug' not in params:
            out.append(name)
    return out


def outputs(r):
    return list(r) if isinstance(r, tuple) else [r]


def configurations(mod, count):
    """Joint positions uniform within the limits ([-pi, pi] without)."""
    lo = np.array([x if math.isfinite(x) else -math.pi
                   for x in mod.LOWER_LIMITS])
    hi = np.array([x if math.isfinite(x) else math.pi
                   for x in mod.UPPER_LIMITS])
    return lo + (hi - lo) * RNG.random((count, mod.DOFS))


def max_rel(a, b):
    """max |a - b| / max(1, |b|)."""
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape, (a.shape, b.shape)
    return float((np.abs(a - b) / np.maximum(1.0, np.abs(b))).max(initial=0))


def arguments(mod, name, q):
    """Arguments of forward solver ``name`` at configurations q: q, and
    random rates for qd and qdd."""
    args = []
    for p in inspect.signature(getattr(mod, name)).parameters:
        if p != 'out':
            args.append(q if p == 'q' else RNG.standard_normal(q.shape))
    return args


@pytest.mark.parametrize('robot', CPP_ROBOTS)
def test_forward_vs_cpp(packages, robot):
    # Poses, Jacobians, twists and accelerations of NumPy and PyTorch code
    # equal the C++ package's at 1,000 configurations (1e-12), for every
    # batch shape.
    py, cpp = packages.py(robot), packages.cpp(robot)
    names = forward_functions(py)
    assert names
    q = configurations(py, 1000)
    for name in names:
        args = arguments(py, name, q)
        ref = outputs(getattr(cpp, name)(*args))
        got = outputs(getattr(py, name)(*args))
        tgot = outputs(getattr(py, name)(*[torch.tensor(a) for a in args]))
        assert len(ref) == len(got) == len(tgot)
        for r, g, t in zip(ref, got, tgot):
            assert isinstance(g, np.ndarray) and isinstance(t, torch.Tensor)
            assert max_rel(g, r) <= 1e-12, (robot, name)
            assert max_rel(t.numpy(), r) <= 1e-12, (robot, name)
        # out= writes an earlier result again, in place, in every flavour.
        rev = [a[::-1].copy() for a in args]
        for fn in (getattr(cpp, name), getattr(py, name)):
            earlier = fn(*args)
            again = fn(*rev, out=earlier)
            assert again is earlier
            for r, g in zip(outputs(again), outputs(fn(*rev))):
                assert np.array_equal(r, g)
        for shape in ((), (7,), (3, 5)):
            n = int(np.prod(shape))
            part = [a[:n].reshape(shape + a.shape[1:]) for a in args]
            for fn in (getattr(py, name), getattr(cpp, name)):
                for r, g in zip(ref, outputs(fn(*part))):
                    assert g.shape == shape + r.shape[1:]
                    assert max_rel(g.reshape(r[:n].shape), r[:n]) <= 1e-12


@pytest.mark.parametrize('robot', ['ur5', 'solo12'])
def test_blocked_vs_cpp(packages, robot):
    # Batches larger than _ilk.BLOCK run in blocks written into the results
    # (NumPy, and PyTorch without autograd), out= included: equal to the C++
    # package (1e-12), and to the unblocked PyTorch code with autograd on.
    py, cpp = packages.py(robot), packages.cpp(robot)
    n = 2 * py._ilk.BLOCK + 123
    q = configurations(py, n)
    for name in forward_functions(py):
        args = arguments(py, name, q)
        ref = outputs(getattr(cpp, name)(*args))
        fn = getattr(py, name)
        t = [torch.tensor(a) for a in args]
        tg = [torch.tensor(a, requires_grad=True) for a in args]
        earlier = fn(*[a[::-1].copy() for a in args])
        for got in (fn(*args), fn(*t), fn(*tg), fn(*args, out=earlier)):
            for r, g in zip(ref, outputs(got)):
                g = g.detach().numpy() if isinstance(g, torch.Tensor) else g
                assert max_rel(g, r) <= 1e-12, (robot, name)


@pytest.mark.parametrize('robot,fn,pose,jac', [('ur5', 'fk1', 0, 2),
                                               ('panda', 'fk', 0, 1)])
def test_autograd_jacobian(packages, robot, fn, pose, jac):
    # The PyTorch Jacobian of the position output equals the linear rows of
    # the generated geometric Jacobian (1e-10).
    py = packages.py(robot)
    f = getattr(py, fn)
    names = [n for n in inspect.signature(f).parameters if n != 'out']
    q = torch.tensor(configurations(py, 20))

    def position(qk):
        args = [qk if n == 'q' else torch.zeros_like(qk) for n in names]
        return outputs(f(*args))[pose][:3, 3]

    for qk in q:
        auto = torch.autograd.functional.jacobian(position, qk)
        args = [qk if n == 'q' else torch.zeros_like(qk) for n in names]
        geometric = outputs(f(*args))[jac][3:6]
        # The Jacobian has the columns of the chain's coordinates, the first
        # ones here; the others (the Panda's fingers) do not move the frame.
        k = geometric.shape[1]
        assert float((auto[:, :k] - geometric).abs().max()) <= 1e-10
        assert float(auto[:, k:].abs().sum()) == 0


#: The shared URDF robots: (name, file, base, tip) of their queries'
#: (test/python/queries): pose, Jacobian, twist, acceleration of tip wrt base.
URDF_QUERIES = [
    ('panda', 'panda', 'panda_link0', 'panda_link8'),
    ('iiwa14', 'iiwa14_no_collision', 'base', 'iiwa_link_ee'),
    ('solo12', 'solo12', 'base_link', 'FL_FOOT'),
    ('talos', 'talos_reduced', 'base_link', 'arm_left_7_link'),
    ('kinova', 'kinova', 'base', 'j2s6s200_end_effector'),
    ('baxter', 'baxter', 'base', 'l_gripper_l_finger_tip'),
    ('ur5_urdf', 'ur5_robot', 'world', 'tool0'),
    ('pendulum', 'double_pendulum_continuous', 'base_link', 'link2'),
]


@pytest.mark.parametrize('robot,urdf,base,tip', URDF_QUERIES)
def test_forward_vs_kdl(packages, robot, urdf, base, tip):
    # The generated NumPy and PyTorch code of every shared URDF robot
    # against PyKDL at 1,000 configurations: pose, Jacobian and twist
    # (1e-12), and the acceleration against central differences of the
    # twist along q + t qd + t^2/2 qdd (1e-6).
    pytest.importorskip('PyKDL')
    py = packages.py(robot)
    chain, names = kdl_chain(os.path.join(DATA, 'robots', urdf + '.urdf'),
                             base, tip, with_names=True)
    coords = [py.JOINT_NAMES.index(n) for n in names]
    order = np.argsort(coords)  # ILK's columns: coordinates ascending
    q = configurations(py, 1000)
    qd = RNG.standard_normal(q.shape)
    qdd = RNG.standard_normal(q.shape)
    T, J, V, A = py.fk(q, qd, qdd)[:4]
    Tt, Jt, Vt, At = py.fk(torch.tensor(q), torch.tensor(qd),
                           torch.tensor(qdd))[:4]
    for a, b in ((T, Tt), (J, Jt), (V, Vt), (A, At)):
        assert max_rel(b.numpy(), a) <= 1e-12
    worst = 0.0
    for k, (Tk, Jk, Vk) in enumerate(kdl_forward(chain, q, qd, coords,
                                                  order)):
        worst = max(worst, np.abs(T[k, :3] - Tk).max(),
                    np.abs(J[k] - Jk).max(), np.abs(V[k] - Vk).max())
    assert worst <= 1e-12, worst
    h = 1e-5
    twist = [py.fk(q + t * qd + t * t / 2 * qdd, qd + t * qdd, qdd)[2]
             for t in (-h, h)]
    assert np.abs((twist[1] - twist[0]) / (2 * h) - A).max() <= 1e-6


def test_pykdl(packages):
    # The generated NumPy code and the compiled module agree with PyKDL
    # (Orocos KDL's own bindings) on the Panda's pose and Jacobian at 1,000
    # configurations (1e-12); KDL's Jacobian rows are [linear; angular].
    kdl = pytest.importorskip('PyKDL')
    py, cpp = packages.py('panda'), packages.cpp('panda')
    chain = kdl_chain(os.path.join(DATA, 'robots', 'panda.urdf'),
                      'panda_link0', 'panda_link8')
    fk = kdl.ChainFkSolverPos_recursive(chain)
    jac = kdl.ChainJntToJacSolver(chain)
    n = chain.getNrOfJoints()  # 7: the fingers' coordinates come after
    q = configurations(py, 1000)
    zero = np.zeros_like(q)
    got = py.fk(q, zero, zero)
    comp = cpp.fk(q, zero, zero)
    qa, frame, J = kdl.JntArray(n), kdl.Frame(), kdl.Jacobian(n)
    worst = 0.0
    for k in range(len(q)):
        for i in range(n):
            qa[i] = q[k, i]
        fk.JntToCart(qa, frame)
        jac.JntToJac(qa, J)
        T = np.array([[frame.M[r, c] for c in range(3)] + [frame.p[r]]
                      for r in range(3)])
        JK = np.array([[J[r, c] for c in range(n)] for r in range(6)])
        JK = np.vstack([JK[3:], JK[:3]])
        for pose, jacobian in ((got[0], got[1]), (comp[0], comp[1])):
            worst = max(worst, np.abs(pose[k, :3] - T).max(),
                        np.abs(jacobian[k] - JK).max())
    assert worst <= 1e-12


@pytest.mark.parametrize('robot', CPP_ROBOTS)
def test_single_call_fast_path(packages, robot):
    # One C-contiguous float64 configuration takes the module's fast path
    # (the single solver, no NumPy call): its results equal the batch
    # path's to the bit, and so do those of a strided configuration, which
    # the general path reads.
    py, cpp = packages.py(robot), packages.cpp(robot)
    q = configurations(py, 8)
    for name in forward_functions(py):
        fn = getattr(cpp, name)
        args = arguments(py, name, q)
        batch = outputs(fn(*args))
        for k in range(8):
            single = outputs(fn(*[np.ascontiguousarray(a[k]) for a in args]))
            strided = [np.stack([a[k], a[k]], axis=-1)[..., 0] for a in args]
            assert all(not s_.flags.c_contiguous or s_.size <= 1
                       for s_ in strided)
            for b, s_, t in zip(batch, single, outputs(fn(*strided))):
                assert s_.shape == b.shape[1:], (robot, name)
                assert np.array_equal(s_, b[k]), (robot, name)
                assert np.array_equal(t, b[k]), (robot, name)


def test_bad_inputs(packages):
    # Wrong shapes, dtypes, NaN and mixed array kinds raise TypeError or
    # ValueError naming the function and the argument, in every flavour.
    py, cpp = packages.py('ur5'), packages.cpp('ur5')
    bad = [(np.zeros(5), ValueError, 'shape'),
           (np.zeros((2, 7)), ValueError, 'shape'),
           (np.zeros(6, dtype=np.int64), TypeError, 'float64'),
           (np.full(6, np.nan), ValueError, 'NaN'),
           (np.array([0, 0, 0, 0, 0, np.inf]), ValueError, 'NaN'),
           ('abcdef', TypeError, 'q')]
    for fn in (py.fk2, cpp.fk2):
        for x, error, word in bad:
            with pytest.raises(error) as e:
                fn(x)
            assert 'fk2' in str(e.value) and word in str(e.value), str(e.value)
    for x, error, word in bad[:5]:
        with pytest.raises(error) as e:
            py.fk2(torch.tensor(x))
        assert 'fk2' in str(e.value) and word in str(e.value)
    with pytest.raises(TypeError, match='mixes'):
        py.ik1(torch.zeros(6), np.zeros(3))
    with pytest.raises(ValueError, match='broadcast'):
        py.ik1(np.zeros((4, 6)), np.zeros((3, 3)))
    with pytest.raises(ValueError, match='broadcast'):
        cpp.ik1(np.zeros((4, 6)), np.zeros((3, 3)))
    # Lists are taken as float64, and float32 tensors stay float32.
    assert py.fk2([0.0] * 6).dtype == np.float64
    assert cpp.fk2([0] * 6).shape == (4, 4)
    assert py.fk2(torch.zeros(6, dtype=torch.float32)).dtype == torch.float32


def trac_ik_targets(py, cpp, fk, count):
    """The TRAC-IK protocol: configurations uniform within the limits,
    their poses as targets, every solve seeded at mid-range."""
    q = configurations(py, count)
    T = outputs(getattr(cpp, fk)(q))[0]
    lo = np.array([x if math.isfinite(x) else 0.0 for x in py.LOWER_LIMITS])
    hi = np.array([x if math.isfinite(x) else 0.0 for x in py.UPPER_LIMITS])
    guess = np.tile((lo + hi) / 2, (count, 1))
    return T[:, :3, 3].copy(), T[:, :3, :3].copy(), guess


@pytest.mark.parametrize('robot,ik,fk', [('ur5', 'ik2', 'fk__ik1'),
                                         ('panda', 'ik', 'fk__ik')])
def test_position_ik_vs_cpp(packages, robot, ik, fk):
    # Batched Levenberg-Marquardt in NumPy reaches the same converged set
    # as the C++ runtime, with solutions within 1e-8, and within the limits;
    # PyTorch gives the NumPy results.
    py, cpp = packages.py(robot), packages.cpp(robot)
    p, R, guess = trac_ik_targets(py, cpp, fk, 500)
    cfg = py.IKPosConfig(eps_pos_err_norm=1e-5, eps_or_err_norm=1e-5)
    q_py, d_py = getattr(py, ik)(p, R, guess, cfg)
    q_cpp, d_cpp = getattr(cpp, ik)(p, R, guess, cfg, threads=2)
    conv_py = d_py.status == py.CONVERGED if hasattr(
        py, 'CONVERGED') else d_py.status == 0
    conv_cpp = d_cpp.status == 0
    assert conv_cpp.mean() > 0.95
    assert np.array_equal(conv_py, conv_cpp)
    # The same steps up to rounding: NumPy's sines differ from the C++
    # polynomial's in the last bit. A redundant arm (the Panda's 7 joints
    # for 6 rows) may carry that along its null space a little further.
    diff = np.abs(q_py[conv_cpp] - q_cpp[conv_cpp]).max(axis=1)
    assert np.mean(diff <= 1e-8) >= (1.0 if robot == 'ur5' else 0.99)
    assert diff.max() <= 1e-6
    lo, hi = np.array(py.LOWER_LIMITS), np.array(py.UPPER_LIMITS)
    assert np.all((q_py >= lo) & (q_py <= hi))
    assert np.all(d_py.pos_error[conv_py] <= 1e-5)
    # The reached pose is the C++ package's FK of the solution.
    T = outputs(getattr(cpp, fk)(q_py))[0]
    assert np.abs(T[:, :3, 3] - d_py.actual_pos).max() <= 1e-12
    n = 50
    qt, dt = getattr(py, ik)(torch.tensor(p[:n]), torch.tensor(R[:n]),
                             torch.tensor(guess[:n]), cfg)
    assert np.array_equal(dt.status.numpy(), d_py.status[:n])
    assert np.abs(qt.numpy() - q_py[:n]).max() <= 1e-8


@pytest.mark.parametrize('robot,ik', [('ur5', 'ik1'), ('panda', 'ikvel')])
def test_velocity_ik_vs_cpp(packages, robot, ik):
    # Damped least squares over a batch equals the C++ runtime (1e-10),
    # debug values included, near singularities too.
    py, cpp = packages.py(robot), packages.cpp(robot)
    q = configurations(py, 300)
    q[:20, 1:] = 0.0  # stretched out: singular
    v = RNG.standard_normal((300, 6 if robot == 'panda' else 3))
    got, dbg = getattr(py, ik)(q, v, debug=True)
    ref, rdbg = getattr(cpp, ik)(q, v, debug=True)
    assert max_rel(got, ref) <= 1e-10
    # Squared: the square root amplifies a 1e-17 eigenvalue to 3e-9.
    assert max_rel(np.asarray(dbg.singular_values)**2,
                   rdbg.singular_values**2) <= 1e-10
    assert np.array_equal(np.asarray(dbg.rank), rdbg.rank)
    assert max_rel(dbg.damping, rdbg.damping) <= 1e-10
    if robot == 'panda':  # stretched out, its full-pose task is singular
        assert float(np.max(rdbg.damping)) > 0


def test_generated_module_test(packages):
    # The package's own test of its module (test/python-module.py, run by
    # its ctest) passes: reference poses, single vs batch, bad inputs.
    if 'ur5' not in packages.names:
        pytest.skip('no ur5')
    out = subprocess.run(
        [sys.executable,
         os.path.join(packages.cpp_source, 'ur5', 'test', 'python-module.py'),
         os.path.join(packages.build, 'ur5'),
         os.path.join(packages.cpp_source, 'ur5', 'test')],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
        universal_newlines=True)
    assert out.returncode == 0 and out.stdout.endswith('OK\n'), out.stdout
