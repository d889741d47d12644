#!/usr/bin/env python3
"""Compile-time scaling of ilkc on synthetic robots.

Generates serial chains and binary trees of 10, 100 and 1000 links (KinDSL,
alternating revolute and prismatic joints with varied origins) and a query
asking, in one solver, every leaf's pose and Jacobian wrt the base; runs
`ilkc -O2` (import + optimize + emit) on each and reports wall time and peak
memory. Usage:

  scripts/compile-scaling.py [--ilkc PATH] [--work DIR] [--sizes 10,100,1000]
"""
import argparse
import math
import os
import resource
import subprocess
import sys
import time


def model(kind, n):
    """KinDSL text of a chain or a breadth-first binary tree of n links."""
    parent = [None] + [i - 1 if kind == "chain" else (i - 1) // 2
                       for i in range(1, n + 1)]
    children = {i: [] for i in range(n + 1)}
    for i in range(1, n + 1):
        children[parent[i]].append(i)
    name = lambda i: "base" if i == 0 else f"l{i}"
    out = [f"// Synthetic {kind} of {n} links (scripts/compile-scaling.py).",
           f"Robot {kind}{n}", "{"]
    for i in range(n + 1):
        head = "RobotBase base {" if i == 0 else f"link {name(i)} {{"
        out.append(head)
        if i:
            out.append(f"    id = {i}")
        out.append("    children {")
        out += [f"        {name(c)} via j{c}" for c in children[i]]
        out += ["    }", "}", ""]
    for i in range(1, n + 1):
        kind_kw = "r_joint" if i % 3 else "p_joint"
        t = (0.1 + 0.01 * (i % 7), 0.02 * (i % 5) - 0.04, 0.05 * (i % 3))
        r = (math.pi / 2 if i % 4 == 1 else 0.0, 0.1 * (i % 6), -0.2 * (i % 2))
        out += [f"{kind_kw} j{i} {{", "    ref_frame {",
                "        translation = (%r, %r, %r)" % t,
                "        rotation    = (%r, %r, %r)" % r, "    }", "}", ""]
    out.append("}")
    leaves = [i for i in range(1, n + 1) if not children[i]]
    return "\n".join(out) + "\n", leaves


def query(kind, n, leaves):
    out = [f"Robot {kind}{n}", "FK leaves {"]
    for l in leaves:
        out.append(f"    pose : fr_l{l} wrt fr_base")
        out.append(f"    Jacobian : fr_l{l} wrt fr_base")
    out.append("}")
    return "\n".join(out) + "\n"


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--ilkc", default=os.path.join(root, "build/release/bin/ilkc"))
    p.add_argument("--work", default=os.path.join(root, "build/scaling"))
    p.add_argument("--sizes", default="10,100,1000")
    a = p.parse_args()
    os.makedirs(a.work, exist_ok=True)
    print("| robot | links | leaves | ilkc -O2 time (s) | peak memory (MiB) "
          "| generated .cpp (KiB) |")
    print("|---|---:|---:|---:|---:|---:|")
    for kind in ("chain", "tree"):
        for n in map(int, a.sizes.split(",")):
            text, leaves = model(kind, n)
            base = os.path.join(a.work, f"{kind}{n}")
            with open(base + ".kindsl", "w") as f:
                f.write(text)
            with open(base + ".dtdsl", "w") as f:
                f.write(query(kind, n, leaves))
            # Peak memory of this child alone: run it through /usr/bin/time.
            cmd = ["/usr/bin/time", "-f", "%M", a.ilkc, base + ".kindsl",
                   base + ".dtdsl", "-o", base + "-pkg"]
            start = time.perf_counter()
            r = subprocess.run(cmd, capture_output=True, text=True)
            secs = time.perf_counter() - start
            if r.returncode:
                sys.stderr.write(r.stderr)
                sys.exit(f"ilkc failed on {base}.kindsl")
            kib = int(r.stderr.strip().splitlines()[-1])
            cpp = os.path.getsize(os.path.join(base + "-pkg", f"{kind}{n}.cpp"))
            print(f"| {kind} | {n} | {len(leaves)} | {secs:.2f} | "
                  f"{kib / 1024:.0f} | {cpp / 1024:.0f} |")


if __name__ == "__main__":
    main()
