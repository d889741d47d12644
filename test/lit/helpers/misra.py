"""cppcheck's MISRA C:2012 findings against a doc's table of deviations.

Shared by check-c99.py (docs/C99.md) and check-taste.py (docs/TASTE.md): a
deviation table row reads `| <rule> | `<file>` | ...`, and a finding is
allowed when its file's key (a name with `<robot>`/`<block>` for the
generated part) is listed for its rule.
"""
import os
import re
import sys


def deviations(doc):
    """Rule -> files it is allowed in, from the deviation table of \\p doc."""
    allowed = {}
    for m in re.finditer(r'^\| (\d+\.\d+) \| `([^`]+)` \|', open(doc).read(), re.M):
        allowed.setdefault(m.group(1), set()).add(m.group(2))
    return allowed


def check(tool, out, base, key_of, doc):
    """Exits with the violations in cppcheck output \\p out (paths relative to
    \\p base; \\p key_of maps one to its table key); returns the number of
    documented deviations."""
    allowed = deviations(doc)
    found, deviated = [], 0
    for m in re.finditer(r'^(\S+?):(\d+):\d+: .*\[misra-c2012-(\d+\.\d+)\]', out, re.M):
        f, rule = os.path.relpath(os.path.normpath(m.group(1)), base), m.group(3)
        if key_of(f) in allowed.get(rule, ()):
            deviated += 1
            continue
        found.append('%s:%s: rule %s' % (f, m.group(2), rule))
    if re.search(r'\b(error|warning):', out) or found:
        sys.stdout.write(out)
        sys.exit('%s: MISRA C:2012 violations: %s' % (tool, '; '.join(found)))
    return deviated
