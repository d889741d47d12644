#!/usr/bin/env python3
"""ilkc --fp-contract=fast against the default, on one bench robot.

    check-fp-contract.py --ilkc ILKC --work DIR MODEL QUERY

Generates the C99 package of the bench query QUERY (solvers `pose` and
`pose_jac`) twice, as default and with --fp-contract=fast, builds each with
its own Makefile at -O2 -mfma, and runs a driver that prints the pose and
Jacobian of 200 configurations through the single solver and through the
batch entry point (1,000 configurations, one and two threads):

- contraction happened (some value differs from the default build's), and
  every value is within --bound (2e-15) of it, relative to max(1, |value|);
- the contracted build is deterministic: two runs, and one and two batch
  threads, print the same bits;
- the contracted package's own tests pass (`make test`: batch against
  single calls within 2e-15, poses against ILK's evaluator).
Prints the largest difference.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

DRIVER = r'''
#include "%(robot)s.h"

#include <stdio.h>
#include <stdlib.h>

static unsigned long rng = 7UL;
static double uniform(void) {
  rng = rng * 6364136223846793005UL + 1442695040888963407UL;
  return ((double)(rng >> 11) / 9007199254740992.0) * 6.0 - 3.0;
}

int main(int argc, char **argv) {
  const unsigned threads = (unsigned)atoi(argv[1]);
  const size_t n = 1000U, dofs = %(dofs_macro)s, cols = sizeof(%(jac)s) / 48U;
  double *q = malloc(sizeof(double) * dofs * n);
  double *t = malloc(sizeof(double) * 12U * n);
  double *j = malloc(sizeof(double) * 6U * cols * n);
  ilk_batch_options o = {1U, ILK_BATCH_SOA, 0U};
  size_t k, e;
  (void)argc;
  o.threads = threads;
  for (k = 0U; k < n; k++) {
    for (e = 0U; e < dofs; e++) {
      q[e * n + k] = uniform();
    }
  }
  for (k = 0U; k < 200U; k++) {
    %(robot)s_joint_state x;
    ilk_pose_t p;
    %(jac)s jac;
    for (e = 0U; e < dofs; e++) {
      x.data[e] = q[e * n + k];
    }
    %(robot)s_pose_jac(&x, &p, &jac);
    for (e = 0U; e < 12U; e++) {
      printf("%%.17g\n", p.data[e]);
    }
    for (e = 0U; e < 6U * cols; e++) {
      printf("%%.17g\n", jac.data[e]);
    }
  }
  if (%(robot)s_pose_jac_batch(n, q, t, j, &o) != 0) {
    return 1;
  }
  for (k = 0U; k < 12U * n; k++) {
    printf("%%.17g\n", t[k]);
  }
  for (k = 0U; k < 6U * cols * n; k++) {
    printf("%%.17g\n", j[k]);
  }
  free(q);
  free(t);
  free(j);
  return 0;
}
'''


def run(cmd, **kw):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, **kw)
    if r.returncode:
        sys.exit('check-fp-contract: %s failed:\n%s' % (' '.join(cmd),
                                                       r.stdout))
    return r.stdout


def build(args, name, extra):
    pkg = os.path.join(args.work, name)
    shutil.rmtree(pkg, ignore_errors=True)
    run([args.ilkc, args.model, args.query, '--target', 'c99', '-o', pkg] +
        extra)
    robot = [f[:-2] for f in os.listdir(pkg)
             if f.endswith('.c') and not f.endswith('_batch.c')][0]
    header = open(os.path.join(pkg, robot + '.h')).read()
    jac = re.search(r'void %s_pose_jac\([^)]*ilk_pose_t \*\w+, (\w+) \*' %
                    robot, header).group(1)
    dofs = re.search(r'#define (\w+_DOFS_COUNT) ', open(
        os.path.join(pkg, 'robot-defs.h')).read()).group(1)
    with open(os.path.join(pkg, 'driver.c'), 'w') as f:
        f.write(DRIVER % {'robot': robot, 'jac': jac, 'dofs_macro': dofs})
    flags = ['CFLAGS=-O2 -mfma -fopenmp', 'LDFLAGS=-fopenmp']
    run(['make', '-s', '-C', pkg] + flags)
    fpflags = re.search(r'^FPFLAGS \?= (.*)$', open(
        os.path.join(pkg, 'Makefile')).read(), re.M).group(1).split()
    exe = os.path.join(pkg, 'driver')
    libdir = os.path.join(pkg, 'build', 'make')
    lib = [f for f in os.listdir(libdir) if f.endswith('.a')][0]
    run(['gcc', '-std=c99', '-O2', '-mfma', '-fopenmp'] + fpflags +
        ['-I' + pkg, os.path.join(pkg, 'driver.c'), '-o', exe,
         os.path.join(libdir, lib), '-lm'])
    return pkg, exe, fpflags


def numbers(text):
    return [float(x) for x in text.split()]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--ilkc', required=True)
    ap.add_argument('--work', required=True)
    ap.add_argument('--bound', type=float, default=2e-15)
    ap.add_argument('model')
    ap.add_argument('query')
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    _, off_exe, off_flags = build(args, 'off', [])
    fast_pkg, fast_exe, fast_flags = build(args, 'fast',
                                           ['--fp-contract=fast'])
    if '-ffp-contract=off' not in off_flags or \
            '-ffp-contract=fast' not in fast_flags:
        sys.exit('check-fp-contract: FPFLAGS %s / %s' % (off_flags,
                                                         fast_flags))
    off = numbers(run([off_exe, '1']))
    fast = run([fast_exe, '1'])
    if run([fast_exe, '1']) != fast or run([fast_exe, '2']) != fast:
        sys.exit('check-fp-contract: the contracted build is not '
                 'deterministic')
    fast = numbers(fast)
    worst, differ = 0.0, 0
    for a, b in zip(off, fast):
        d = abs(a - b) / max(1.0, abs(a))
        worst = max(worst, d)
        differ += a != b
    if len(off) != len(fast) or not worst <= args.bound:
        sys.exit('check-fp-contract: %d values, largest difference %g' % (
            len(off), worst))
    if not differ:
        sys.exit('check-fp-contract: no value changed: nothing contracted')
    run(['make', '-s', '-C', fast_pkg, 'test', 'CFLAGS=-O2 -mfma -fopenmp',
         'LDFLAGS=-fopenmp'])
    print('fp-contract: %d values, %d contracted differently, largest '
          'difference %.3g (bound %g); deterministic; package tests '
          'pass' % (len(off), differ, worst, args.bound))


if __name__ == '__main__':
    main()
