"""Writes a KinDSL serial chain of N revolute joints (links l1..lN) to stdout.

    chain-model.py N
"""
import sys


def main():
    n = int(sys.argv[1])
    out = ["Robot chain%d {" % n, "RobotBase base { children { l1 via j1 } }"]
    for i in range(1, n + 1):
        child = "l%d via j%d" % (i + 1, i + 1) if i < n else ""
        out.append("link l%d { id = %d children { %s } }" % (i, i, child))
    for i in range(1, n + 1):
        out.append("r_joint j%d { ref_frame { translation = (0.0, 0.0, 0.1) "
                   "rotation = (%s, 0.0, 0.0) } }" % (i, "PI/2.0" if i % 2 else "0.0"))
    out.append("}")
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
