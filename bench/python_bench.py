#!/usr/bin/python3
"""Python benchmark (docs/Python.md): ns per configuration of the pose and
the pose + Jacobian of the UR5 (shared ur5_robot.urdf, world -> tool0) and
the Panda (panda_link0 -> panda_link8) at batch sizes 1, 1,000 and 100,000:
generated NumPy and PyTorch (CPU) code (ilkc --target python), the compiled
module (ilkc --python; row-major and column-major inputs, fresh results
and out=), PyKDL in a
Python loop, and the C++ batch entry point itself (python_kernel_timer.cpp),
all in one run. Each number is the best of 5 timings of at least 0.1 s.

Usage: python_bench.py --ilkc build/bench/bin/ilkc --work build/bench/python
       [--runtime-cmake runtime/cmake] [--out results.md]
"""
import argparse
import os
import subprocess
import sys
import time

import numpy as np
import torch

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DATA = os.path.join(os.path.dirname(ROOT), 'shared', 'data', 'robots')
sys.path.insert(0, os.path.join(ROOT, 'test', 'python'))
from kdl_chain import kdl_chain  # noqa: E402

ROBOTS = [('ur5', 'ur5_robot.urdf', 'ur5_urdf.dtdsl', 'world', 'tool0'),
          ('panda', 'panda.urdf', 'panda.dtdsl', 'panda_link0',
           'panda_link8')]
SIZES = [1, 1000, 100000]


def run(cmd):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    if r.returncode:
        sys.exit('%s failed:\n%s' % (' '.join(cmd), r.stdout))
    return r.stdout


def ns_per_config(fn, n):
    best = float('inf')
    for _ in range(5):
        calls, t0 = 0, time.perf_counter()
        while True:
            fn()
            calls += 1
            dt = time.perf_counter() - t0
            if dt >= 0.1:
                break
        best = min(best, dt / calls / n * 1e9)
    return best


def build(args):
    """Generates both packages of every robot and builds the modules and
    the kernel timers in Release, in one CMake project."""
    os.makedirs(args.work, exist_ok=True)
    top = ['cmake_minimum_required(VERSION 3.16)',
           'project(ilk_python_bench CXX)']
    for name, urdf, query, _, _ in ROBOTS:
        model = os.path.join(DATA, urdf)
        q = os.path.join(HERE, 'robots', query)
        common = [args.ilkc, model, q, '--namespace', name]
        run(common + ['--target', 'python', '-o',
                      os.path.join(args.work, 'py', name)])
        run(common + ['--python', '-o', os.path.join(args.work, name)])
        top += ['add_subdirectory(%s)' % name,
                'add_executable(%s_timer %s)' % (
                    name, os.path.join(HERE, 'python_kernel_timer.cpp')),
                'target_link_libraries(%s_timer PRIVATE ilk_%s_static)' % (
                    name, name),
                'target_compile_definitions(%s_timer PRIVATE '
                'ROBOT_HEADER="%s.h" ROBOT_NS=%s)' % (name, name, name)]
    with open(os.path.join(args.work, 'CMakeLists.txt'), 'w') as f:
        f.write('\n'.join(top) + '\n')
    b = os.path.join(args.work, 'build')
    run(['cmake', '-S', args.work, '-B', b, '-DCMAKE_BUILD_TYPE=Release',
         '-DPython3_EXECUTABLE=' + sys.executable,
         '-Dilk-runtime_DIR=' + args.runtime_cmake])
    targets = []
    for name, *_ in ROBOTS:
        targets += ['%s_cpp' % name, '%s_timer' % name]
    run(['cmake', '--build', b, '-j', str(os.cpu_count() or 2),
         '--target'] + targets)
    sys.path.insert(0, os.path.join(args.work, 'py'))
    for name, *_ in ROBOTS:
        sys.path.insert(0, os.path.join(b, name))
    return b


def ratio(x):
    """A ratio as the table prints it: two significant digits below 10."""
    return '%.2g' % x if x < 10 else '%.0f' % x


