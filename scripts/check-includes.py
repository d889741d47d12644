#!/usr/bin/env python3
"""Fails on an #include that docs/Architecture.md does not allow.

  scripts/check-includes.py [SRC]

Every source of the compiler belongs to a library: lib/<L>/ and
include/ilk/<L>/ to L, tools/ to the drivers, runtime/ to the runtime. A
library may include its own headers and those of the libraries LAYERS allows
it; the runtime includes nothing of the compiler; the drivers only the tool
bodies and Support. EXCEPTIONS would be known wrong arrows, each with
the issue that removes it: a new one fails, and so does an exception that is
gone (delete its line); there are none. The tools include of lib/Target only
its registry (REGISTRIES). unittests/, bench/ and fuzz/ may include anything.
"""
import os
import re
import sys

# Who may include whom (besides itself): the table of docs/Architecture.md.
LAYERS = {
    "Support": set(),
    "IR": {"Support"},
    "Interp": {"IR", "Support", "runtime"},
    "Passes": {"Interp", "IR", "Support"},
    "Parse": {"IR", "Support"},
    "Export": {"Parse", "IR", "Support"},
    "DConv": {"Support"},
    "CodeGen": {"Interp", "IR", "Support"},
    "Target": {"CodeGen", "Interp", "IR", "Support"},
    "Taste": {"Target", "CodeGen", "DConv", "Parse", "IR", "Support"},
    "Tools": {"Taste", "Target", "CodeGen", "DConv", "Export", "Parse",
              "Passes", "Interp", "IR", "Support", "runtime"},
    "drivers": {"Tools", "Support"},
    "runtime": set(),
}

# Known wrong arrows (file, included header); docs/Architecture.md lists
# them.
EXCEPTIONS = set()

# Of these libraries, the tools see only the registry: a back end is reached
# through its Targets.def row, never by its own header.
REGISTRIES = {"Target": {"ilk/Target/Targets.h"}}

INCLUDE = re.compile(r'^\s*#\s*include\s+[<"](ilk/[^">]+)[">]')


def layer_of_file(path):
    p = path.split("/")
    if p[0] == "lib" and len(p) > 2:
        return p[1]
    if p[0] == "include" and len(p) > 3 and p[1] == "ilk":
        return p[2]
    if p[0] == "tools":
        return "drivers"
    if p[0] == "runtime":
        return "runtime"
    return None


def layer_of_header(inc):
    p = inc.split("/")
    if p[1] in ("runtime", "eigen") or p[1].startswith("ilk_"):
        return "runtime"
    if len(p) == 2:  # a generated header of the build (ilk/VCSRevision.h)
        return "Support"
    return p[1]


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..")
    src = os.path.abspath(src)
    bad, seen = [], set()
    for top in ("lib", "include", "tools", "runtime"):
        for d, _, files in os.walk(os.path.join(src, top)):
            for f in sorted(files):
                if not f.endswith((".cpp", ".h", ".def", ".c")):
                    continue
                path = os.path.relpath(os.path.join(d, f), src)
                if "/Templates/" in path:  # generated code's text
                    continue
                layer = layer_of_file(path)
                if layer is None:
                    continue
                for no, line in enumerate(open(os.path.join(src, path),
                                               encoding="utf-8"), 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    inc = m.group(1)
                    to = layer_of_header(inc)
                    if (layer in ("Tools", "drivers") and to in REGISTRIES and
                            inc not in REGISTRIES[to]):
                        bad.append("%s:%d: error: the tools reach %s only "
                                   "through %s; docs/Architecture.md" %
                                   (path, no, to,
                                    ", ".join(sorted(REGISTRIES[to]))))
                        continue
                    if to == layer or to in LAYERS.get(layer, set()):
                        continue
                    if (path, inc) in EXCEPTIONS:
                        seen.add((path, inc))
                        continue
                    bad.append("%s:%d: error: %s may not include %s (%s); "
                               "docs/Architecture.md" %
                               (path, no, layer, inc, to))
    for path, inc in sorted(EXCEPTIONS - seen):
        bad.append("%s: error: the exception for '%s' is no longer needed: "
                   "delete it from scripts/check-includes.py and "
                   "docs/Architecture.md" % (path, inc))
    for b in bad:
        print(b)
    if not bad:
        print("== includes: every arrow is allowed (%d known exceptions)" %
              len(EXCEPTIONS))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
