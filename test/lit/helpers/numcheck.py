#!/usr/bin/env python3
"""Numeric FileCheck: compares the rows of numbers a tool prints with rows
written in a test file.

    numcheck.py TEST_FILE PREFIX TOLERANCE < output

Every line `<comment> PREFIX: ...` of TEST_FILE (comment is ';', '//' or
'#') is matched in order against the output. A line holding only numbers
must match the next output line holding numbers, element by element within
the absolute TOLERANCE; any other line must appear, as a substring, in some
later output line. Exits 1 with a message on the first mismatch.
"""
import re
import sys


def numbers(line):
    try:
        return [float(t) for t in line.split()] if line.split() else None
    except ValueError:
        return None


def main():
    test, prefix, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
    pat = re.compile(r'^\s*(?:;|//|#)\s*' + re.escape(prefix) + r':(.*)$')
    expected = [m.group(1).strip() for m in map(pat.match, open(test)) if m]
    if not expected:
        sys.exit('numcheck: no %s: lines in %s' % (prefix, test))
    out = sys.stdin.read().splitlines()
    pos = 0
    for want in expected:
        wn = numbers(want)
        while pos < len(out):
            line = out[pos]
            pos += 1
            if wn is None:
                if want in line:
                    break
                continue
            got = numbers(line)
            if got is None:
                continue
            if len(got) != len(wn) or any(abs(a - b) > tol for a, b in zip(got, wn)):
                sys.exit('numcheck: expected %s (within %g)\n          got %s'
                         % (want, tol, line.strip()))
            break
        else:
            sys.exit('numcheck: expected "%s" not found' % want)


if __name__ == '__main__':
    main()
