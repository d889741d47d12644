#!/bin/bash
# The install test (issue 31, part 1; docs/Install.md): ILK installed under
# a prefix that is then moved, with the source tree out of sight, serves a
# CMake consumer (find_package(ILK) + ilk_add_package, Eigen and C99), which
# regenerates when its model changes; the installed packages' pkg-config
# files build a C and a C++ program; cpack's .deb holds the tools, runtime,
# CMake package, docs, man pages and completion, and its extracted tree
# compiles and builds a package.
#
#   install-test.sh <ILK build dir> <ILK source dir> <scratch dir>
#
# Everything is written under the scratch dir. Hiding the source tree needs
# a private mount namespace (unshare -m, as root); elsewhere the consumer
# still runs from the moved prefix and the script says the tree was visible.
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
t=$3
rm -rf "$t"
mkdir -p "$t"
t=$(cd "$t" && pwd)
jobs=${CMAKE_BUILD_PARALLEL_LEVEL:-2}
step() { echo "== $*"; }

step "install into a prefix, then move the prefix"
cmake --install "$build" --prefix "$t/stage" > "$t/install.log"
cp -a "$t/stage" "$t/moved"
rm -rf "$t/stage"
prefix=$t/moved
for f in bin/ilkc bin/ilk-translate bin/ilk-opt bin/ilk-run bin/ilk-dconv \
         share/ilk/runtime/cmake/ilk-runtimeConfig.cmake \
         share/ilk/runtime/include/ilk/runtime/core-types.h \
         share/ilk/runtime/c99/ilk/ilk_types.h \
         share/ilk/runtime/python/_ilk.py \
         share/cmake/ILK/ILKConfig.cmake share/cmake/ILK/ILKConfigVersion.cmake \
         share/cmake/ilk-runtime/ilk-runtimeConfig.cmake \
         share/doc/ilk/README.md share/doc/ilk/GettingStarted.md \
         share/doc/ilk/Install.md share/man/man1/ilkc.1 \
         share/bash-completion/completions/ilkc; do
  [ -f "$prefix/$f" ] || { echo "error: the install lacks $f" >&2; exit 1; }
done
grep -q 'ilkc' "$prefix/share/man/man1/ilkc.1"
"$prefix/bin/ilkc" --version | grep -E '^ilkc \(ILK\) [0-9.]+ \(commit [0-9a-f]+|unknown'
# The completion script completes ilkc's options. Outputs are captured
# before grep -q reads them: with pipefail, a writer that grep -q leaves
# behind dies of SIGPIPE and fails the step at random.
completions=$(bash -c "source '$prefix/share/bash-completion/completions/ilkc'
  COMP_WORDS=('$prefix/bin/ilkc' --ta); COMP_CWORD=1
  _ilk_complete '$prefix/bin/ilkc'; printf '%s\n' \"\${COMPREPLY[@]}\"")
grep -qx -- '--target' <<< "$completions"

step "the consumer project, with its own copy of the model"
cp -r "$src/test/install/consumer" "$t/consumer"
cp "$src/examples/ur5/ur5.kindsl" "$t/consumer/model/ur5.kindsl"

# Runs "$@" with the ILK source tree and the build's tools and staged
# runtime out of sight: empty tmpfs mounts over them in a private mount
# namespace (the scratch dir, inside the build tree, stays visible).
hidden() {
  if [ "$(id -u)" -eq 0 ] && unshare -m true 2>/dev/null; then
    unshare -m bash -euo pipefail -c '
      for d in "$@"; do
        [ "$d" = -- ] && break
        mount -t tmpfs -o size=1m ilk-hidden "$d"
      done
      while [ "$1" != -- ]; do shift; done; shift
      [ ! -e "'"$src"'/runtime/cmake/ilk-runtimeConfig.cmake" ] \
        || { echo "error: the source tree is still visible" >&2; exit 1; }
      exec "$@"' hide "$src/runtime" "$src/include" "$src/lib" "$src/cmake" \
      "$src/examples" "$src/docs" "$build/bin" "$build/share" -- "$@"
  else
    echo "note: not root or no unshare: the source tree stays visible"
    "$@"
  fi
}

consume() {
  cmake -S "$t/consumer" -B "$t/consumer-build" -DCMAKE_PREFIX_PATH="$prefix" \
        -DCMAKE_BUILD_TYPE=Release > "$t/consumer-configure.log"
  cmake --build "$t/consumer-build" -j "$jobs" > "$t/consumer-build.log"
  "$t/consumer-build/use-eigen" > "$t/eigen.txt"
  "$t/consumer-build/use-c99" > "$t/c99.txt"
}
export -f consume
export t prefix jobs
step "configure, build and run the consumer (source tree hidden)"
hidden bash -c consume
cat "$t/eigen.txt"
diff "$t/eigen.txt" "$t/c99.txt"

