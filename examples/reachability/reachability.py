#!/usr/bin/python3
"""A reachability and manipulability map of the UR5 on a Dask cluster.

Over a grid of tool positions (the tool pointing down), each position is
solved with the compiled module's batched position IK from a few fixed
guesses; a position is reachable when one of them converges, and its
manipulability is sqrt(det(J J^T)) at the first converged solution. The
grid is a dask.array chunked along the positions; each chunk runs
`solve_block` in a worker process, which imports the compiled module
itself. `--check` computes the same map in this process and compares them
(equal to the bit: each target is solved the same wherever it runs).

    /usr/bin/python3 reachability.py --module-dir out/ur5-cpp/build \\
        [--workers 2 | --scheduler tcp://HOST:8786] [--grid 24] [--check]

See README.md: how to build the module, and how to run on a real cluster.
"""
import argparse
import importlib
import os
import sys
import time

import numpy as np

# The guesses every position is solved from (joint positions, rad).
GUESSES = np.array([[0.0, -1.5, 1.5, -1.5, -1.5, 0.0],
                    [0.0, -1.0, -1.5, -2.0, 1.5, 0.0],
                    [3.0, -1.5, 1.5, -1.5, -1.5, 0.0],
                    [3.0, -2.0, -1.5, 0.5, 1.5, 0.0]])
# Tool pointing down: the rotation of the wrist_3 frame wrt the base.
DOWN = np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])


def grid(n):
    """n x n x n/2 tool positions in a 2 m x 2 m x 1 m box around the base."""
    x = np.linspace(-1.0, 1.0, n)
    z = np.linspace(-0.25, 0.75, max(2, n // 2))
    return np.stack(np.meshgrid(x, x, z, indexing='ij'), -1).reshape(-1, 3)


def solve_block(positions, module_dir, module, ik, fk, budget=(100, 4)):
    """[reachable, manipulability] of each position of one chunk, in the
    process that runs it: the module is imported there (what a worker of a
    real cluster does; it must be installed or on module_dir there)."""
    if module_dir not in sys.path:
        sys.path.insert(0, module_dir)
    m = importlib.import_module(module)
    cfg = m.IKPosConfig(max_iter=budget[0], max_restarts=budget[1])
    n = positions.shape[0]
    out = np.zeros((n, 2))
    unsolved = np.ones(n, dtype=bool)
    rot = np.broadcast_to(DOWN, (n, 3, 3))
    for g in GUESSES:
        if not unsolved.any():
            break
        guess = np.broadcast_to(g, (n, 6))
        q, dbg = getattr(m, ik)(positions, rot, guess, cfg)
        ok = unsolved & (np.asarray(dbg.status) == m.CONVERGED)
        if ok.any():
            jac = getattr(m, fk)(q[ok])[-1]
            jj = jac @ np.swapaxes(jac, -1, -2)
            out[ok, 0] = 1.0
            out[ok, 1] = np.sqrt(np.clip(np.linalg.det(jj), 0.0, None))
            unsolved &= ~ok
    return out


def dask_map(positions, args, client):
    import dask.array as da
    chunks = da.from_array(positions, chunks=(args.chunk, 3))
    result = chunks.map_blocks(solve_block, args.module_dir, args.module,
                               args.ik, args.fk, (args.max_iter,
                                                  args.restarts),
                               dtype=float, chunks=(args.chunk, 2))
    return result.compute(scheduler=client.get)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--module-dir', required=True,
                    help='where the compiled module (ur5_cpp*.so) is')
    ap.add_argument('--module', default='ur5_cpp')
    ap.add_argument('--ik', default='ik2',
                    help='its position IK solver (position and rotation '
                    'targets, a guess)')
    ap.add_argument('--fk', default='fk__ik1',
                    help='its forward solver whose last output is the '
                    'Jacobian')
    ap.add_argument('--grid', type=int, default=24)
    ap.add_argument('--max-iter', type=int, default=100,
                    help='IK iterations per guess (all restarts)')
    ap.add_argument('--restarts', type=int, default=4,
                    help='IK random restarts per guess')
    ap.add_argument('--chunk', type=int, default=1024,
                    help='positions per task')
    ap.add_argument('--workers', type=int, default=2,
                    help='local worker processes (one thread each)')
    ap.add_argument('--scheduler',
                    help='address of a running cluster\'s scheduler '
                    '(tcp://HOST:8786) instead of a local one')
    ap.add_argument('--check', action='store_true',
                    help='also compute the map in this process and compare')
    ap.add_argument('--out', help='write the map (.npy: positions, '
                    'reachable, manipulability)')
    args = ap.parse_args()
    args.module_dir = os.path.abspath(args.module_dir)
    from distributed import Client, LocalCluster
    positions = grid(args.grid)
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1,
                               processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        t0 = time.perf_counter()
        result = dask_map(positions, args, client)
        dt = time.perf_counter() - t0
    finally:
        client.close()
        if not args.scheduler:
            cluster.close()
    reach = result[:, 0] > 0
    print('%d positions, %d reachable (%.1f %%), manipulability %.4f '
          'on average where reachable; %.2f s on %s' % (
              len(positions), reach.sum(), 100.0 * reach.mean(),
              result[reach, 1].mean() if reach.any() else 0.0, dt,
              args.scheduler or '%d local workers' % args.workers))
    if args.out:
        np.save(args.out, np.concatenate([positions, result], axis=1))
    if args.check:
        t0 = time.perf_counter()
        local = solve_block(positions, args.module_dir, args.module, args.ik,
                            args.fk, (args.max_iter, args.restarts))
        print('single process: %.2f s, the same map: %s' % (
            time.perf_counter() - t0, np.array_equal(local, result)))
        if not np.array_equal(local, result):
            return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
