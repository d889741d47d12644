#!/usr/bin/env python3
"""Runs the command blocks of Markdown documents as a reader would type them.

  run-doc-blocks.py --build BUILD --src SRC --tmp TMP DOC.md...

ILK's build BUILD is installed under TMP/home/.local (HOME is TMP/home, so
"~/.local" in a document means that), whose bin/ goes first on PATH. Each
document then runs in a fresh directory TMP/<doc> holding a copy of
SRC/examples, its blocks in order, sharing that directory:

  ```sh                a command block: run with bash -euo pipefail
  ```<lang> file=NAME  a file the reader is asked to write: written to NAME
  anything else        not run (output, layout, other languages)

A block whose previous non-blank line is `<!-- doc-test: skip (why) -->` is
not run (installing ILK itself, the test suite, benchmarks). A document with
no block to run fails, as does any block that exits non-zero; the block and
its output are printed.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

FENCE = re.compile(r"^```(\S*)\s*(.*)$")


def blocks(path):
    """(kind, info, text, line, skipped) for each fenced block of path."""
    lines = open(path, encoding="utf-8").read().split("\n")
    out, i, last = [], 0, ""
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            if lines[i].strip():
                last = lines[i].strip()
            i += 1
            continue
        start, lang, info = i + 1, m.group(1), m.group(2)
        i += 1
        body = []
        while i < len(lines) and not lines[i].startswith("```"):
            body.append(lines[i])
            i += 1
        i += 1
        skipped = last.startswith("<!-- doc-test: skip")
        out.append((lang, info, "\n".join(body) + "\n", start, skipped))
        last = ""
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("--src", required=True)
    ap.add_argument("--tmp", required=True)
    ap.add_argument("docs", nargs="+")
    a = ap.parse_args()
    tmp = os.path.abspath(a.tmp)
    shutil.rmtree(tmp, ignore_errors=True)
    home = os.path.join(tmp, "home")
    os.makedirs(home)
    env = dict(os.environ)
    env["HOME"] = home
    prefix = os.path.join(home, ".local")
    subprocess.run(["cmake", "--install", a.build, "--prefix", prefix],
                   check=True, stdout=subprocess.DEVNULL)
    env["PATH"] = os.path.join(prefix, "bin") + os.pathsep + env["PATH"]
    env.setdefault("CMAKE_BUILD_PARALLEL_LEVEL", "2")
    failed = False
    for doc in a.docs:
        name = os.path.basename(doc)
        work = os.path.join(tmp, os.path.splitext(name)[0])
        shutil.copytree(os.path.join(a.src, "examples"),
                        os.path.join(work, "examples"))
        ran = skipped = written = 0
        for lang, info, text, line, skip in blocks(doc):
            f = re.match(r"file=(\S+)", info)
            if skip:
                skipped += lang == "sh" or bool(f)
                continue
            if f:
                dest = os.path.join(work, f.group(1))
                os.makedirs(os.path.dirname(dest), exist_ok=True)
                with open(dest, "w", encoding="utf-8") as out:
                    out.write(text)
                written += 1
                continue
            if lang != "sh":
                continue
            ran += 1
            r = subprocess.run(["bash", "-euo", "pipefail", "-c", text],
                               cwd=work, env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, timeout=900)
            if r.returncode != 0:
                failed = True
                sys.stdout.write("%s:%d: error: the block exits with %d\n%s"
                                 "--- its output:\n%s\n" %
                                 (doc, line, r.returncode, text,
                                  r.stdout.decode(errors="replace")))
                break
        print("%s: %d blocks run, %d skipped, %d files written" %
              (name, ran, skipped, written))
        if ran == 0:
            print("%s: error: no command block to run" % doc)
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
