#!/usr/bin/env python3
"""Writes a dproto model for the path-search scale test (DConv/path-scale.test).

  dproto-chain.py N [G]

Semantic Position: a chain d0 -> d1 -> ... -> d(N-1) whose hops alternate
between a copy through an alias (d2k and d2k+1 share coord c<k>, algebraics
a0 and a1) and a declared conversion d2k+1 -> d2k+2. Semantic Velocity: G
dprotos v0..v(G-1) of one coord and algebraic (a group of G*G copy hops).
"""
import sys

n = int(sys.argv[1])
g = int(sys.argv[2]) if len(sys.argv) > 2 else 0
out = ["algebraic a0 :: Scalar{x,y,z}", "algebraic a1 :: Scalar{x,y,z}",
       "alias a0 <-> a1 { x = x, y = y, z = z }"]
body = (" semantic = %s\n coord = %s\n algebraic = %s\n"
        " ddr = :: c99 {double[3]}\n dr = {0 = x, 1 = y, 2 = z}\n}")
for i in range(n):
    out.append(("dproto d%d :: geometry {\n" % i) +
               body % ("Position", "c%d" % (i // 2), "a%d" % (i % 2)))
for i in range(1, n - 1, 2):
    out.append("conversion d%d -> d%d = f%d" % (i, i + 1, i))
for i in range(g):
    out.append(("dproto v%d :: geometry {\n" % i) +
               body % ("Velocity", "cv", "a0"))
print("\n".join(out))