def kdl_loop(chain, q, jac):
    """What a PyKDL user writes: per configuration fill a JntArray, solve,
    copy the results into NumPy arrays."""
    import PyKDL as kdl
    n = chain.getNrOfJoints()
    fk = kdl.ChainFkSolverPos_recursive(chain)
    js = kdl.ChainJntToJacSolver(chain)
    qa, fr, J = kdl.JntArray(n), kdl.Frame(), kdl.Jacobian(n)
    T = np.empty((len(q), 4, 4))
    JJ = np.empty((len(q), 6, n))

    def go():
        for k in range(len(q)):
            for i in range(n):
                qa[i] = q[k, i]
            fk.JntToCart(qa, fr)
            M = T[k]
            for r in range(3):
                M[r, 0], M[r, 1], M[r, 2], M[r, 3] = (
                    fr.M[r, 0], fr.M[r, 1], fr.M[r, 2], fr.p[r])
            if jac:
                js.JntToJac(qa, J)
                Jk = JJ[k]
                for r in range(6):
                    for c in range(n):
                        Jk[r, c] = J[r, c]
    return go


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--ilkc', required=True)
    ap.add_argument('--work', required=True)
    ap.add_argument('--runtime-cmake', default=os.path.join(ROOT, 'runtime',
                                                            'cmake'))
    ap.add_argument('--out')
    args = ap.parse_args()
    b = build(args)
    import importlib
    rows = []
    rng = np.random.default_rng(1)
    for name, urdf, _, base, tip in ROBOTS:
        py = importlib.import_module(name)
        cpp = importlib.import_module(name + '_cpp')
        chain = kdl_chain(os.path.join(DATA, urdf), base, tip)
        kernel = {}
        for line in run([os.path.join(b, '%s_timer' % name)] +
                        [str(n) for n in SIZES]).split('\n'):
            if line:
                op, n, ns = line.split()
                kernel[op, int(n)] = float(ns)
        for op in ('pose', 'pose_jac'):
            for n in SIZES:
                q = rng.uniform(-3, 3, (n, py.DOFS))
                if n == 1:
                    q = q[0]
                qt = torch.tensor(q)
                qf = np.asfortranarray(q)
                f_py, f_cpp = getattr(py, op), getattr(cpp, op)
                # The contenders agree before they are timed.
                ref = f_cpp(q)
                assert np.abs(np.asarray(f_py(q)[0] if op == 'pose_jac'
                                         else f_py(q)) -
                              (ref[0] if op == 'pose_jac' else ref)
                              ).max() <= 1e-12
                res_py = f_py(q)
                m = min(n, 2000)  # PyKDL: the loop's cost is per config
                qk = q.reshape(-1, py.DOFS)[:m]
                with torch.no_grad():
                    r = {
                        'numpy': ns_per_config(lambda: f_py(q), n),
                        'numpy_out': ns_per_config(
                            lambda: f_py(q, out=res_py), n),
                        'torch': ns_per_config(lambda: f_py(qt), n),
                        'binding': ns_per_config(lambda: f_cpp(q), n),
                        'binding_f': ns_per_config(lambda: f_cpp(qf), n),
                        'binding_out': ns_per_config(
                            lambda: f_cpp(q, out=ref), n),
                        'kdl': ns_per_config(
                            kdl_loop(chain, qk, op == 'pose_jac'), m),
                        'kernel': kernel[op, n],
                    }
                if n == 1:
                    # The general path of the same call: a batch of one.
                    q1 = q[None]
                    r['binding_general'] = ns_per_config(lambda: f_cpp(q1), 1)
                rows.append((name, op, n, r))
                print(name, op, n, {k: round(v, 1) for k, v in r.items()},
                      file=sys.stderr)
    cpu = ''
    with open('/proc/cpuinfo') as f:
        for line in f:
            if line.startswith('model name'):
                cpu = line.split(':', 1)[1].strip()
                break
    out = ['Python, ns per configuration (%s; torch %s, numpy %s, threads=1):'
           % (cpu, torch.__version__, np.__version__), '',
           '| robot | operation | batch | C++ batch kernel | compiled module '
           '| module, out= | module, column-major input | generated NumPy '
           '| NumPy, out= | generated PyTorch (CPU) | PyKDL loop '
           '| module / kernel | module out= / kernel | PyKDL / NumPy '
           '| PyKDL / NumPy out= |',
           '|---|---|---:|' + '---:|' * 12]
    for name, op, n, r in rows:
        out.append('| %s | %s | %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f '
                   '| %.1f | %.0f | %.2f | %.2f | %s× | %s× |' % (
                       name, op.replace('_', '+'), format(n, ','),
                       r['kernel'], r['binding'], r['binding_out'],
                       r['binding_f'], r['numpy'], r['numpy_out'], r['torch'],
                       r['kdl'], r['binding'] / r['kernel'],
                       r['binding_out'] / r['kernel'],
                       ratio(r['kdl'] / r['numpy']),
                       ratio(r['kdl'] / r['numpy_out'])))
    out += ['', 'Single calls of the compiled module, us: the fast path (one '
            'C-contiguous float64 configuration, the single solver) against '
            'the general path (the same configuration as a batch of one):',
            '', '| robot | operation | fast path | general path | general / '
            'fast | C++ kernel |', '|---|---|---:|---:|---:|---:|']
    for name, op, n, r in rows:
        if n == 1:
            out.append('| %s | %s | %.2f | %.2f | %.1f | %.3f |' % (
                name, op.replace('_', '+'), r['binding'] / 1e3,
                r['binding_general'] / 1e3,
                r['binding_general'] / r['binding'], r['kernel'] / 1e3))
    text = '\n'.join(out) + '\n'
    print(text)
    if args.out:
        with open(args.out, 'w') as f:
            f.write(text)


if __name__ == '__main__':
    main()
