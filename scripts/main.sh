#!/usr/bin/env bash
# The main job: sets everything up and runs ILK on its example. Installs
# missing Debian packages when run as root.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/deps.sh
ilk_ensure_deps

cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DILK_BUILD_TESTS=OFF >/dev/null
cmake --build build/release -j "$(nproc)"
bin=build/release/bin

example=examples/arm/arm.ilk
echo "== $example, optimized (ilk-opt -O2 --stats)"
"$bin/ilk-opt" -O2 --stats "$example" -o build/release/arm.O2.ilk
echo "== pose and Jacobian at q = (0.5, -0.25, 0.1), before and after -O2"
"$bin/ilk-run" "$example" --function fk --q 0.5,-0.25,0.1
"$bin/ilk-run" build/release/arm.O2.ilk --function fk --q 0.5,-0.25,0.1
