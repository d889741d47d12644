#!/usr/bin/env python3
"""Builds a generated package and checks it against the ILK evaluator.

    check-package.py --work DIR --model MODEL [--query QUERY] [--opt O0|O2]
                     [--cxx COMPILER] [--samples N] [--dataset FILE SOLVER]
                     [--consumer] [--runtime-dir DIR]

1. ilkc compiles MODEL (and QUERY) into DIR/pkg, keeping the ILK (DIR/pkg.ilk);
2. the package is configured with COMPILER and -Wall -Wextra -pedantic
   -Werror (plus $ILK_PACKAGE_CXXFLAGS), built, and its generated tests run;
3. every solver's printing program and ilk-run evaluate the same N random
   inputs, and every output must agree to 1e-12 relative to max(1, |x|);
4. with --dataset, the solver's generated comparison must stay within 1e-6;
5. with --consumer, the runtime and the package are installed into a prefix
   and a separate project finds them with find_package and runs a solver.
"""
import argparse
import os
import random
import re
import shutil
import subprocess
import sys


def run(cmd, **kw):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, **kw)
    if r.returncode != 0:
        sys.stdout.write(r.stdout)
        sys.exit('check-package: command failed (%d): %s' %
                 (r.returncode, ' '.join(cmd)))
    return r.stdout


