#!/usr/bin/env bash
# The window frame with the dope sheet open on a long list (issue 35): the robots with 10,000 keyframes (wave.json's
# keyframes over and over), the dope sheet on ('r') and off, under Xvfb at 512 x 512 with the HUD. A frame is (the
# time of a scripted run of 110 `tick` lines - the same with 10) / 100, the best of three runs each, interleaved.
# usage: tools/bench/dope_sheet_frame.sh [KEYFRAMER_BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
. tools/env.sh
bin=${1:-$PWD/build/release}
work=$(mktemp -d)
. tests/window/xvfb.sh
. tools/bench/best_of_3.sh
xvfb=""
trap '[ -n "$xvfb" ] && kill "$xvfb" 2>/dev/null; rm -rf "$work"' EXIT
python3 - "$PWD/assets/animations/wave.json" "$work/long.json" <<'PY'
import json, sys
anim = json.load(open(sys.argv[1]))
keys = anim["keyframes"]
anim["keyframes"] = [keys[i % len(keys)] for i in range(10000)]
json.dump(anim, open(sys.argv[2], "w"))
PY
cd "$work"
start_xvfb
for n in 10 110; do
  { echo "key i"; for _ in $(seq "$n"); do echo tick; done; } >off_$n.kfs
  { echo "key i"; echo "key r"; for _ in $(seq "$n"); do echo tick; done; } >on_$n.kfs
done
for sheet in off on; do
  t10="" t110=""
  for _ in 1 2 3; do
    t10=$(lower "$(seconds "$bin/keyframer" --size 512x512 --script ${sheet}_10.kfs long.json)" "$t10")
    t110=$(lower "$(seconds "$bin/keyframer" --size 512x512 --script ${sheet}_110.kfs long.json)" "$t110")
  done
  echo "$sheet $t10 $t110" | awk '{printf "window frame, 10,000 keyframes, the dope sheet %s: %.3f ms (runs of 10 and 110 lines: %s s, %s s)\n", $1, ($3 - $2) / 100 * 1000, $2, $3}'
done
