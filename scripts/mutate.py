#!/usr/bin/env python3
"""Mutation campaign over ILK's translation chains.

Mutates seed models and modules (numbers, names, axes, lines, bytes) and runs
each mutant through two chains, checking what must hold for any input:

  models:  KinDSL -> ILK, KinDSL -> URDF -> KinDSL; the pose of the default
           query's frames must agree (1e-9) across the three models at random
           joint positions (matched by joint name);
  modules: ILK -> verify -> ilk-run --check-pipeline=O2 -> --emit-eigen, and
           every --compile-every'th package compiled with -fsyntax-only.

Every tool must end within the time limit, exit 0 or 1, and give errors that
name a location or the tool; "this is a bug in ILK" is a finding. Findings go
to WORK/findings/ with the command that failed.

  scripts/mutate.py [--bin build/release/bin] [--work build/mutate]
                    [--count 1000] [--seed 1] [--compile-every 25]
"""
import argparse
import glob
import math
import os
import random
import re
import subprocess
import sys

LOCATED = re.compile(r'^(\S.*?:\d+:\d+: |[\w-]+: )(error|warning|note): ')
TRICKY_NAMES = ['a??/', 'b??=', 'x: y', 'q #c', 'sin_q', 'dofs_count',
                'joint_state', 'ik_J', 'class', 'mc', 'n' * 300, 'fr_x',
                'j_a', 'a', '-', 'l2']
TRICKY_NUMBERS = ['0', '-0', '0.0', '1e308', '-1e308', '1e-320', '1e400',
                  '1e12', '1e13', '3.141592653589793', 'PI', '-PI/2.0',
                  '1e-5', '0.99999999999', '1', '-1', '2']


