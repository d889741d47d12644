"""The compiled module beyond one process (docs/Python.md, "Clusters";
examples/reachability): its results and settings pickle, it works in
worker processes started by fork and by spawn, and the reachability
example's map computed on a two-worker Dask LocalCluster equals the
single-process one to the bit.
"""
import multiprocessing
import os
import pickle
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT

pytest.importorskip('distributed')


def fk_chunk(args):
    """The pose and Jacobian of one chunk, in a fresh process."""
    module_dir, q = args
    sys.path.insert(0, module_dir)
    import ur5_cpp
    r = ur5_cpp.fk__ik1(q)
    return np.asarray(r[0]), np.asarray(r[1])


def test_pickle_and_worker_processes(packages):
    # Named-tuple results, IK settings and diagnostics survive pickling, and
    # worker processes (fork and spawn) compute what this process does.
    cpp = packages.cpp('ur5')
    module_dir = os.path.join(packages.build, 'ur5')
    q = np.random.default_rng(3).uniform(-3, 3, (64, 6))
    r = cpp.fk__ik1(q)
    back = pickle.loads(pickle.dumps(r))
    assert type(back) is type(r)
    assert all(np.array_equal(a, b) for a, b in zip(r, back))
    cfg = cpp.IKPosConfig(max_iter=40)
    assert pickle.loads(pickle.dumps(cfg)).max_iter == 40
    T = r[0]
    _, dbg = cpp.ik2(T[:, :3, 3], T[:, :3, :3], np.zeros((64, 6)), cfg)
    dbg2 = pickle.loads(pickle.dumps(dbg))
    assert np.array_equal(dbg2.status, dbg.status)
    for method in ('fork', 'spawn'):
        ctx = multiprocessing.get_context(method)
        with ctx.Pool(2) as pool:
            parts = pool.map(fk_chunk, [(module_dir, q[:32]),
                                        (module_dir, q[32:])])
        assert np.array_equal(np.concatenate([p[0] for p in parts]), r[0])
        assert np.array_equal(np.concatenate([p[1] for p in parts]), r[1])


def test_reachability_example_on_local_cluster(packages, tmp_path):
    # examples/reachability on a LocalCluster of two worker processes: the
    # map equals the one computed in a single process (--check).
    packages.cpp('ur5')
    out = subprocess.run(
        [sys.executable, os.path.join(ROOT, 'examples', 'reachability',
                                      'reachability.py'),
         '--module-dir', os.path.join(packages.build, 'ur5'), '--grid', '8',
         '--chunk', '64', '--workers', '2', '--check',
         '--out', str(tmp_path / 'map.npy')],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
        universal_newlines=True, cwd=str(tmp_path), timeout=600)
    assert out.returncode == 0, out.stdout
    assert 'the same map: True' in out.stdout, out.stdout
    m = np.load(str(tmp_path / 'map.npy'))
    assert m.shape == (8 * 8 * 4, 5)
    reach = m[:, 3] > 0
    # The box holds reachable and unreachable positions; manipulability is
    # positive where reachable.
    assert 0 < reach.sum() < len(m)
    assert (m[reach, 4] > 0).all()
