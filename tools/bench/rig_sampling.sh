#!/usr/bin/env bash
# Issue 29's rig-sampling target side by side in one run: the Sampler and LocalToWorld's per-joint time
# (BM_SampleRig/22 and /100, with world matrices; BM_SampleRigBaseline, the loops a processor without AVX2 runs,
# beside) against a node of BM_SampleFrameTimedPlayback/10 (22 local poses), both of an older build BEFORE (the commit the target was set
# against, built beside: see before_after.sh) and of this one. The two binaries run alternately, ROUNDS times
# each (default 5), and each figure is the median; the goal is a per-joint time at most 0.47x BEFORE's per node.
# usage: tools/bench/rig_sampling.sh BEFORE_BENCH [AFTER_BENCH] [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/../.."
. tools/env.sh
[ $# -ge 1 ] || { echo "usage: rig_sampling.sh BEFORE_BENCH [AFTER_BENCH] [ROUNDS]" >&2; exit 2; }
before=$1 after=${2:-$PWD/build/release/keyframer-bench} rounds=${3:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for ((r = 0; r < rounds; ++r)); do
  "$before" --benchmark_filter='BM_SampleFrameTimedPlayback/10$' --benchmark_min_time=0.5 2>/dev/null |
    awk '/^BM_/ { print "before", $1, $2 }' >>"$work/all"
  "$after" --benchmark_filter='BM_SampleFrameTimedPlayback/10$|BM_SampleRig/|BM_SampleRigBaseline/' \
    --benchmark_min_time=0.5 2>/dev/null | awk '/^BM_/ { print "after", $1, $2 }' >>"$work/all"
done
awk -v rounds="$rounds" '
  { t[$1 " " $2] = t[$1 " " $2] " " $3 }
  function median(list,   a, m, i, j, x) {
    m = split(list, a, " ")
    for (i = 2; i <= m; ++i) { x = a[i]; for (j = i - 1; j >= 1 && a[j] > x; --j) a[j + 1] = a[j]; a[j + 1] = x }
    return m % 2 ? a[(m + 1) / 2] : (a[m / 2] + a[m / 2 + 1]) / 2
  }
  END {
    node = median(t["before BM_SampleFrameTimedPlayback/10"]) / 22
    now = median(t["after BM_SampleFrameTimedPlayback/10"]) / 22
    printf "medians of %d rounds, nanoseconds\n", rounds
    printf "a node of BM_SampleFrameTimedPlayback/10: before %.1f, this build %.1f\n", node, now
    n = split("BM_SampleRig/22 22 BM_SampleRig/100 104 BM_SampleRigBaseline/22 22 BM_SampleRigBaseline/100 104", w, " ")
    for (i = 1; i < n; i += 2) {
      joint = median(t["after " w[i]]) / w[i + 1]
      printf "%s: %.1f a joint; / a node before: %.2f (goal 0.47: %s); / a node of this build: %.2f\n", w[i], joint,
        joint / node, joint / node <= 0.47 ? "met" : "NOT met", joint / now
    }
  }' "$work/all"
