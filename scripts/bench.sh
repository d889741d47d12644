#!/usr/bin/env bash
# Builds bench/ in Release and runs it: generated code at -O0 and -O2 against
# Orocos KDL on the same configurations, then generated IK against KDL's
# (ilk-ik-bench: the TRAC-IK protocol, written to build/bench/ik-results.md),
# closed-form IK against the numeric solver (ilk-closed-form-bench),
# dynamics against KDL and MuJoCo (ilk-dynamics-bench: dynamics-results.md),
# then the Python back ends (bench/python_bench.py: python-results.md) and
# the Octave back end (bench/octave_bench.py: octave-results.md).
# Prints the table and writes it to
# build/bench/bench-results.md (raw numbers: bench-results.json).
# Extra arguments go to the benchmark binary (e.g. --benchmark_filter=ur5).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/deps.sh
ilk_ensure_deps "${ILK_PYTHON_PACKAGES[@]}"

dir=build/bench
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DILK_BUILD_BENCH=ON \
      -DILK_BUILD_TESTS=OFF >/dev/null
cmake --build "$dir" --target ilk-bench ilk-ik-bench ilk-closed-form-bench \
  ilk-dynamics-bench ilkc \
  -j "$(nproc)"
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
"$dir/bin/ilk-bench" --benchmark_repetitions=5 \
  --benchmark_enable_random_interleaving=true \
  --benchmark_out="$dir/bench-results.json" --benchmark_out_format=json \
  --benchmark_report_aggregates_only=true "$@" >/dev/null
python3 bench/report.py "$dir/bench-results.json" "${cpu:-unknown CPU}" \
  "$dir/bench/gen" | tee "$dir/bench-results.md"

echo
"$dir/bin/ilk-ik-bench" --ik-out "$dir/ik-results.md" \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  "$@"

# Closed-form IK (docs/IK.md, "Closed form"): closed-form-results.md.
echo
"$dir/bin/ilk-closed-form-bench" --out "$dir/closed-form-results.md"

# Dynamics (docs/Dynamics.md, "Benchmark"): dynamics-results.md.
echo
"$dir/bin/ilk-dynamics-bench" --out "$dir/dynamics-results.md"

# Python (docs/Python.md): generated NumPy/PyTorch code, the compiled
# module, PyKDL and the C++ batch kernel, written to python-results.md.
if [ -e ../shared/data/robots/panda.urdf ]; then
  echo
  /usr/bin/python3 bench/python_bench.py --ilkc "$dir/bin/ilkc" \
    --work "$dir/python" --out "$dir/python-results.md"
fi

# Octave (docs/Octave.md): single calls, a loop of them and batches of
# 10,000 configurations, written to octave-results.md.
echo
/usr/bin/python3 bench/octave_bench.py --ilkc "$dir/bin/ilkc" \
  --work "$dir/octave" --out "$dir/octave-results.md"
