#!/usr/bin/env bash
# Motion capture in (issue 37), measured in one run on this machine: keyframer-import of a 2-minute, 120 Hz take
# on the CMU skeleton's 31 joints (14,400 frames; tools/mocap/make_walk_bvh.py, with 0.1 degrees of capture
# noise) read, retargeted onto the mannequin and reduced, best of three (target: under 1 s); the same at 1 and 4
# minutes (the whole import should grow linearly with the steps; BM_ReduceKeys measures the reduction alone);
# and the ratio of kept keys to --no-reduce's for the shipped walk and for that noisy take.
# usage: tools/bench/mocap_import.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=$PWD/build/release
[ -x "$bin/keyframer-import" ] || tools/build.sh >/dev/null
. tools/bench/best_of_3.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene=assets/characters/mannequin.glb map=assets/maps/cmu_to_mannequin.json

echo "== machine"
echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores"
echo "== keyframer-import of a noisy 120 Hz walk on 31 joints (best of 3)"
for minutes in 1 2 4; do
  python3 tools/mocap/make_walk_bvh.py "$work/take_$minutes.bvh" "$((minutes * 60))" 0.1
  t=$(best_of_3 "$bin/keyframer-import" --scene "$scene" "$work/take_$minutes.bvh" --map "$map" -o "$work/out.json")
  line=$("$bin/keyframer-import" --scene "$scene" "$work/take_$minutes.bvh" --map "$map" -o "$work/out.json" 2>&1 | tail -1)
  echo "$minutes min ($(sed -n 's/.*: \([0-9]*\) frames read.*/\1/p' <<<"$line") frames): $t s; ${line#*: }"
  eval "t$minutes=$t"
done
echo "2 minutes: $t2 s (target under 1 s: $(awk -v t="$t2" 'BEGIN { print (t < 1 ? "met" : "NOT met") }'))"
echo "growth: 2 min / 1 min = $(awk -v a="$t2" -v b="$t1" 'BEGIN { printf "%.2f", a / b }'), 4 min / 2 min = $(awk -v a="$t4" -v b="$t2" 'BEGIN { printf "%.2f", a / b }') (linear: 2)"
echo "== kept keys against --no-reduce's"
for take in assets/motion/cmu_walk.bvh "$work/take_1.bvh"; do
  line=$("$bin/keyframer-import" --scene "$scene" "$take" --map "$map" -o "$work/out.json" 2>&1 | tail -1)
  before=$(sed -n 's/.* \([0-9]*\) keys -> .*/\1/p' <<<"$line") after=$(sed -n 's/.* keys -> \([0-9]*\) kept.*/\1/p' <<<"$line")
  echo "$(basename "$take"): $after of $before keys kept, $(awk -v a="$after" -v b="$before" 'BEGIN { printf "%.3f", a / b }')"
done
echo "== the reduction alone (BM_ReduceKeys: one channel, 1, 2 and 4 minutes of steps)"
"$bin/keyframer-bench" --benchmark_filter='BM_ReduceKeys' --benchmark_min_time=0.5 2>/dev/null | grep -E '^BM_'
