#!/usr/bin/env bash
# The farm's range arithmetic: every index of render-part.sh run as its own process (GNU parallel), the union
# of their frames compared byte for byte with one whole run.
set -euo pipefail
render=$1 src=$2 parts=${3:-5}
work=$PWD/farm
rm -rf "$work" && mkdir -p "$work/whole" "$work/parts"
anim=$src/tests/data/square_path.json
"$render" "$anim" --out "$work/whole" --size 96x64 --steps-per-segment 7 >/dev/null 2>&1
export KEYFRAMER_RENDER=$render
seq 0 $((parts - 1)) | parallel --will-cite --halt now,fail=1 \
  "$src/tools/farm/render-part.sh {} $parts $anim $work/parts --size 96x64 --steps-per-segment 7 >/dev/null 2>&1"
whole=$(ls "$work/whole" | wc -l)
[ "$whole" -eq 29 ] || { echo "whole run wrote $whole frames, expected 29 (steps 0..28)"; exit 1; }
diff -r "$work/whole" "$work/parts" && echo "the $parts parts equal the whole run, byte for byte ($whole frames)"
