"""Dynamics solvers (docs/Dynamics.md) through the Python back end: PyTorch
autograd through the generated RNEA against the generated CRBA (two
algorithms: d tau / d qdd is M), the gradient of the gravity torques against
NumPy finite differences, NumPy batches against single configurations, FD
against ID, and NumPy against ILK's evaluator (ilk-run)."""
import importlib
import os
import subprocess
import sys

import numpy as np
import pytest
import torch

from conftest import DATA, ROOT, TOOLS

MODEL = os.path.join(ROOT, 'examples', 'ur5', 'ur5.kindsl')
QUERY = os.path.join(ROOT, 'test', 'lit', 'CodeGen', 'Inputs', 'dynamics',
                     'all.dtdsl')
RNG = np.random.default_rng(20261224)
N = 6


@pytest.fixture(scope='module')
def dyn(tmp_path_factory):
    d = tmp_path_factory.mktemp('dynamics')
    subprocess.run([os.path.join(TOOLS, 'ilkc'), MODEL, QUERY, '--target',
                    'python', '--namespace', 'ur5_dyn', '-o',
                    str(d / 'ur5_dyn')], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([os.path.join(TOOLS, 'ilk-translate'), MODEL, '--query',
                    QUERY, '-o', str(d / 'ur5_dyn.ilk')], check=True)
    sys.path.insert(0, str(d))
    try:
        yield importlib.import_module('ur5_dyn'), str(d / 'ur5_dyn.ilk')
    finally:
        sys.path.remove(str(d))


def states(count):
    return (RNG.uniform(-3, 3, (count, N)) for _ in range(3))


def test_autograd_of_rnea_is_the_mass_matrix(dyn):
    mod, _ = dyn
    q, qd, qdd = (torch.from_numpy(a) for a in states(20))
    for i in range(20):
        J = torch.autograd.functional.jacobian(
            lambda x: mod.id(q[i], qd[i], x), qdd[i])
        M = mod.mm(q[i]).reshape(N, N)
        np.testing.assert_allclose(J.numpy(), M.numpy(), rtol=0, atol=1e-12)


def test_gravity_gradient_matches_finite_differences(dyn):
    mod, _ = dyn
    q, _, _ = states(10)
    qt = torch.from_numpy(q).requires_grad_(True)
    w = RNG.normal(size=N)
    (mod.grav(qt) @ torch.from_numpy(w)).sum().backward()
    h = 1e-6
    for k in range(N):
        e = np.zeros(N)
        e[k] = h
        fd = ((mod.grav(q + e) - mod.grav(q - e)) @ w) / (2 * h)
        np.testing.assert_allclose(qt.grad[:, k].numpy(), fd, rtol=0,
                                   atol=1e-6)


def test_batches_equal_single_calls_and_fd_inverts_id(dyn):
    mod, _ = dyn
    q, qd, qdd = states(50)
    tau = mod.id(q, qd, qdd)
    for i in range(0, 50, 9):
        assert np.array_equal(mod.id(q[i], qd[i], qdd[i]), tau[i])
    np.testing.assert_allclose(mod.fd(q, qd, tau), qdd, rtol=0, atol=1e-9)
    M = mod.mm(q).reshape(50, N, N)
    split = np.einsum('bij,bj->bi', M, qdd) + mod.bias(q, qd)
    np.testing.assert_allclose(split, tau, rtol=0, atol=1e-11)
    assert np.all(np.linalg.eigvalsh(M) > 0)


def test_numpy_agrees_with_the_evaluator(dyn):
    mod, ilk = dyn
    q, qd, qdd = states(1)
    out = subprocess.run(
        [os.path.join(TOOLS, 'ilk-run'), ilk, '--function', 'id', '--q',
         ','.join(repr(x) for x in q[0]), '--qd',
         ','.join(repr(x) for x in qd[0]), '--qdd',
         ','.join(repr(x) for x in qdd[0])],
        check=True, capture_output=True, text=True).stdout.split()
    ref = np.array([float(x) for x in out[2:]])
    np.testing.assert_allclose(mod.id(q[0], qd[0], qdd[0]), ref, rtol=1e-13,
                               atol=1e-13)


def test_floating_base_autograd_and_fd(tmp_path):
    # go2 (MJCF, a free joint): autograd of ID wrt (base_accel, qdd) is the
    # (6 + 12)^2 mass matrix, and FD recovers the base's acceleration and
    # qdd from ID's forces (MuJoCo checks the numbers:
    # unittests/MjcfDynamicsTest.cpp).
    model = os.path.join(DATA, 'mjcf', 'go2.xml')
    if not os.path.exists(model):
        pytest.skip('../shared/data not present')
    subprocess.run([os.path.join(TOOLS, 'ilkc'), model, QUERY, '--target',
                    'python', '--namespace', 'go2_dyn', '-o',
                    str(tmp_path / 'go2_dyn')], check=True,
                   stdout=subprocess.DEVNULL)
    sys.path.insert(0, str(tmp_path))
    try:
        mod = importlib.import_module('go2_dyn')
    finally:
        sys.path.remove(str(tmp_path))
    n, b = 12, 8
    q, qd, qdd = (RNG.uniform(-1, 1, (b, n)) for _ in range(3))
    tw, acc = RNG.uniform(-1, 1, (b, 6)), RNG.uniform(-1, 1, (b, 6))
    pose = np.zeros((b, 4, 4))
    for i in range(b):
        Q, _ = np.linalg.qr(RNG.normal(size=(3, 3)))
        pose[i, :3, :3] = Q * np.sign(np.linalg.det(Q))
        pose[i, :3, 3] = RNG.normal(size=3)
        pose[i, 3, 3] = 1
    tau = mod.id(q, qd, qdd, pose, tw, acc)
    assert tau.shape == (b, 18)
    got = mod.fd(q, qd, tau, pose, tw)
    np.testing.assert_allclose(got, np.concatenate([acc, qdd], 1), rtol=0,
                               atol=1e-9)
    t = [torch.from_numpy(a[0]) for a in (q, qd, qdd, pose, tw, acc)]
    J = torch.autograd.functional.jacobian(
        lambda a, dd: mod.id(t[0], t[1], dd, t[3], t[4], a), (t[5], t[2]))
    M = mod.mm(t[0]).reshape(18, 18).numpy()
    np.testing.assert_allclose(torch.cat(J, 1).numpy(), M, rtol=0, atol=1e-12)


def test_com_jacobian_is_the_gradient_of_the_com(dyn):
    # The generated Jacobian of the centre of mass against autograd of the
    # generated centre of mass (MuJoCo checks both:
    # unittests/MjcfDynamicsTest.cpp).
    mod, _ = dyn
    q, _, _ = states(10)
    for i in range(10):
        qt = torch.from_numpy(q[i])
        J = torch.autograd.functional.jacobian(lambda x: mod.com(x)[0], qt)
        np.testing.assert_allclose(
            J.numpy(), mod.com(qt)[1].reshape(3, N).numpy(), rtol=0,
            atol=1e-13)
