#!/usr/bin/env python3
"""Cross-checks ILK's reading of ASN.1 modules against asn1c's.

    asn1c-compare.py [--asn1c ASN1C] --summary SUMMARY.txt --work DIR
                     FILE.asn|DIR...

SUMMARY.txt is what ILK printed for the files (asn1::printSchemaSummary,
`ilk-dconv --asn1 F.asn... --print-asn1`): one line per type assignment,
`Module.Type ::= KIND`, then `  field KIND` for each field of a SEQUENCE or
CHOICE (KIND: REAL, INTEGER, BOOLEAN, ENUMERATED, CHOICE, SEQUENCE,
SEQUENCE OF, OCTET STRING or the name of a referenced type; a SEQUENCE OF
field adds its element's KIND). This script copies the files into DIR (a
directory argument stands for its *.asn files, in name order), has Debian's
`asn1c -E` (0.9.28) parse them all together, since imports need the imported
modules, rewrites the modules asn1c prints into the same listing and
compares. It prints `asn1c-compare: N modules, M types agree`, or a diff and
exits with 1.

asn1c 0.9.28 reads no real number with both a fraction and an exponent
(`1.7976931348623157e+308`), and no real number at all as the value of a
value assignment; the copies have the former in integer-mantissa form
(`17976931348623157E292`) and the latter as the integer nearest to them
(values are not compared: asn1c -E prints them, the summary does not).
"""

import argparse
import difflib
import os
import re
import shutil
import subprocess
import sys

# A real with a fraction (possibly empty) and an exponent, not part of a name.
REAL_EXP = re.compile(r"(?<![A-Za-z0-9_.])(\d+)\.(\d*)[eE]([+-]?\d+)")
# A value assignment `name Type ::= <real>`: name lower-case, type upper-case.
REAL_VALUE = re.compile(
    r"(?m)(^|[\s;])([a-z][A-Za-z0-9-]*\s+[A-Z][A-Za-z0-9.-]*\s*::=\s*)"
    r"(-?)\s*(\d+\.\d*(?:[eE][+-]?\d+)?|\d+[eE][+-]?\d+)")


def integer_mantissa(m):
    digits = (m.group(1) + m.group(2)).lstrip("0") or "0"
    return "%sE%d" % (digits, int(m.group(3)) - len(m.group(2)))


def asn1c_readable(text):
    def value(m):
        try:  # the sign applied to the number: asn1c reads no "-0"
            v = int(round(float(m.group(3) + m.group(4))))
        except OverflowError:
            v = 0
        return m.group(1) + m.group(2) + str(v)
    return REAL_EXP.sub(integer_mantissa, REAL_VALUE.sub(value, text))


TOKEN = re.compile(r"""
    (?P<skip>\s+|--[^\n]*|/\*.*?\*/)
  | (?P<tok>::=|\.\.\.|\.\.|[{}()\[\],;:.|<>@!^&=-]
      |[A-Za-z](?:[A-Za-z0-9]|-(?=[A-Za-z0-9]))*
      |\d+(?:\.\d*)?(?:[eE][+-]?\d+)?
      |"[^"]*"|'[^']*'[BH]?
      |\S)
""", re.S | re.X)


