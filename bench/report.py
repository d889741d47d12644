#!/usr/bin/env python3
"""Turns ilk-bench's JSON output into the Markdown table of the README.

Usage: report.py RESULTS.json [CPU-NAME [GEN-DIR]]
GEN-DIR, the generated packages (build/bench/bench/gen), gives the batch
kernels' operations per configuration.
Rows: robot and operation; columns: ns/call of KDL, ILK -O0, ILK -O2 and the
C99 back end's code (the median of the repetitions when there are several),
then the speed-ups KDL/ILK, the C99 code's time relative to ILK -O2 and the
largest difference from KDL.
"""
import json
import os
import re
import statistics
import sys


def simd_width():
    """The widest vector ISA of this CPU the batch kernels use."""
    try:
        flags = open("/proc/cpuinfo").read().split()
    except OSError:
        return "SIMD width unknown"
    if "avx512f" in flags:
        return "AVX-512: 8 doubles"
    if "avx2" in flags:
        return "AVX2: 4 doubles"
    return "SSE2: 2 doubles"


# Operations of the runtime's sine-and-cosine lanes (ilk_sincos.h): the
# general one and the small one of angles the joint limits bound.
LANE_OPS = {"ilk::sincos_lane": 62, "ilk::sincos_small_lane": 58}


def kernel_ops(path):
    """Floating-point operations per configuration of each batch kernel of a
    generated <ns>_batch.cpp: the body's (+, -, *, / and negations of its
    `const double x = ...;` lines) and its sine lanes', with the lanes'
    counts (small, general)."""
    out, name = {}, None
    with open(path) as f:
        for line in f:
            m = re.match(r".*static int (\w+)_batch_kernel\(", line)
            if m:
                name = m.group(1)
                out[name] = [0, 0, 0]
                continue
            if name is None:
                continue
            m = re.match(r"\s*const double x\d+ = (.*);$", line)
            if m:
                e = m.group(1)
                out[name][0] += len(re.findall(r" [-+*/] ", e))
                out[name][0] += 1 if re.match(r"-[A-Za-z_(]", e) else 0
            m = re.search(r"big \|= (ilk::sincos_\w*lane)\(", line)
            if m:
                out[name][0] += LANE_OPS[m.group(1)]
                out[name][1 if "small" in m.group(1) else 2] += 1
            if line.startswith("}"):
                name = None
    return out


