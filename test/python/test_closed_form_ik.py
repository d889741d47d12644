"""Closed-form IK (method: analytic, docs/IK.md) through the Python back
end: the NumPy code batched over targets against the package's own forward
kinematics (every exact solution reaches its target, the generating
configuration is among them), PyTorch against NumPy, and both against ILK's
evaluator (ilk-run)."""
import importlib
import math
import os
import subprocess
import sys

import numpy as np
import pytest
import torch

from conftest import DATA, ROOT, TOOLS

QUERIES = os.path.join(ROOT, 'test', 'lit', 'CodeGen', 'Inputs', 'closed-form')
# name -> (model, query, free coordinate or None, position only)
CASES = {
    'cf_ur5': ('robots/ur5_robot.urdf', 'ur5-urdf.dtdsl', None, False),
    'cf_iiwa14': ('robots/iiwa14_no_collision.urdf', 'iiwa14.dtdsl', 2, False),
    'cf_solo12': ('robots/solo12.urdf', 'solo12.dtdsl', None, True),
}
RNG = np.random.default_rng(20261224)


@pytest.fixture(scope='module')
def closed_form(tmp_path_factory):
    d = tmp_path_factory.mktemp('closed_form')
    built = {}
    for name, (model, query, _, _) in CASES.items():
        path = os.path.join(DATA, model)
        if not os.path.exists(path):
            continue
        subprocess.run([os.path.join(TOOLS, 'ilkc'), path,
                        os.path.join(QUERIES, query), '--target', 'python',
                        '--namespace', name, '-o', str(d / name)], check=True,
                       stdout=subprocess.DEVNULL)
        subprocess.run([os.path.join(TOOLS, 'ilk-translate'), path, '--query',
                        os.path.join(QUERIES, query), '-o',
                        str(d / (name + '.ilk'))], check=True)
        built[name] = str(d / (name + '.ilk'))
    sys.path.insert(0, str(d))
    try:
        yield {n: (importlib.import_module(n), ilk) for n, ilk in built.items()}
    finally:
        sys.path.remove(str(d))


def targets(mod, case, count):
    lo = np.array([x if math.isfinite(x) else -math.pi
                   for x in mod.LOWER_LIMITS])
    hi = np.array([x if math.isfinite(x) else math.pi
                   for x in mod.UPPER_LIMITS])
    q = lo + (hi - lo) * RNG.random((count, mod.DOFS))
    res = mod.fk(q)
    pose = np.asarray(res[0] if isinstance(res, tuple) else res)
    return q, pose[..., :3, 3], pose[..., :3, :3]


def solve(mod, case, q, p, r):
    free, position = CASES[case][2], CASES[case][3]
    args = [p] if position else [p, r]
    if free is not None:
        args.append(q[..., free])
    return mod.ikc(*args)


# Every exact solution of 1,000 targets reaches its target (the package's
# FK, 1e-10), the generating configuration is among them (modulo 2 pi,
# 1e-6), and num_solutions counts them.
@pytest.mark.parametrize('case', list(CASES))
def test_numpy_solutions_reach_the_target(closed_form, case):
    if case not in closed_form:
        pytest.skip('%s is not in %s' % (CASES[case][0], DATA))
    mod, _ = closed_form[case]
    q, p, r = targets(mod, case, 1000)
    res = solve(mod, case, q, p, r)
    sols = np.asarray(res.solutions).reshape(len(q), -1, mod.DOFS)
    kinds = np.asarray(res.kinds)
    assert sols.shape[1] == kinds.shape[1]
    assert np.all(np.isfinite(sols))
    assert np.array_equal(np.asarray(res.num_solutions),
                          (kinds == 0).sum(axis=1))
    moving = np.zeros(mod.DOFS, bool)
    for i in range(mod.DOFS):  # coordinates that move the tip
        q2 = q[:1].copy()
        q2[0, i] += 0.1
        moving[i] = np.abs(targets_of(mod, q2) - targets_of(mod, q[:1])).max() > 1e-9
    found = 0
    for k in range(len(q)):
        exact = sols[k][kinds[k] == 0]
        pose = targets_of(mod, exact)
        want = np.concatenate([p[k], r[k].reshape(-1)])
        if CASES[case][3]:
            pose, want = pose[:, :3], want[:3]
        assert np.abs(pose - want).max(initial=0) <= 1e-10
        d = np.abs(exact - q[k])[:, moving] % (2 * math.pi)
        d = np.minimum(d, 2 * math.pi - d).max(axis=1)
        found += d.min(initial=1) < 1e-6
    assert found >= 999, found


def targets_of(mod, q):
    r = mod.fk(q)
    pose = np.asarray(r[0] if isinstance(r, tuple) else r)
    return np.concatenate([pose[..., :3, 3], pose[..., :3, :3].reshape(
        pose.shape[:-2] + (9,))], axis=-1)


# PyTorch gives NumPy's solutions (1e-12), and a single target (no batch
# dimension) the batch's.
@pytest.mark.parametrize('case', list(CASES))
def test_torch_and_single_agree(closed_form, case):
    if case not in closed_form:
        pytest.skip('%s is not in %s' % (CASES[case][0], DATA))
    mod, _ = closed_form[case]
    q, p, r = targets(mod, case, 200)
    a = solve(mod, case, q, p, r)
    t = solve(mod, case, torch.tensor(q), torch.tensor(p), torch.tensor(r))
    for x, y in zip(a, t):
        assert np.abs(np.asarray(x) - y.numpy()).max() <= 1e-12
    one = solve(mod, case, q[3], p[3], r[3])
    for x, y in zip(a, one):
        assert np.abs(np.asarray(x)[3] - np.asarray(y)).max() <= 1e-12


# ILK's evaluator (ilk-run -O2) gives the NumPy code's outputs (1e-12).
@pytest.mark.parametrize('case', list(CASES))
def test_numpy_agrees_with_the_evaluator(closed_form, case):
    if case not in closed_form:
        pytest.skip('%s is not in %s' % (CASES[case][0], DATA))
    mod, ilk = closed_form[case]
    q, p, r = targets(mod, case, 3)
    res = solve(mod, case, q, p, r)
    free, position = CASES[case][2], CASES[case][3]
    for k in range(3):
        args = ['--arg', 'desired_position=' + ','.join(repr(x) for x in p[k])]
        if not position:
            args += ['--arg', 'desired_orientation=' +
                     ','.join(repr(x) for x in r[k].reshape(-1))]
        if free is not None:
            args += ['--arg', 'free_position=%r' % q[k, free]]
        out = subprocess.run([os.path.join(TOOLS, 'ilk-run'), '-O2', ilk,
                              '--function', 'ikc'] + args, check=True,
                             stdout=subprocess.PIPE,
                             universal_newlines=True).stdout
        want = [float(t) for line in out.splitlines() if ':' not in line
                for t in line.split()]
        got = np.concatenate([np.asarray(x)[k].reshape(-1) for x in res])
        assert len(want) == len(got)
        assert np.abs(np.array(want) - got).max() <= 1e-12
