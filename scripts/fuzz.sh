#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs one of them.
#   scripts/fuzz.sh <target> [seconds] [extra libFuzzer flags...]
# Seeds come from the lit tests; crashes land in build/fuzz/crashes/<target>.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/deps.sh
ilk_ensure_deps

target=${1:?usage: scripts/fuzz.sh <target> [seconds]}
secs=${2:-600}
shift $(( $# >= 2 ? 2 : 1 ))
CXX=clang++-14 cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DILK_BUILD_FUZZERS=ON -DILK_BUILD_TESTS=OFF >/dev/null
cmake --build build/fuzz --target "$target"

corpus=build/fuzz/corpus/$target
crashes=build/fuzz/crashes/$target
mkdir -p "$corpus" "$crashes"
shared=../shared/data
case $target in
  ilk-ir-fuzzer) seeds=$(find test/lit examples -name '*.ilk') ;;
  ilk-kindsl-fuzzer) seeds=$(find test/lit examples $shared -name '*.kindsl' 2>/dev/null) ;;
  ilk-query-fuzzer) seeds=$(find test/lit examples $shared -name '*.dtdsl' 2>/dev/null) ;;
  ilk-urdf-fuzzer) seeds=$(find test/lit examples $shared -name '*.urdf' 2>/dev/null) ;;
  ilk-mjcf-fuzzer) seeds=$(find test/lit examples $shared/mjcf -name '*.xml' 2>/dev/null) ;;
  ilk-yaml-query-fuzzer) seeds=$(find test/lit $shared/kin-gen -name '*.yaml' 2>/dev/null) ;;
  ilk-export-fuzzer) seeds=$(find test/lit examples $shared -name '*.kindsl' -o -name '*.urdf' 2>/dev/null) ;;
  ilk-dproto-fuzzer) seeds=$(find test/lit $shared/dconv $shared/taste -name '*.dproto' 2>/dev/null) ;;
  ilk-asn1-fuzzer) seeds=$(find test/lit $shared/dconv $shared/taste -name '*.asn' 2>/dev/null) ;;
  ilk-taste-config-fuzzer) seeds=$(find test/lit/Taste $shared/taste -name '*.yml' 2>/dev/null) ;;
  ilk-output-fuzzer) seeds="" ;; # bytes pick file-system set-ups; none needed
  *) seeds=$(find test/lit examples -type f) ;;
esac
python3 - "$corpus" $seeds <<'PY'
import hashlib, os, sys
out = sys.argv[1]
for path in sys.argv[2:]:
    data = open(path, 'rb').read()
    for chunk in data.split(b'// -----'):
        name = hashlib.sha1(chunk).hexdigest()
        open(os.path.join(out, name), 'wb').write(chunk)
PY
"build/fuzz/bin/$target" "$corpus" -max_total_time="$secs" -artifact_prefix="$crashes/" \
  -print_final_stats=1 "$@"
