#!/usr/bin/env bash
# The batch frame: keyframer-render of the wave sample's 721 steps at 512 x 512 (PNGs written, best of 3), a
# frame being the run's time less the time of a 1-step run, over 720; against the headless frame
# (BM_HeadlessFrame/500, best of 3, interleaved) in the same run. Figures for BENCHMARKS.md.
# usage: tools/bench/batch_frame.sh [KEYFRAMER_BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
. tools/env.sh
bin=${1:-$PWD/build/release}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. tools/bench/best_of_3.sh
wave=$PWD/assets/animations/wave.json
# Each of the three repetitions runs all three measurements, the best of each kept (the machine's load at any
# moment weighs on all of them alike).
one="" all="" headless=""
for _ in 1 2 3; do
  one=$(lower "$(seconds "$bin/keyframer-render" "$wave" --out "$work/one" --frames 0:1 --size 512x512)" "$one")
  all=$(lower "$(seconds "$bin/keyframer-render" "$wave" --out "$work/all" --size 512x512)" "$all")
  headless=$(lower "$(headless_frame_ms "$bin")" "$headless")
done
bytes=$(du -sb "$work/all" | cut -f1)
b=$(echo "$one $all" | awk '{printf "%.3f", ($2 - $1) / 720 * 1000}')
echo "batch frame, 512 x 512, PNGs written: $b ms (721 steps in $all s, 1 step in $one s; $((bytes / 721)) bytes a frame)"
echo "headless frame (BM_HeadlessFrame/500, the best of three): $headless ms"
echo "$b $headless" | awk '{printf "batch / headless: %.2f (target at most 2)\n", $1 / $2}'
