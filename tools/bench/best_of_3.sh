# Sourced by the benchmark scripts.
# seconds COMMAND...: the wall-clock seconds of one run of COMMAND (its output discarded).
# lower A [B]: the smaller of two figures (B absent: A).
# best_of_3 COMMAND...: the seconds of COMMAND, the best of three runs.
# headless_frame_ms BUILD_DIR: one measurement of BM_HeadlessFrame/500 (milliseconds), the scripts' reference frame.
seconds() {
  local s e
  s=$(date +%s.%N)
  "$@" >/dev/null 2>&1
  e=$(date +%s.%N)
  echo "$s $e" | awk '{print $2 - $1}'
}
lower() { echo "$1 ${2:-1e9}" | awk '{print ($1 < $2 ? $1 : $2)}'; }
best_of_3() {
  local best=""
  for _ in 1 2 3; do best=$(lower "$(seconds "$@")" "$best"); done
  echo "$best"
}
headless_frame_ms() {
  "$1/keyframer-bench" --benchmark_filter='BM_HeadlessFrame/500$' --benchmark_min_time=0.5 2>/dev/null |
    awk '/^BM_HeadlessFrame\/500/ {print $2}'
}
