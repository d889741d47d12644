#!/usr/bin/env bash
# The whole test suite: a warnings-as-errors build running every unit test and
# lit test, then the same suite under AddressSanitizer + UndefinedBehavior-
# Sanitizer. Installs missing Debian packages when run as root.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/deps.sh
ilk_ensure_deps

jobs=$(nproc)
run_suite() {
  local dir=$1; shift
  echo "== configure $dir"
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DILK_DEBUG_FLAGS=-g1 -DILK_WERROR=ON "$@" >/dev/null
  echo "== build $dir"
  cmake --build "$dir" -j "$jobs"
  echo "== test $dir"
  ctest --test-dir "$dir" --output-on-failure -j "$jobs"
}

start=$(date +%s)
run_suite build/test -DILK_BUILD_BENCH=ON
run_suite build/asan -DILK_SANITIZE=ON
echo "== all tests passed in $(( $(date +%s) - start )) s"
