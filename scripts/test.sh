#!/usr/bin/env bash
# The whole test suite: the format check (.clang-format), a warnings-as-errors
# build running the lit tests, generated code against KDL and the benchmarks'
# agreement checks, then a build under AddressSanitizer + UndefinedBehavior-
# Sanitizer running the unit tests, the runtime tests and the lit tests again.
# Installs missing Debian packages when run as root.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/deps.sh
ilk_ensure_deps "${ILK_PYTHON_PACKAGES[@]}"

jobs=$(nproc)
run_suite() {
  local dir=$1; shift
  local t0=$(date +%s)
  echo "== configure $dir"
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DILK_DEBUG_FLAGS=-g1 -DILK_WERROR=ON "$@" >/dev/null
  echo "== build $dir"
  cmake --build "$dir" -j "$jobs"
  local t1=$(date +%s)
  echo "== test $dir (built in $(( t1 - t0 )) s)"
  ctest --test-dir "$dir" --output-on-failure -j "$jobs"
  echo "== $dir tested in $(( $(date +%s) - t1 )) s"
}

start=$(date +%s)
scripts/check-format.sh
scripts/check-includes.py   # the layering of docs/Architecture.md
# Each test runs once, where it checks most (CMakeLists.txt): generated code
# against KDL, the benchmarks' agreement checks and the package builds in the
# plain build; the unit and runtime tests under the sanitizers.
run_suite build/test -DILK_BUILD_BENCH=ON -DILK_BENCH_SMOKE=ON \
          -DILK_BUILD_UNIT_TESTS=OFF -DPython3_EXECUTABLE=/usr/bin/python3
# The sanitizer build uses clang: it compiles the instrumented Eigen code in
# half the time GCC takes, and a second compiler's warnings (-Werror) come
# for free.
run_suite build/asan -DILK_SANITIZE=ON -DCMAKE_CXX_COMPILER=clang++-14
echo "== all tests passed in $(( $(date +%s) - start )) s"
