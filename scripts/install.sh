#!/usr/bin/env bash
# Builds ILK (Release, without the test suite) in build/release and installs
# it under PREFIX (default /usr/local; e.g. ~/.local needs no root), then
# says what to put on PATH. Installs missing Debian packages when run as
# root. docs/Install.md has the layout; `cd build/release && cpack -G DEB`
# makes a .deb of the same tree.
#
#   scripts/install.sh [PREFIX]
set -euo pipefail
prefix=${1:-/usr/local}
cd "$(dirname "$0")/.."
source scripts/lib/deps.sh
ilk_ensure_deps
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DILK_BUILD_TESTS=OFF >/dev/null
cmake --build build/release -j "$(nproc)"
cmake --install build/release --prefix "$prefix" >/dev/null
prefix=$(cd "$prefix" && pwd)
echo "ILK installed in $prefix"
case ":$PATH:" in
  *":$prefix/bin:"*) ;;
  *) echo "put it on PATH: export PATH=$prefix/bin:\$PATH" ;;
esac