def numbers(text):
    rows = []
    for line in text.splitlines():
        try:
            vals = [float(t) for t in line.split()]
        except ValueError:
            continue
        if vals:
            rows.append(vals)
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--work', required=True)
    ap.add_argument('--model', required=True)
    ap.add_argument('--query')
    ap.add_argument('--opt', default='O2')
    ap.add_argument('--cxx', default='c++')
    ap.add_argument('--samples', type=int, default=20)
    ap.add_argument('--dataset', nargs=2, metavar=('FILE', 'SOLVER'))
    ap.add_argument('--consumer', action='store_true')
    ap.add_argument('--runtime-dir', required=True)
    ap.add_argument('--cmake', default='cmake')
    args = ap.parse_args()
    args.runtime_dir = os.path.abspath(args.runtime_dir)

    work = os.path.abspath(args.work)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    pkg, ilk, build = (os.path.join(work, n) for n in ('pkg', 'pkg.ilk', 'build'))
    cmd = ['ilkc', args.model] + ([args.query] if args.query else [])
    run(cmd + ['-' + args.opt, '-o', pkg, '--emit-ilk', ilk])

    flags = '-Wall -Wextra -pedantic -Werror ' + os.environ.get('ILK_PACKAGE_CXXFLAGS', '')
    name = re.search(r'project\((\w+)', open(os.path.join(pkg, 'CMakeLists.txt')).read()).group(1)
    run([args.cmake, '-S', pkg, '-B', build, '-G', 'Ninja',
         '-DCMAKE_BUILD_TYPE=Release', '-DCMAKE_CXX_COMPILER=' + args.cxx,
         '-DCMAKE_CXX_FLAGS=' + flags, '-D%s_BUILD_TESTS=ON' % name,
         '-Dilk-runtime_DIR=' + args.runtime_dir])
    run([args.cmake, '--build', build])
    out = run(['ctest', '--test-dir', build, '--output-on-failure'])
    print('\n'.join(l for l in out.splitlines() if 'tests passed' in l))

    # Every solver of the module, with the joint-state arguments it takes.
    text = open(ilk).read()
    solvers = re.findall(r'func @([\w.-]+)\(([^)]*)\)', text)
    rng = random.Random(1234)
    worst, checked = 0.0, 0
    for sname, sig in solvers:
        argnames = re.findall(r'%(\w+): jstate<(\d+)>', sig)
        exe = os.path.join(build, sname + '-main')
        if not argnames or not os.path.exists(exe):
            continue
        dofs = int(argnames[0][1])
        for _ in range(args.samples):
            vals = [[rng.uniform(-3.1, 3.1) for _ in range(dofs)] for _ in argnames]
            lists = [','.join(repr(v) for v in vs) for vs in vals]
            gen = numbers(run([exe] + lists))
            ref_cmd = ['ilk-run', ilk, '--function', sname]
            for (an, _), lst in zip(argnames, lists):
                ref_cmd += ['--' + an, lst] if an in ('q', 'qd', 'qdd') else ['--arg', an + '=' + lst]
            ref = numbers(run(ref_cmd))
            if len(gen) != len(ref):
                sys.exit('check-package: %s prints %d rows, ilk-run %d' % (sname, len(gen), len(ref)))
            for g, r in zip(gen, ref):
                if len(g) != len(r):
                    sys.exit('check-package: %s: row sizes differ' % sname)
                for a, b in zip(g, r):
                    d = abs(a - b) / max(1.0, abs(a), abs(b))
                    worst = max(worst, d)
                    if d > 1e-12:
                        sys.exit('check-package: %s differs from ilk-run: %r vs %r at inputs %s'
                                 % (sname, a, b, lists))
        checked += 1
    if checked == 0:
        sys.exit('check-package: no solver was checked')
    print('checked %d solvers x %d inputs against ilk-run: max relative difference %.3g'
          % (checked, args.samples, worst))

    if args.dataset:
        path, sname = args.dataset
        print(run([os.path.join(build, sname + '-cmp'), path, '--tolerance', '1e-6']).strip())

    if args.consumer:
        prefix = os.path.join(work, 'prefix')
        rt_build = os.path.join(work, 'runtime-build')
        run([args.cmake, '-S', os.path.join(args.runtime_dir, '..'), '-B', rt_build,
             '-G', 'Ninja'])
        run([args.cmake, '--install', rt_build, '--prefix', prefix])
        run([args.cmake, '--install', build, '--prefix', prefix])
        robot = re.search(r'namespace (\w+) \{', open(os.path.join(pkg, 'robot-defs.h')).read()).group(1)
        header = open(os.path.join(pkg, robot + '.h')).read()
        first = re.search(r'^void (\w+)\(const mc_config &mc, const joint_state &q, ([^;]*)\);',
                          header, re.M)
        if not first:
            sys.exit('check-package: no solver of q alone for the consumer')
        outs = re.findall(r'([\w:<>]+) &(\w+)', first.group(2))
        consumer = os.path.join(work, 'consumer')
        os.makedirs(consumer)
        with open(os.path.join(consumer, 'CMakeLists.txt'), 'w') as f:
            f.write('cmake_minimum_required(VERSION 3.16)\nproject(consumer CXX)\n'
                    'find_package(%s REQUIRED)\nadd_executable(consumer main.cpp)\n'
                    'target_link_libraries(consumer PRIVATE %s::%s)\n' % (name, name, name))
        with open(os.path.join(consumer, 'main.cpp'), 'w') as f:
            f.write('#include <%s/%s.h>\n#include <cstdio>\nint main() {\n'
                    '  %s::mc_config mc;\n  %s::joint_state q;\n  q.setZero();\n'
                    % (name, robot, robot, robot))
            for ty, n in outs:
                ty = ty if ty.startswith('ilk::') else robot + '::' + ty
                f.write('  %s %s;\n' % (ty, n))
            f.write('  %s::%s(mc, q%s);\n' % (robot, first.group(1),
                                             ''.join(', ' + n for _, n in outs)))
            f.write('  std::printf("%%s: %%u joints, first is %%s\\n", "%s", %s::dofs_count, '
                    '%s::joint_names[0]);\n  return 0;\n}\n' % (robot, robot, robot))
        cbuild = os.path.join(work, 'consumer-build')
        run([args.cmake, '-S', consumer, '-B', cbuild, '-G', 'Ninja',
             '-DCMAKE_PREFIX_PATH=' + prefix, '-DCMAKE_CXX_COMPILER=' + args.cxx,
             '-DCMAKE_CXX_FLAGS=' + flags])
        run([args.cmake, '--build', cbuild])
        print('consumer: ' + run([os.path.join(cbuild, 'consumer')]).strip())


if __name__ == '__main__':
    main()
