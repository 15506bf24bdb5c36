# Sourced by the benchmark scripts. best_of_3 COMMAND...: the wall-clock seconds of COMMAND, the best of three
# runs (its output discarded).
best_of_3() {
  local best=""
  for _ in 1 2 3; do
    local s e
    s=$(date +%s.%N)
    "$@" >/dev/null 2>&1
    e=$(date +%s.%N)
    best=$(echo "$s $e ${best:-1e9}" | awk '{d = $2 - $1; print (d < $3 ? d : $3)}')
  done
  echo "$best"
}