step "the generated code agrees with ilk-run's interpreter"
"$prefix/bin/ilk-translate" --import-kindsl "$t/consumer/model/ur5.kindsl" \
  --query "$t/consumer/model/fk.dtdsl" -o "$t/fk.ilk"
"$prefix/bin/ilk-run" "$t/fk.ilk" --function fk --q 0.1,0.2,0.3,0.4,0.5,0.6 \
  > "$t/run.txt"
python3 - "$t/eigen.txt" "$t/run.txt" <<'PY'
import re, sys
num = r"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?"
gen = [float(x) for x in re.findall(num, open(sys.argv[1]).read())]
# ilk-run prints the output's name and type, then the pose's four rows.
rows = open(sys.argv[2]).read().splitlines()[1:4]
run = [float(x) for r in rows for x in r.split()]
assert len(gen) == 12 and len(run) == 12, (gen, run)
d = max(abs(a - b) for a, b in zip(gen, run))
print("largest difference to ilk-run: %.3g" % d)
assert d < 1e-8, (gen, run)
PY

step "a changed model regenerates the package on the next build"
before=$(cat "$t/eigen.txt")
sed -i 's/(0.425, 0.0, -0.1197)/(0.525, 0.0, -0.1197)/' "$t/consumer/model/ur5.kindsl"
cmp -s "$src/examples/ur5/ur5.kindsl" "$t/consumer/model/ur5.kindsl" \
  && { echo "error: the model edit did not change the model" >&2; exit 1; }
hidden bash -c 'cmake --build "$t/consumer-build" -j "$jobs" > "$t/rebuild.log"
  "$t/consumer-build/use-eigen" > "$t/eigen.txt"'
grep -q 'ilk_add_package(arm)' "$t/rebuild.log"
[ "$before" != "$(cat "$t/eigen.txt")" ] \
  || { echo "error: the rebuilt program prints the old pose" >&2; exit 1; }

step "pkg-config files of the installed packages"
cmake --install "$t/consumer-build" --prefix "$t/pkgs" > "$t/pkgs.log"
pc=$(find "$t/pkgs" -name ilk_arm_c_c99.pc | head -1)
[ -n "$pc" ] || { echo "error: no ilk_arm_c_c99.pc installed" >&2; exit 1; }
export PKG_CONFIG_PATH=$(dirname "$pc")
libdir=$(pkg-config --variable=libdir ilk_arm_c_c99)
cc -std=c99 -o "$t/pc-c99" "$t/consumer/use-c99.c" \
   $(pkg-config --cflags ilk_arm_c_c99) $(pkg-config --libs ilk_arm_c_c99) -lm \
   -Wl,-rpath,"$libdir"
c++ -std=c++14 -o "$t/pc-eigen" "$t/consumer/use-eigen.cpp" \
   $(pkg-config --cflags ilk_arm) $(pkg-config --libs ilk_arm) -Wl,-rpath,"$libdir"
"$t/pc-c99" > "$t/pc-c99.txt"
"$t/pc-eigen" > "$t/pc-eigen.txt"
diff "$t/eigen.txt" "$t/pc-c99.txt"
diff "$t/eigen.txt" "$t/pc-eigen.txt"

step "cpack -G DEB"
(cd "$t" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$t/deb" > "$t/cpack.log")
deb=$(ls "$t"/deb/ilk_*.deb)
dpkg-deb -f "$deb" Package Version Architecture Depends
[ "$(dpkg-deb -f "$deb" Package)" = ilk ]
grep -q 'libeigen3-dev' <<< "$(dpkg-deb -f "$deb" Depends)"
dpkg-deb -c "$deb" | awk '{print $6}' > "$t/deb-files.txt"
for f in ./usr/bin/ilkc ./usr/share/ilk/runtime/cmake/ilk-runtimeConfig.cmake \
         ./usr/share/cmake/ILK/ILKConfig.cmake ./usr/share/man/man1/ilkc.1 \
         ./usr/share/doc/ilk/README.md ./usr/share/bash-completion/completions/ilkc; do
  grep -qx -- "$f" "$t/deb-files.txt" || { echo "error: the .deb lacks $f" >&2; exit 1; }
done
outside=$(grep -v '^\./usr/' "$t/deb-files.txt" | grep -v '^\./$' || true)
if [ -n "$outside" ]; then
  echo "error: the .deb installs outside /usr:" >&2
  echo "$outside" >&2
  exit 1
fi
dpkg-deb -x "$deb" "$t/debroot"
# The Eigen target needs the runtime the .deb carries (C99 embeds its own);
# the library is enough to show it is found.
hidden "$t/debroot/usr/bin/ilkc" "$t/consumer/model/ur5.kindsl" \
  "$t/consumer/model/fk.dtdsl" -o "$t/deb-pkg" --build --no-tests -j "$jobs" \
  > "$t/deb-build.log"
grep -q "Dilk-runtime_DIR=$t/debroot/usr/share/ilk/runtime/cmake" "$t/deb-build.log"
grep -q "built in" "$t/deb-build.log"
echo "install test passed"