class Campaign:
    def __init__(self, args):
        self.args = args
        self.bin = os.path.abspath(args.bin)
        self.work = os.path.abspath(args.work)
        self.rng = random.Random(args.seed)
        self.counts = {'mutants': 0, 'accepted': 0, 'rejected': 0,
                       'compared': 0, 'pipeline_checked': 0, 'compiled': 0,
                       'findings': 0}
        os.makedirs(os.path.join(self.work, 'findings'), exist_ok=True)

    # -- running tools ----------------------------------------------------
    def run(self, tool, argv, name):
        cmd = [os.path.join(self.bin, tool)] + argv
        try:
            r = subprocess.run(cmd, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, timeout=self.args.timeout)
        except subprocess.TimeoutExpired:
            self.finding(name, cmd, 'timeout after %d s' % self.args.timeout)
            return None
        err = r.stderr.decode('utf-8', 'replace')
        if r.returncode not in (0, 1):
            self.finding(name, cmd, 'exit status %d\n%s' % (r.returncode, err))
            return None
        if 'bug in ILK' in err:
            self.finding(name, cmd, 'internal error\n' + err)
            return None
        for line in err.splitlines():
            if ('error:' in line or 'warning:' in line) and not LOCATED.match(line):
                if line.startswith(('error: unexpected', 'error: expected')):
                    continue  # --verify-diagnostics output
                self.finding(name, cmd, 'unlocated diagnostic: ' + line)
                return None
        return r

    def finding(self, name, cmd, what):
        self.counts['findings'] += 1
        path = os.path.join(self.work, 'findings', '%s.txt' % name)
        with open(path, 'w') as f:
            f.write(' '.join(cmd) + '\n' + what + '\n')
        print('FINDING %s: %s' % (name, what.splitlines()[0]), flush=True)

    # -- mutations --------------------------------------------------------
    def mutate(self, text):
        r = self.rng
        lines = text.split('\n')
        for _ in range(1 if r.random() < 0.7 else r.randint(2, 3)):
            op = r.random()
            numbers = [m for m in re.finditer(r'-?\d+(\.\d+)?(e-?\d+)?', text)]
            names = [m for m in re.finditer(r'[A-Za-z_][A-Za-z0-9_]*', text)]
            if op < 0.35 and numbers:
                m = r.choice(numbers)
                text = text[:m.start()] + r.choice(TRICKY_NUMBERS + [
                    repr(r.uniform(-5, 5))]) + text[m.end():]
            elif op < 0.55 and names:
                m = r.choice(names)
                text = text[:m.start()] + r.choice(TRICKY_NAMES + [
                    names[r.randrange(len(names))].group(0)]) + text[m.end():]
            elif op < 0.65:
                # An axis just off a coordinate axis, or a random one.
                text = re.sub(r'axis \[[^\]]*\]', lambda _: 'axis [%s]' % ', '.join(
                    r.choice([['0', '1', '1e-5'], ['1', '0', '0'], [
                        repr(r.uniform(-1, 1)) for _ in range(3)]])), text, count=1)
            elif op < 0.8 and len(lines) > 2:
                lines = text.split('\n')
                i = r.randrange(len(lines))
                if r.random() < 0.5:
                    del lines[i]
                else:
                    lines.insert(i, lines[r.randrange(len(lines))])
                text = '\n'.join(lines)
            else:
                b = bytearray(text.encode('utf-8', 'replace'))
                if b:
                    b[r.randrange(len(b))] = r.choice(b'{}()[],;:=@%<>"\'\\#?/ \n\t\x00\xff')
                text = b.decode('utf-8', 'replace')
        return text

    # -- chain 1: models --------------------------------------------------
    def model_chain(self, seed_text, name):
        d = os.path.join(self.work, 'm')
        os.makedirs(d, exist_ok=True)
        src = os.path.join(d, name + '.kindsl')
        with open(src, 'w') as f:
            f.write(seed_text)
        ilk = os.path.join(d, name + '.ilk')
        r = self.run('ilk-translate', ['--import-kindsl', src, '-o', ilk], name)
        if r is None:
            return
        if r.returncode != 0:
            self.counts['rejected'] += 1
            return
        self.counts['accepted'] += 1
        urdf = os.path.join(d, name + '.urdf')
        back = os.path.join(d, name + '.back.kindsl')
        for argv, what in ((['--emit-urdf', src, '-o', urdf], 'URDF export'),
                           (['--emit-kindsl', urdf, '-o', back], 'KinDSL export')):
            r = self.run('ilk-translate', argv, name)
            if r is None:
                return
            if r.returncode != 0:
                self.finding(name, argv, what + ' of an accepted model failed\n' +
                             r.stderr.decode('utf-8', 'replace'))
                return
        text = open(ilk).read()
        m = re.search(r'pose<@("[^"]*"|[\w.-]+) wrt @("[^"]*"|[\w.-]+)>', text)
        if not m:
            return
        tip, base = (x.strip('"') for x in m.groups())
        robot = re.search(r'module @("[^"]*"|[\w.-]+)', text).group(1)
        bare = lambda n: n[3:] if n.startswith('fr_') else n
        back_text = open(back).read()
        ktip = 'urdf_' + bare(tip) if re.search(r'\burdf_%s\s*\{' % re.escape(bare(tip)), back_text) else tip
        kbase = 'urdf_' + bare(base) if re.search(r'\burdf_%s\s*\{' % re.escape(bare(base)), back_text) else base
        variants = [('kindsl', src, tip, base), ('urdf', urdf, bare(tip), bare(base)),
                    ('back', back, ktip, kbase)]
        results = []
        q_named = None
        for kind, path, t, b in variants:
            query = os.path.join(d, name + '.%s.dtdsl' % kind)
            with open(query, 'w') as f:
                f.write('Robot %s\nFK fk {\n  pose : %s wrt %s\n}\n' % (robot, t, b))
            out = os.path.join(d, name + '.%s.ilk' % kind)
            flag = '--import-urdf' if kind == 'urdf' else '--import-kindsl'
            r = self.run('ilk-translate', [flag, path, '--query', query, '-o', out], name)
            if r is None:
                return
            if r.returncode != 0:
                self.finding(name, [flag, path], 'exported model does not import\n' +
                             r.stderr.decode('utf-8', 'replace'))
                return
            mod = open(out).read()
            coords = {j: int(c) for j, c in re.findall(
                r'joint @("[^"]*"|[\w.-]+) \w+ coord (\d+)', mod)}
            coords = {k.strip('"'): v for k, v in coords.items()}
            if q_named is None:
                q_named = {j: self.rng.uniform(-1.5, 1.5) for j in coords}
            q = [0.0] * (max(coords.values()) + 1 if coords else 0)
            for j, c in coords.items():
                q[c] = q_named.get(j, q_named.get(j.replace('-', '_'), 0.0))
            r = self.run('ilk-run', [out, '--function', 'fk', '--q',
                                     ','.join(repr(v) for v in q)], name)
            if r is None or r.returncode != 0:
                return
            nums = [float(x) for x in re.findall(
                r'-?\d+(?:\.\d+)?(?:e[-+]?\d+)?|nan|-?inf',
                r.stdout.decode().split('\n', 1)[1])]
            results.append(nums)
        self.counts['compared'] += 1
        for kind, nums in zip(('urdf', 'back'), results[1:]):
            worst = max((abs(a - b) for a, b in zip(results[0], nums)), default=0)
            if len(nums) != len(results[0]) or not worst <= 1e-9:
                self.finding(name, ['round trip', kind],
                             'pose differs by %r after the %s round trip' % (worst, kind))

    # -- chain 2: modules -------------------------------------------------
    def module_chain(self, seed_text, name, compile_it):
        d = os.path.join(self.work, 'i')
        os.makedirs(d, exist_ok=True)
        src = os.path.join(d, name + '.ilk')
        with open(src, 'w') as f:
            f.write(seed_text)
        r = self.run('ilk-opt', [src, '-o', os.path.join(d, name + '.v.ilk')], name)
        if r is None:
            return
        if r.returncode != 0:
            self.counts['rejected'] += 1
            return
        self.counts['accepted'] += 1
        r = self.run('ilk-run', [src, '--check-pipeline=O2', '--samples', '8'], name)
        if r is None:
            return
        self.counts['pipeline_checked'] += 1
        if r.returncode != 0:
            err = r.stderr.decode('utf-8', 'replace')
            if 'changed by the pipeline' in err:
                self.finding(name, ['check-pipeline', src], err)
                return
        opt = os.path.join(d, name + '.O2.ilk')
        r = self.run('ilk-opt', [src, '-O2', '-o', opt], name)
        if r is None or r.returncode != 0:
            return
        pkg = os.path.join(d, name + '.pkg')
        r = self.run('ilk-translate', ['--emit-eigen', opt, '-o', pkg], name)
        if r is None or r.returncode != 0 or not compile_it:
            return
        cpp = [p for p in glob.glob(os.path.join(pkg, '*.cpp'))]
        if not cpp:
            return
        self.counts['compiled'] += 1
        inc = ['-I' + pkg, '-I' + os.path.join(self.args.src, 'runtime', 'include'),
               '-I/usr/include/eigen3']
        c = subprocess.run(['c++', '-std=c++14', '-Wall', '-Wextra', '-pedantic',
                            '-Werror', '-fsyntax-only'] + inc + cpp,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        if c.returncode != 0:
            self.finding(name, ['c++', cpp[0]], 'generated code does not compile\n' +
                         c.stdout.decode('utf-8', 'replace')[:4000])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--bin', default='build/release/bin')
    ap.add_argument('--src', default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument('--work', default='build/mutate')
    ap.add_argument('--count', type=int, default=1000, help='mutants per chain')
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--timeout', type=int, default=20)
    ap.add_argument('--compile-every', type=int, default=25)
    args = ap.parse_args()
    c = Campaign(args)
    root = args.src
    shared = os.path.join(root, '..', 'shared', 'data')
    kindsl = sorted(glob.glob(os.path.join(root, 'examples', '*', '*.kindsl')) +
                    glob.glob(os.path.join(shared, 'kin-gen', 'models', 'ur5', '*.kindsl')) +
                    glob.glob(os.path.join(shared, 'kin-gen', 'models', 'cmm', '*.kindsl')) +
                    glob.glob(os.path.join(shared, 'robcogen', '*.kindsl')) +
                    glob.glob(os.path.join(root, 'test', 'lit', 'Frontend', 'Inputs', '*.kindsl')))
    ilk = sorted(glob.glob(os.path.join(root, 'examples', '*', '*.ilk')) +
                 glob.glob(os.path.join(root, 'test', 'lit', '*', 'Inputs', '*.ilk')))
    # Modules of the example robots, as the front end writes them.
    gen = os.path.join(c.work, 'seeds')
    os.makedirs(gen, exist_ok=True)
    for k in kindsl[:4]:
        out = os.path.join(gen, os.path.basename(k) + '.ilk')
        if subprocess.call([os.path.join(c.bin, 'ilk-translate'), '--import-kindsl', k,
                            '-o', out], stderr=subprocess.DEVNULL) == 0:
            ilk.append(out)
    seeds_k = [open(p, errors='replace').read() for p in kindsl]
    seeds_i = [open(p, errors='replace').read() for p in ilk]
    for i in range(args.count):
        c.counts['mutants'] += 2
        c.model_chain(c.mutate(c.rng.choice(seeds_k)), 'm%05d' % i)
        c.module_chain(c.mutate(c.rng.choice(seeds_i)), 'i%05d' % i,
                       i % args.compile_every == 0)
        if (i + 1) % 100 == 0:
            print('%d: %s' % (i + 1, c.counts), flush=True)
    print('done: %s' % c.counts)
    return 1 if c.counts['findings'] else 0


if __name__ == '__main__':
    sys.exit(main())
