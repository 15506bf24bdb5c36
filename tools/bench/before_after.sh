#!/usr/bin/env bash
# Runs two keyframer-bench binaries side by side, in one run: BEFORE and AFTER alternately, ROUNDS times each
# (default 3), on the benchmarks FILTER selects, and prints each benchmark's median real time for both and
# AFTER / BEFORE as a Markdown table. For a change's figures in BENCHMARKS.md: build the old commit beside
# (git worktree add /tmp/before OLD; cmake -S /tmp/before -B /tmp/before/build -G Ninja
# -DCMAKE_BUILD_TYPE=Release; cmake --build /tmp/before/build --target keyframer-bench), then
#   tools/bench/before_after.sh /tmp/before/build/keyframer-bench build/release/keyframer-bench 'BM_Sample'
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: before_after.sh BEFORE_BENCH AFTER_BENCH FILTER [ROUNDS] [MIN_TIME]" >&2; exit 2; }
before=$1 after=$2 filter=$3 rounds=${4:-3} min_time=${5:-0.5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for ((r = 0; r < rounds; ++r)); do
  for side in before after; do
    bin=$before
    [ "$side" = after ] && bin=$after
    "$bin" --benchmark_filter="$filter" --benchmark_min_time="$min_time" --benchmark_format=csv 2>/dev/null |
      awk -F, -v side="$side" 'NR > 1 && $1 ~ /^"BM_/ { gsub(/"/, "", $1); print side, $1, $3, $5 }' >>"$work/all"
  done
done
echo "| benchmark | before (median of $rounds) | after (median of $rounds) | after / before |"
echo "|---|---|---|---|"
awk '
  { t[$1 " " $2] = t[$1 " " $2] " " $3; unit[$2] = $4; if (!($2 in seen)) { seen[$2] = 1; order[++n] = $2 } }
  function median(list,   a, m, i, j, x) {
    m = split(list, a, " ")
    for (i = 2; i <= m; ++i) { x = a[i]; for (j = i - 1; j >= 1 && a[j] > x; --j) a[j + 1] = a[j]; a[j + 1] = x }
    return m % 2 ? a[(m + 1) / 2] : (a[m / 2] + a[m / 2 + 1]) / 2
  }
  END {
    for (i = 1; i <= n; ++i) {
      b = order[i]
      if (!(("before " b) in t) || !(("after " b) in t)) continue
      mb = median(t["before " b]); ma = median(t["after " b])
      printf "| %s | %.0f %s | %.0f %s | %.2f |\n", b, mb, unit[b], ma, unit[b], ma / mb
    }
  }' "$work/all"
