#!/usr/bin/env python3
"""Times the Octave back end (docs/Octave.md): the generated function files
of the UR5 (KinDSL) and the Panda (URDF), one configuration per call and
batches of 10,000 columns, against a loop of single calls over the same
configurations, in GNU Octave. Writes a Markdown table (--out).

Usage: octave_bench.py --ilkc ILKC --work DIR --out FILE [--octave BIN]
"""
import argparse
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DATA = os.path.join(os.path.dirname(ROOT), 'shared', 'data')

ROBOTS = [
    ('UR5 (KinDSL)', os.path.join(ROOT, 'examples', 'ur5', 'ur5.kindsl'),
     os.path.join(ROOT, 'test', 'lit', 'CodeGen', 'Inputs', 'ur5.dtdsl')),
    ('Panda (URDF)', os.path.join(DATA, 'robots', 'panda.urdf'),
     os.path.join(ROOT, 'test', 'python', 'queries', 'panda.dtdsl')),
]

# Per solver: ns per configuration at N = 1 (median of calls), at
# N = 10,000 (best of 5), and of a loop of 200 single calls.
SCRIPT = r"""
addpath('%(pkg)s');
n = %(dofs)d;
rand('seed', 1);
Q = rand(n, 10000) * 2 - 1;
fns = {%(fns)s};
args = {%(args)s};
for k = 1:numel(fns)
  f = str2func(fns{k});
  a = args{k};
  A = cell(1, a);
  for i = 1:a
    A{i} = Q;
  end
  f(A{:});
  t = zeros(1, 200);
  for r = 1:200
    for i = 1:a
      A{i} = Q(:, r);
    end
    t0 = tic; f(A{:}); t(r) = toc(t0);
  end
  single = median(t);
  for i = 1:a
    A{i} = Q(:, 1:200);
  end
  t0 = tic;
  for r = 1:200
    B = cell(1, a);
    for i = 1:a
      B{i} = A{i}(:, r);
    end
    f(B{:});
  end
  loop = toc(t0) / 200;
  for i = 1:a
    A{i} = Q;
  end
  best = Inf;
  for r = 1:5
    t0 = tic; f(A{:}); best = min(best, toc(t0));
  end
  fprintf('%%s %%.6g %%.6g %%.6g\n', fns{k}, single * 1e9, loop * 1e9, ...
          best / 10000 * 1e9);
end
"""


def strip_ik(query, out):
    with open(query) as f:
        text = f.read()
    with open(out, 'w') as f:
        f.write(re.sub(r'\bIK\w+\s+\w+\s*\{[^}]*\}',
                  lambda m: m.group(0) if 'analytic' in m.group(0) else '',
                  text))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--ilkc', required=True)
    ap.add_argument('--work', required=True)
    ap.add_argument('--out', required=True)
    ap.add_argument('--octave', default='octave-cli')
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    rows = []
    for label, model, query in ROBOTS:
        if not os.path.exists(model):
            continue
        name = re.sub(r'\W', '_', label.split()[0].lower())
        pkg = os.path.join(a.work, name)
        q = strip_ik(query, os.path.join(a.work, name + '.dtdsl'))
        subprocess.run([a.ilkc, model, q, '--target', 'octave', '-o', pkg],
                       check=True, stdout=subprocess.DEVNULL)
        fns, nargs, dofs = [], [], 0
        for f in sorted(os.listdir(pkg)):
            if not f.endswith('.m') or f.endswith('_info.m'):
                continue
            with open(os.path.join(pkg, f)) as src:
                head = src.read()
            m = re.match(r'function .*?\((.*)\)', head)
            fns.append(f[:-2])
            nargs.append(len(m.group(1).split(',')))
            dofs = int(re.search(r'ilk\.batch_size\(\S+ q, (\d+),',
                                 head).group(1))
        script = SCRIPT % {
            'pkg': pkg, 'dofs': dofs,
            'fns': ', '.join("'%s'" % f for f in fns),
            'args': ', '.join(str(n) for n in nargs)}
        r = subprocess.run([a.octave, '--no-gui', '--norc', '--quiet',
                            '--eval', script], stdout=subprocess.PIPE,
                           universal_newlines=True, check=True)
        for line in r.stdout.split('\n'):
            if line.strip():
                fn, single, loop, batch = line.split()
                rows.append((label, fn, float(single), float(loop),
                             float(batch)))
    ver = subprocess.run([a.octave, '--version'], stdout=subprocess.PIPE,
                         universal_newlines=True).stdout.split('\n')[0]
    lines = ['Octave back end, %s: ns per configuration.' % ver, '',
             '| robot | solver | N = 1 (one call) | loop of single calls '
             '| N = 10,000 | loop / batch |',
             '|---|---|---:|---:|---:|---:|']
    for label, fn, single, loop, batch in rows:
        lines.append('| %s | %s | %.0f | %.0f | %.1f | %.0fx |' % (
            label, fn, single, loop, batch, loop / batch))
    text = '\n'.join(lines) + '\n'
    with open(a.out, 'w') as f:
        f.write(text)
    sys.stdout.write(text)


if __name__ == '__main__':
    main()
