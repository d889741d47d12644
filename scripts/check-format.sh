#!/usr/bin/env bash
# Fails when a C or C++ source of the repository is not formatted with
# .clang-format (clang-format 14: other versions format differently).
# Fix with: git ls-files '*.cpp' '*.h' '*.c' '*.def' | xargs clang-format-14 -i
set -euo pipefail
cd "$(dirname "$0")/.."
files=$(git ls-files '*.cpp' '*.h' '*.c' '*.def' 2>/dev/null || find lib include tools unittests runtime bench fuzz test -name '*.cpp' -o -name '*.h' -o -name '*.c' -o -name '*.def')
if ! out=$(echo "$files" | xargs clang-format-14 --dry-run --Werror 2>&1); then
  echo "$out" | grep -oE "^[^: ]+:[0-9]+:[0-9]+: error" | cut -d: -f1 | sort -u |
    sed 's/^/not formatted: /' >&2
  echo "error: run: git ls-files '*.cpp' '*.h' '*.c' '*.def' | xargs clang-format-14 -i" >&2
  exit 1
fi
echo "== format: $(echo "$files" | wc -l) files formatted"
