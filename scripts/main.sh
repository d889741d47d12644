#!/usr/bin/env bash
# The main job: builds ILK, compiles the seed's UR5 model and query
# (examples/ur5) into a C++ package with ilkc, builds the package and runs its
# generated tests, then prints one FK pose and Jacobian from the generated
# code and runs its position IK on random reachable targets; then the same
# model as a C99 package (docs/C99.md), built and tested with CMake and with
# its plain Makefile. Installs missing Debian packages when run as root.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/deps.sh
ilk_ensure_deps

echo "== building ILK"
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DILK_BUILD_TESTS=OFF >/dev/null
cmake --build build/release -j "$(nproc)"
bin=build/release/bin

echo "== ilkc: examples/ur5 -> build/ur5-package (optimized, built, tested)"
"$bin/ilkc" examples/ur5/ur5.kindsl examples/ur5/ur5.dtdsl -O2 \
  --joint-limits examples/ur5/ur5-joint-limits.yaml -o build/ur5-package --emit-ilk build/ur5-package.ilk --build

q=0.1,0.2,0.3,0.4,0.5,0.6
echo "== pose of fr_wrist_3 wrt fr_base and its Jacobian at q = ($q), from the generated code"
build/ur5-package/build/fk__ik1-main "$q"
echo "== position IK (ik2) on 200 random reachable targets within the joint limits"
build/ur5-package/build/ik2-ik

echo "== ilkc --target c99: examples/ur5 -> build/ur5-c99 (no Eigen, no heap, MISRA C:2012)"
"$bin/ilkc" examples/ur5/ur5.kindsl examples/ur5/ur5.dtdsl -O2 --target c99 \
  --joint-limits examples/ur5/ur5-joint-limits.yaml -o build/ur5-c99 --build
echo "== the same pose and Jacobian from the C99 code"
build/ur5-c99/build/ur5_fk__ik1-main "$q"
echo "== the C99 package's own Makefile: make test (no CMake)"
make -C build/ur5-c99 test
