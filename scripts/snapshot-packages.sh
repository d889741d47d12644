#!/usr/bin/env bash
# Writes the packages of a fixed set of models, queries and options with the
# given ILK tools into OUT, for refactorings that must not change generated
# code: snapshot before, snapshot after, `diff -r` the two (issue 32).
#
#   scripts/snapshot-packages.sh BIN_DIR OUT [SHARED_DATA]
set -euo pipefail
bin=$(cd "$1" && pwd)
out=$2
src=$(cd "$(dirname "$0")/.." && pwd)
data=${3:-$src/../shared/data}
rm -rf "$out"
mkdir -p "$out"
out=$(cd "$out" && pwd)
cd "$out"
n=0
gen() { # name, ilkc arguments...
  local name=$1
  shift
  "$bin/ilkc" "$@" -o "$out/$name" > /dev/null 2> "$out/$name.stderr" ||
    echo "exit $?" >> "$out/$name.stderr"
  n=$((n + 1))
}
ex=$src/examples
for t in eigen c99 python; do
  for o in -O0 -O2; do
    gen ur5-$t$o $ex/ur5/ur5.kindsl $ex/ur5/ur5.dtdsl --target $t $o \
        --joint-limits $ex/ur5/ur5-joint-limits.yaml
    gen branched-$t$o $ex/branched/branched.kindsl $ex/branched/branched.dtdsl --target $t $o
    gen quadruped-$t$o $ex/quadruped/quadruped.kindsl $ex/quadruped/quadruped.dtdsl --target $t $o
    gen gripper-$t$o $ex/urdf/gripper-arm.urdf $ex/urdf/gripper-arm.dtdsl --target $t $o
    gen gripper-default-$t$o $ex/urdf/gripper-arm.urdf --target $t $o
    gen mjcf-$t$o $ex/mjcf/features.xml --target $t $o
  done
done
gen ur5-kingen $ex/ur5/ur5.kindsl $ex/ur5/ur5.dtdsl --api kingen
gen ur5-python-module $ex/ur5/ur5.kindsl $ex/ur5/ur5.dtdsl --python
gen ur5-libm $ex/ur5/ur5.kindsl $ex/ur5/ur5.dtdsl --trig libm
gen ur5-taste-eigen $ex/ur5/ur5.kindsl $ex/ur5/ur5.dtdsl \
    --taste $src/test/lit/Taste/Inputs/ur5-config.yml
gen ur5-taste-c99 $ex/ur5/ur5.kindsl $ex/ur5/ur5.dtdsl --target c99 \
    --taste $src/test/lit/Taste/Inputs/ur5-config.yml
gen branched-taste-c99 $ex/branched/branched.kindsl $ex/branched/branched.dtdsl \
    --target c99 --taste $src/test/lit/Taste/Inputs/branched-config.yml
if [ -d "$data/robots" ]; then
  for m in "$data"/robots/*.urdf; do
    r=$(basename "$m" .urdf)
    for t in eigen c99 python; do
      gen $r-$t "$m" --target $t
    done
    gen $r-fb-eigen "$m" --floating-base --max-function-size 500
  done
  for m in "$data"/mjcf/*.xml; do
    gen mj-$(basename "$m" .xml) "$m" --target c99
  done
fi
# Packages name their sources by absolute path in banners: make them
# relative so snapshots of two trees compare.
grep -rlF -e "$src" -e "$out" "$out" | xargs -r sed -i "s|$out|OUT|g; s|$src|SRC|g"
echo "$n packages in $out"
