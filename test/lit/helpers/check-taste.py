#!/usr/bin/env python3
"""Builds and checks the TASTE function block ilkc --taste writes.

    check-taste.py --work DIR --target eigen|c99 --model MODEL --query QUERY
                   --config CONFIG.yml --src SRC --runtime-cmake DIR
                   --cmake CMAKE [--misra] [--taste-asn1 FILE|DIR]

1. ilkc writes the package with the block (DIR/pkg, the block in taste/).
2. strict: the bridge and the user-code skeleton compile warning-free with
   gcc and clang-14 (C99 at the C99 back end's strict flags; the Eigen
   bridge as C++14 at -Wall -Wextra -pedantic -Werror); the bridge object
   references no heap or setjmp function (nor operator new).
3. make: the block's Makefile builds the bridge library (Eigen: its
   bridge object).
4. cmake: the block's CMakeLists.txt configures with the test on, builds
   the test (its own build of the bridge and solvers, with Eigen's
   allocation check for the Eigen back end) and ctest runs it: every
   solver through the bridge against the direct call at 1000 inputs.
5. user_init_pre.sh, sourced in a project directory holding a data view,
   builds the library and adds it to ORCHESTRATOR_OPTIONS; without a data
   view it stops with a message (c99 only: the script is the same for
   both back ends, and the Eigen solvers take long to compile).
6. --misra (c99): cppcheck's MISRA C:2012 addon reports nothing in the
   bridge and the skeleton (and the headers they include) but the
   deviations of docs/TASTE.md.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

import misra

STRICT_C = ['-pedantic', '-Wall', '-Wextra', '-Wconversion', '-Wshadow',
            '-Wcast-qual', '-Wstrict-prototypes', '-Wvla', '-Werror']
STRICT_CXX = ['-Wall', '-Wextra', '-pedantic', '-Werror']
FORBIDDEN = {'malloc', 'calloc', 'realloc', 'free', 'aligned_alloc', 'alloca',
             'setjmp', '_setjmp', 'longjmp', 'sigsetjmp', 'siglongjmp',
             '_Znwm', '_Znam'}


def run(cmd, env=None, cwd=None):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, env=env, cwd=cwd)
    if r.returncode != 0:
        sys.stdout.write(r.stdout)
        sys.exit('check-taste: command failed (%d): %s' % (r.returncode, ' '.join(cmd)))
    return r.stdout


def main():
    ap = argparse.ArgumentParser()
    for a in ('--work', '--target', '--model', '--query', '--config', '--src',
              '--runtime-cmake', '--cmake', '--ilkc'):
        ap.add_argument(a, required=True)
    ap.add_argument('--misra', action='store_true')
    ap.add_argument('--taste-asn1', action='append', default=[],
                    help='passed to ilkc (the project data view)')
    args = ap.parse_args()
    work = args.work
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    pkg = os.path.join(work, 'pkg')
    run([args.ilkc, args.model, args.query, '--target', args.target,
         '--taste', args.config, '-o', pkg] +
        ['--taste-asn1=' + f for f in args.taste_asn1])
    taste = os.path.join(pkg, 'taste')
    block = [f[:-len('-bridge.h')] for f in os.listdir(taste) if f.endswith('-bridge.h')][0]
    cxx = args.target == 'eigen'
    bridge = block + ('-bridge.cc' if cxx else '-bridge.c')
    inc = ['-I' + taste, '-I' + pkg, '-I' + os.path.join(taste, 'dataview')]
    eigen_inc = ['-I' + os.path.join(args.src, 'runtime', 'include'),
                 '-I/usr/include/eigen3']

    # 2. strict
    objs = []
    for cc, cxxc in (('gcc', 'g++'), ('clang-14', 'clang++-14')):
        out = os.path.join(work, 'strict', cc)
        os.makedirs(out)
        if cxx:
            obj = os.path.join(out, 'bridge.o')
            run([cxxc, '-std=c++14', '-O1'] + STRICT_CXX + inc + eigen_inc +
                ['-c', os.path.join(taste, bridge), '-o', obj])
        else:
            obj = os.path.join(out, 'bridge.o')
            run([cc, '-std=c99', '-O2'] + STRICT_C + inc +
                ['-c', os.path.join(taste, bridge), '-o', obj])
        objs.append(obj)
        run([cc, '-std=c99', '-O2'] + STRICT_C + inc +
            ['-c', os.path.join(taste, block + '.c'), '-o', os.path.join(out, 'skeleton.o')])
    for obj in objs:
        undefined = set(l.split()[-1] for l in run(['nm', '-u', obj]).splitlines() if l.strip())
        bad = undefined & FORBIDDEN
        if bad:
            sys.exit('check-taste: %s references %s' % (obj, ', '.join(sorted(bad))))
    print('strict: %s and %s.c compile with gcc and clang, no heap or setjmp' % (bridge, block))

    # 3. make
    lib = re.search(r'^bridge_library_name:\s*\'?(lib\w+\.a)', open(args.config).read(), re.M)
    lib = lib.group(1) if lib else 'lib%sbridge.a' % block
    make_vars = ['O=' + os.path.join(work, 'make')]
    if cxx:
        make_vars += ['CXXFLAGS=-O0', 'ILK_RUNTIME_INCLUDE=' +
                      os.path.join(args.src, 'runtime', 'include')]
    if cxx:
        # The solvers' source is the slow part of the Eigen library (the
        # CMake build below compiles it); the Makefile's rules and flags are
        # those of the bridge's object.
        target = os.path.join(work, 'make', 'obj', bridge + '.o')
        run(['make', '-C', taste, '-s'] + make_vars + [target])
        if not os.path.isfile(target):
            sys.exit('check-taste: make did not build %s' % target)
        print('make: built %s.o' % bridge)
    else:
        run(['make', '-C', taste, '-s'] + make_vars)
        if not os.path.isfile(os.path.join(work, 'make', lib)):
            sys.exit('check-taste: make did not build %s' % lib)
        print('make: built %s' % lib)

    # 4. cmake and the bridge test
    build = os.path.join(work, 'cmake')
    run([args.cmake, '-S', taste, '-B', build, '-G', 'Ninja',
         '-DCMAKE_BUILD_TYPE=Release', '-D%s_BUILD_TESTS=ON' % block.upper(),
         '-Dilk-runtime_DIR=' + args.runtime_cmake])
    run([args.cmake, '--build', build, '--target', block + '-bridge-test'])
    ctest = os.path.join(os.path.dirname(args.cmake), 'ctest')
    out = run([ctest if os.path.exists(ctest) else 'ctest', '--test-dir', build,
               '--output-on-failure', '-V'])
    for line in out.splitlines():
        m = re.match(r'^\d+: (.*)$', line)
        if m and (': ' in m.group(1) and 'samples' in m.group(1) or 'checks' in m.group(1)):
            print('bridge-test: ' + m.group(1))

    # 5. user_init_pre.sh (the same for both back ends: run with c99's
    # faster build)
    if cxx:
        return
    project = os.path.join(work, 'project')
    os.makedirs(os.path.join(project, 'dataview'))
    shutil.copy(os.path.join(taste, 'dataview', 'dataview-uniq.h'),
                os.path.join(project, 'dataview'))
    env = dict(os.environ)
    env['%s_DIR' % block.upper()] = taste
    env['ORCHESTRATOR_OPTIONS'] = '--before'
    env['MAKEFLAGS'] = 'CXXFLAGS=-O0 ILK_RUNTIME_INCLUDE=%s' % (
        os.path.join(args.src, 'runtime', 'include'))
    script = os.path.join(taste, 'user_init_pre.sh')
    out = run(['sh', '-c', '. "%s" >/dev/null && echo "$ORCHESTRATOR_OPTIONS"' % script],
              env=env, cwd=project)
    linked = re.findall(r'-l x86_partition:(\S+)', out)
    for l in linked:
        if not os.path.isfile(l):
            sys.exit('check-taste: user_init_pre.sh links %s, which it did not build' % l)
    print('user_init_pre.sh: ' + out.strip().replace(taste, '<taste>'))
    shutil.rmtree(os.path.join(project, 'dataview'))
    r = subprocess.run(['sh', '-c', '. "%s"' % script], env=env, cwd=project,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    print('user_init_pre.sh without a data view: exit %d: %s' %
          (r.returncode, r.stdout.strip().replace(project, '<project>')))

    # 6. MISRA
    if args.misra:
        out = run(['cppcheck', '--addon=misra', '--std=c99', '-q',
                   '--max-configs=1'] + inc +
                  [os.path.join(taste, bridge), os.path.join(taste, block + '.c')])
        robot = [f[:-2] for f in os.listdir(pkg)
                 if f.endswith('.c') and not f.endswith('_batch.c')]

        def key_of(f):
            key = f.replace(block, '<block>', 1) if f.startswith(block) else f
            key = key[3:] if key.startswith('../') else key
            return '<robot>.h' if robot and key == robot[0] + '.h' else key
        deviated = misra.check('check-taste', out, taste, key_of,
                               os.path.join(args.src, 'docs', 'TASTE.md'))
        print('misra: no violation in %s and %s.c (%d documented deviations)'
              % (bridge, block, deviated))


if __name__ == '__main__':
    main()