class Asn1cOutput:
    """The modules `asn1c -E` prints, read back into summary lines."""

    def __init__(self, text):
        self.toks = [m.group("tok") for m in TOKEN.finditer(text)
                     if m.group("tok")]
        self.pos = 0

    def peek(self, n=0):
        p = self.pos + n
        return self.toks[p] if p < len(self.toks) else None

    def next(self):
        t = self.peek()
        if t is None:
            raise ValueError("unexpected end of asn1c's output")
        self.pos += 1
        return t

    def expect(self, t):
        got = self.next()
        if got != t:
            raise ValueError("expected %r in asn1c's output, found %r (token %d)"
                             % (t, got, self.pos))

    def skip_balanced(self, open_, close):
        self.expect(open_)
        depth = 1
        while depth:
            t = self.next()
            depth += (t == open_) - (t == close)

    def modules(self):
        """[(module name, [summary lines])] in the order printed."""
        mods = []
        while self.peek() is not None:
            name = self.next()
            while self.next() != "::=":
                pass
            self.expect("BEGIN")
            lines = []
            while self.peek() != "END":
                self.assignment(name, lines)
            self.next()
            mods.append((name, lines))
        return mods

    def assignment(self, module, lines):
        name = self.next()
        if name in ("IMPORTS", "EXPORTS"):
            while self.next() != ";":
                pass
            return
        if self.peek() == "{":  # formal parameters
            self.skip_balanced("{", "}")
        if self.peek() == "::=":
            self.next()
            kind, fields, _ = self.type()
            lines.append("%s.%s ::= %s" % (module, name, kind))
            for fname, fkind, elem in fields:
                lines.append("  %s %s" % (fname, fkind if elem is None
                                          else fkind + " " + elem))
            return
        self.type()  # a value assignment, not listed
        self.expect("::=")
        self.value()

    def value(self):
        if self.peek() == "{":
            self.skip_balanced("{", "}")
            return
        if self.next() == "-":
            self.next()

    def type(self):
        """(kind, fields, element kind of a SEQUENCE OF or None)."""
        t = self.next()
        fields, elem = [], None
        if t == "[":  # a tag
            while self.next() != "]":
                pass
            if self.peek() in ("IMPLICIT", "EXPLICIT"):
                self.next()
            return self.type()
        if t in ("SEQUENCE", "SET") and self.peek() != "{":
            if self.peek() == "(":
                self.skip_balanced("(", ")")
            elif self.peek() == "SIZE":
                self.next()
                self.skip_balanced("(", ")")
            self.expect("OF")
            if re.match(r"[a-z]", self.peek() or "") and self.peek(1) not in (
                    ",", "}", "(", None):
                self.next()  # an element name
            elem = self.type()[0]
            kind = t + " OF"
        elif t in ("SEQUENCE", "SET", "CHOICE"):
            fields = self.fields()
            kind = t
        elif t in ("INTEGER", "ENUMERATED", "BIT"):
            if t == "BIT":
                self.expect("STRING")
                t = "BIT STRING"
            if self.peek() == "{":
                self.skip_balanced("{", "}")
            kind = t
        elif t in ("OCTET", "CHARACTER"):
            self.expect("STRING")
            kind = t + " STRING"
        elif t == "OBJECT":
            self.expect("IDENTIFIER")
            kind = "OBJECT IDENTIFIER"
        else:
            kind = t
            if self.peek() == "." and re.match(r"[A-Z]", self.peek(1) or ""):
                self.next()
                kind += "." + self.next()
            if self.peek() == "{":  # actual parameters
                self.skip_balanced("{", "}")
        while self.peek() == "(":
            self.skip_balanced("(", ")")
        return kind, fields, elem

    def fields(self):
        self.expect("{")
        out = []
        while True:
            t = self.peek()
            if t == "}":
                self.next()
                return out
            if t == ",":
                self.next()
            elif t == "...":
                self.next()
            elif t == "COMPONENTS":
                self.next()
                self.expect("OF")
                self.type()
            else:
                name = self.next()
                kind, _, elem = self.type()
                if self.peek() == "OPTIONAL":
                    self.next()
                elif self.peek() == "DEFAULT":
                    self.next()
                    self.value()
                out.append((name, kind, elem))


def by_module(lines):
    """{module: [lines]}: field lines go with the type line above them."""
    mods, cur = {}, None
    for line in lines:
        if not line.startswith(" "):
            cur = line.split(".", 1)[0]
        mods.setdefault(cur, []).append(line)
    return mods


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--asn1c", default="asn1c")
    ap.add_argument("--summary", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("files", nargs="+")
    a = ap.parse_args()

    inputs = []
    for f in a.files:
        if os.path.isdir(f):
            inputs += sorted(os.path.join(f, n) for n in os.listdir(f)
                             if n.endswith(".asn"))
        else:
            inputs.append(f)
    os.makedirs(a.work, exist_ok=True)
    copies = []
    for i, f in enumerate(inputs):
        dst = os.path.join(a.work, "%02d-%s" % (i, os.path.basename(f)))
        with open(f, encoding="utf-8", errors="surrogateescape") as src:
            text = src.read()
        with open(dst, "w", encoding="utf-8", errors="surrogateescape") as out:
            out.write(asn1c_readable(text))
        copies.append(os.path.basename(dst))

    try:
        run = subprocess.run([a.asn1c, "-E"] + copies, cwd=a.work,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             universal_newlines=True, errors="replace")
    except OSError as e:
        sys.exit("asn1c-compare: cannot run %s: %s" % (a.asn1c, e))
    if run.returncode != 0:
        sys.stderr.write(run.stderr)
        print("asn1c-compare: %s -E failed (exit %d) on %s"
              % (a.asn1c, run.returncode, " ".join(copies)))
        sys.exit(1)
    try:
        mods = Asn1cOutput(run.stdout).modules()
    except ValueError as e:
        print("asn1c-compare: cannot read asn1c's output: %s" % e)
        sys.exit(1)

    theirs = [l for _, lines in mods for l in lines]
    with open(a.summary, encoding="utf-8") as f:
        ours = [l.rstrip() for l in f if l.strip()]
    # Modules may come in another order; within a module the source order
    # must agree.
    mine, other = by_module(ours), by_module(theirs)
    if mine != other:
        def flat(m):
            return [l + "\n" for k in sorted(m, key=str) for l in m[k]]
        sys.stdout.writelines(difflib.unified_diff(
            flat(mine), flat(other), "ilk (%s)" % a.summary, "asn1c -E"))
        print("asn1c-compare: ILK and asn1c disagree")
        sys.exit(1)
    types = sum(1 for l in ours if not l.startswith(" "))
    print("asn1c-compare: %d modules, %d types agree" % (len(mods), types))


if __name__ == "__main__":
    main()
