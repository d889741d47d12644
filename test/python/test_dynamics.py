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

from conftest import ROOT, TOOLS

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