def main():
    with open(sys.argv[1]) as f:
        data = json.load(f)
    cpu = sys.argv[2] if len(sys.argv) > 2 else "unknown CPU"
    times = {}
    have_medians = any(b.get("aggregate_name") == "median"
                       for b in data["benchmarks"])
    for b in data["benchmarks"]:
        if have_medians and b.get("aggregate_name") != "median":
            continue
        # The cold-call runs' names carry their fixed iterations and
        # manual timing.
        name = re.sub(r"/(iterations:\d+|manual_time)", "", b["run_name"])
        robot, op, who = name.split("/")
        scale = {"ns": 1, "us": 1e3, "ms": 1e6}[b["time_unit"]]
        times.setdefault((robot, op), {}).setdefault(who, []).append(
            b["real_time"] * scale)
    ctx = data["context"]
    print(f"ILK vs Orocos KDL, ns per call (median of repetitions), {cpu} "
          f"({simd_width()}), {ctx.get('num_cpus', '?')} cores, generated "
          "code built with -O3 for the x86-64 baseline (the batch kernels "
          "dispatch to the widest ISA at load time).\n")
    print("| robot | operation | KDL | ILK -O0 | ILK -O2 | ILK C99 | KDL/ILK -O0 "
          "| KDL/ILK -O2 | C99/-O2 | max diff vs KDL (-O2) "
          "| ILK batch ns/config | -O2/batch | KDL/batch |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    # Rows in the order of bench/CMakeLists.txt (the runs come shuffled by
    # --benchmark_enable_random_interleaving), other robots after them.
    order = ["ur5", "panda", "iiwa14", "solo12", "talos"]
    order += sorted({r for r, _ in times} - set(order))
    rows = sorted(times.items(), key=lambda kv: (
        order.index(kv[0][0]) if kv[0][0] in order else len(order),
        kv[0][1] != "fk"))
    batches = []
    for (robot, op), who in rows:
        med = {k: statistics.median(v) for k, v in who.items()}
        agree = ctx.get(f"agreement/{robot}/ilk-O2", "? ?").split()
        diff = agree[0] if op == "fk" else max(agree, key=float)
        kdl = med.get("kdl")
        cells = [f"{med[k]:.1f}" if k in med else "-"
                 for k in ("kdl", "ilk-O0", "ilk-O2", "ilk-c99")]
        ratios = [f"{kdl / med[k]:.1f}×" if kdl and k in med else "-"
                  for k in ("ilk-O0", "ilk-O2")]
        ratios.append(f"{med['ilk-c99'] / med['ilk-O2']:.2f}"
                      if "ilk-c99" in med and "ilk-O2" in med else "-")
        # Batch times are per call of N configurations: per configuration.
        per = {k: med[k] / n for k, n in (("ilk-batch1k", 1024),
                                          ("ilk-batch1M", 1e6),
                                          ("ilk-batch1M-2t", 1e6),
                                          ("ilk-batch1M-split", 1e6),
                                          ("c99-batch1M", 1e6),
                                          ("c99-batch1M-2t", 1e6),
                                          ("c99-batch1M-split", 1e6),
                                          ("fma-batch1k", 1024),
                                          ("fma-batch1M", 1e6))
               if k in med}
        b = per.get("ilk-batch1k")
        batch = [f"{b:.1f}" if b else "-",
                 f"{med['ilk-O2'] / b:.1f}×" if b and "ilk-O2" in med else "-",
                 f"{kdl / b:.0f}×" if b and kdl else "-"]
        print(f"| {robot} | {op} | " + " | ".join(cells + ratios) +
              f" | {diff} | " + " | ".join(batch) + " |")
        batches.append((robot, op, per))
    print("\nBatches (`<solver>_batch`, structure-of-arrays, stride count + "
          "8), ns per configuration: in cache (1,024 configurations) "
          "and streaming (10^6, one and two threads); largest difference "
          "from single calls. \"hand split\": the same 10^6 as two halves, "
          "each a one-thread call on its own thread, what this machine gives "
          "two threads; \"threads / split\" near 1 means the entry point's "
          "threads lose nothing to sharing the batch.\n")
    print("| robot | operation | 1,024 | 10^6 | 10^6, 2 threads "
          "| 2 threads speed-up | hand split speed-up | threads / split "
          "| C99 10^6 | C99 2 threads | C99 speed-up | C99 hand split "
          "speed-up | batch vs single |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for robot, op, per in batches:
        def up(one, two):
            a, b = per.get(one), per.get(two)
            return f"{a / b:.2f}×" if a and b else "-"
        cells = [f"{per[k]:.2f}" if k in per else "-"
                 for k in ("ilk-batch1k", "ilk-batch1M", "ilk-batch1M-2t")]
        cells.append(up("ilk-batch1M", "ilk-batch1M-2t"))
        cells.append(up("ilk-batch1M", "ilk-batch1M-split"))
        cells.append(up("ilk-batch1M-split", "ilk-batch1M-2t"))
        cells += [f"{per[k]:.2f}" if k in per else "-"
                  for k in ("c99-batch1M", "c99-batch1M-2t")]
        cells.append(up("c99-batch1M", "c99-batch1M-2t"))
        cells.append(up("c99-batch1M", "c99-batch1M-split"))
        cells.append(ctx.get(f"batch-agreement/{robot}", "-"))
        print(f"| {robot} | {op} | " + " | ".join(cells) + " |")

    print("\nContraction (`ilkc --fp-contract=fast`, docs/CodeGen.md): the "
          "-O2 batch in cache and streaming, ns per configuration, against "
          "the default build in the same run; largest difference, relative "
          "to max(1, |value|).\n")
    print("| robot | operation | 1,024 | 1,024, FMA | speed-up | 10^6 "
          "| 10^6, FMA | speed-up | difference |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for robot, op, per in batches:
        cells = []
        for a, b in (("ilk-batch1k", "fma-batch1k"),
                     ("ilk-batch1M", "fma-batch1M")):
            x, y = per.get(a), per.get(b)
            cells += [f"{x:.2f}" if x else "-", f"{y:.2f}" if y else "-",
                      f"{x / y:.2f}×" if x and y else "-"]
        cells.append(ctx.get(f"fma-agreement/{robot}", "-"))
        print(f"| {robot} | {op} | " + " | ".join(cells) + " |")

    gen = sys.argv[3] if len(sys.argv) > 3 else None
    print("\nSines and cosines of the angles the joint limits bound to "
          "|x| <= 7, by the small forms (default) or the general ones "
          "(`ILK_SINCOS_NO_SMALL`, the same source), ILK -O2: single calls and "
          "the batch in cache (ns per configuration), with the kernel's "
          "floating-point operations per configuration and its lanes "
          "(small / general).\n")
    print("| robot | operation | lanes | ops general | ops small | single general "
          "| single small | speed-up | batch general | batch small | speed-up "
          "| difference |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for (robot, op), who in rows:
        med = {k: statistics.median(v) for k, v in who.items()}
        if "gen-O2" not in med:
            continue
        ops = {}
        if gen:
            path = os.path.join(gen, f"{robot}_O2", f"{robot}_O2_batch.cpp")
            if os.path.exists(path):
                ops = kernel_ops(path)
        k = ops.get("pose" if op == "fk" else "pose_jac")
        lanes = f"{k[1]} / {k[2]}" if k else "-"
        ops_small = str(k[0]) if k else "-"
        ops_gen = str(k[0] + (LANE_OPS["ilk::sincos_lane"] -
                              LANE_OPS["ilk::sincos_small_lane"]) * k[1]) \
            if k else "-"
        cells = [lanes, ops_gen, ops_small]
        for a, b, n in (("gen-O2", "ilk-O2", 1),
                        ("gen-batch1k", "ilk-batch1k", 1024)):
            x, y = med.get(a), med.get(b)
            cells += [f"{x / n:.2f}" if x else "-", f"{y / n:.2f}" if y else "-",
                      f"{x / y:.2f}×" if x and y else "-"]
        cells.append(ctx.get(f"gen-agreement/{robot}", "-"))
        print(f"| {robot} | {op} | " + " | ".join(cells) + " |")

    print("\nCold calls, ns per call, each beside its hot figure measured "
          "the same way. Passes: 1,024 calls back to back (hot), or each "
          "pass followed by a pass of each other contender (interleaved). "
          "Cycles: calls timed one by one, back to back (hot), or one call "
          "per control cycle whose rest is a call of each other contender "
          "and a 512 KiB write (cold caches, predictors and TLB). "
          "cold / hot near 1: the call loses little when cold.\n")
    heads = []
    for who in ("KDL", "ILK -O2", "ILK C99"):
        heads += [f"{who} hot", f"{who} interleaved", "ratio",
                  f"{who} cycle hot", f"{who} cycle cold", "ratio"]
    print("| robot | operation | " + " | ".join(heads) + " |")
    print("|---|---|" + "---:|" * len(heads))
    for (robot, op), who in rows:
        med = {k: statistics.median(v) / 1024 for k, v in who.items()
               if k.rsplit("-", 1)[-1] in ("hot", "cold", "cyclehot", "cycle")}
        if not med:
            continue
        cells = []
        for k in ("kdl", "ilk-O2", "ilk-c99"):
          for a, b in (("-hot", "-cold"), ("-cyclehot", "-cycle")):
            hot, cold = med.get(k + a), med.get(k + b)
            cells += [f"{hot:.1f}" if hot else "-",
                      f"{cold:.1f}" if cold else "-",
                      f"{cold / hot:.2f}" if hot and cold else "-"]
        print(f"| {robot} | {op} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
