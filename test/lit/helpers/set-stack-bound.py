#!/usr/bin/env python3
"""Sets a C99 package's stack bound to its measured worst case plus DELTA.

    set-stack-bound.py PACKAGE FUNCTION DELTA

Reads the worst case of FUNCTION (the larger of the built and the -O0
figure) from PACKAGE/evidence/evidence.json, which `make evidence` wrote,
and rewrites <FUNCTION>_STACK_BYTES in PACKAGE/<robot>.h to it plus DELTA:
the evidence's negative check (c99-evidence.test) lowers it to one byte
below what the solver needs.
"""
import json
import os
import re
import sys


def main():
    pkg, fn, delta = sys.argv[1], sys.argv[2], int(sys.argv[3])
    data = json.load(open(os.path.join(pkg, 'evidence', 'evidence.json')))
    entry = [s for s in data['stack'] if s['function'] == fn]
    if not entry:
        sys.exit('set-stack-bound: no solver %s in the evidence' % fn)
    worst = max(entry[0]['bytes'], entry[0]['bytes_O0'])
    macro = entry[0]['macro']
    headers = [f for f in os.listdir(pkg) if f.endswith('.h') and
               macro in open(os.path.join(pkg, f)).read()]
    if len(headers) != 1:
        sys.exit('set-stack-bound: %s is not in one header' % macro)
    path = os.path.join(pkg, headers[0])
    text, n = re.subn(r'^#define %s \d+U$' % macro,
                      '#define %s %dU' % (macro, worst + delta),
                      open(path).read(), flags=re.M)
    if n != 1:
        sys.exit('set-stack-bound: no #define %s in %s' % (macro, path))
    open(path, 'w').write(text)
    print('%s = %d (worst case %d %+d)' % (macro, worst + delta, worst, delta))


if __name__ == '__main__':
    main()
