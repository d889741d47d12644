#!/usr/bin/env python3
"""Checks a closed-form IK solver (method: analytic) through its C99 package.

    check-closed-form.py --work DIR --model MODEL --query QUERY
        [--position] [--free-coord C] [--site BODY NAME X,Y,Z]
        [--targets N] [--complete N] [--starts N] [--agree N]

The query defines fk (pose of the tip wrt the base), ikc (the closed form)
and ikn (numeric IK of the same frames). --site writes a copy of an MJCF
model into DIR with a site NAME in body BODY (the shared MJCF legs have no
foot frame). Then:

1. ilkc writes the C99 package; Inputs/closed-form-check.c is compiled
   against it (gcc -std=c99 -Wall -Wextra -Werror) and run: correctness
   against the package's FK, completeness against numeric IK from random
   guesses, degenerate targets (see that file).
2. --agree N: at N reachable targets, ilk-run -O2 (ILK's evaluator) and the
   compiled solver give the same outputs (relative to max(1, |x|), 1e-12).
"""
import argparse
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
HARNESS = os.path.join(os.path.dirname(HERE), 'CodeGen', 'Inputs',
                       'closed-form-check.c')


def run(cmd):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    if r.returncode != 0:
        sys.stdout.write(r.stdout)
        sys.exit('check-closed-form: command failed (%d): %s'
                 % (r.returncode, ' '.join(cmd)))
    return r.stdout


def numbers(text):
    out = []
    for line in text.splitlines():
        try:
            out += [float(t) for t in line.split()]
        except ValueError:
            pass  # a header line (name: type)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--work', required=True)
    ap.add_argument('--model', required=True)
    ap.add_argument('--query', required=True)
    ap.add_argument('--position', action='store_true')
    ap.add_argument('--free-coord', type=int, default=-1)
    ap.add_argument('--site', nargs=3)
    ap.add_argument('--targets', type=int, default=10000)
    ap.add_argument('--complete', type=int, default=1000)
    ap.add_argument('--starts', type=int, default=200)
    ap.add_argument('--agree', type=int, default=0)
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    model = a.model
    if a.site:
        body, name, pos = a.site
        text = open(model).read()
        m = re.search(r'<body name="%s"[^>]*>' % re.escape(body), text)
        if not m:
            sys.exit('check-closed-form: no body %s in %s' % (body, model))
        site = '<site name="%s" pos="%s"/>' % (name, pos.replace(',', ' '))
        text = text[:m.end()] + site + text[m.end():]
        model = os.path.join(a.work, os.path.basename(model))
        with open(model, 'w') as f:
            f.write(text)
    pkg = os.path.join(a.work, 'pkg')
    run(['ilkc', model, a.query, '--target', 'c99', '-o', pkg])
    robot = [f[:-len('_batch.c')] for f in os.listdir(pkg)
             if f.endswith('_batch.c')][0]
    header = open(os.path.join(pkg, robot + '.h')).read()
    sols = re.search(r'(\w+) \*solutions', header).group(1)
    kinds = re.search(r'(\w+) \*kinds', header).group(1)
    defs = open(os.path.join(pkg, 'robot-defs.h')).read()
    exe = os.path.join(a.work, 'check')
    cmd = ['gcc', '-std=c99', '-O2', '-Wall', '-Wextra', '-Werror',
           '-DROBOT=' + robot, '-DROBOT_HEADER="%s.h"' % robot,
           '-DPOSITION_ONLY=%d' % a.position, '-DFREE_COORD=%d' % a.free_coord,
           '-DSOLS_T=' + sols, '-DKINDS_T=' + kinds,
           '-DTARGETS=%d' % a.targets, '-DCOMPLETE=%d' % a.complete,
           '-DSTARTS=%d' % a.starts, '-I' + pkg, HARNESS,
           os.path.join(pkg, robot + '.c'), os.path.join(pkg, 'ilk', 'ilk_ik.c'),
           '-lm', '-o', exe]
    if '_joint_lower' not in defs:
        cmd.insert(1, '-DNO_LIMITS')
    run(cmd)
    r = subprocess.run([exe], stdout=subprocess.PIPE, universal_newlines=True)
    sys.stdout.write(r.stdout)
    failed = r.returncode != 0

    if a.agree:
        ilk = os.path.join(a.work, 'm.ilk')
        run(['ilk-translate', model, '--query', a.query, '-o', ilk])
        worst = 0.0
        for line in run([exe, '--targets', str(a.agree)]).splitlines():
            t = line.split()
            args = ['--arg', 'desired_position=' + ','.join(t[0:3])]
            if not a.position:
                args += ['--arg', 'desired_orientation=' + ','.join(t[3:12])]
            if a.free_coord >= 0:
                args += ['--arg', 'free_position=' + t[12]]
            want = numbers(run(['ilk-run', '-O2', ilk, '--function', 'ikc'] +
                               args))
            got = numbers(run([exe, '--at'] + t))
            if len(want) != len(got):
                sys.exit('check-closed-form: %d outputs from ilk-run, %d from '
                         'the package' % (len(want), len(got)))
            for x, y in zip(want, got):
                worst = max(worst, abs(x - y) / max(1.0, abs(x), abs(y)))
        print('interpreter: %d targets, max relative difference %.3g'
              % (a.agree, worst))
        failed |= not worst <= 1e-12
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
