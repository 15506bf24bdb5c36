#!/usr/bin/env bash
# Formats every C++ source with .clang-format (Debian's clang-format); --check changes nothing and exits 1, naming
# the files, when any differs from its formatted self (the test suite runs it so).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "format.sh: clang-format is missing; run tools/setup.sh" >&2; exit 2; }
mapfile -t files < <(find engine editor tools tests -name '*.cpp' -o -name '*.h' | sort)
if [ "${1:-}" = --check ]; then
  bad=0
  for f in "${files[@]}"; do
    if ! clang-format "$f" | cmp -s - "$f"; then echo "format.sh: $f is not formatted (run tools/format.sh)"; bad=1; fi
  done
  exit $bad
fi
clang-format -i "${files[@]}"
