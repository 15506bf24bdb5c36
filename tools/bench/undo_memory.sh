#!/usr/bin/env bash
# Undo memory with a long animation: a 10,000-keyframe file read and written (run A) against the same run with
# 200 presses of 'u' in between (run B), both headless. Prints the peak resident memory of each, their ratio
# (the target: B within 1.3x of A) and the time a press costs. Figures go into BENCHMARKS.md.
# usage: tools/bench/undo_memory.sh [KEYFRAMER_BINARY]
set -euo pipefail
cd "$(dirname "$0")/../.."
. tools/env.sh
. tools/bench/best_of_3.sh
bin=${1:-$PWD/build/release/keyframer}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# The long animation: 10,000 keyframes of random poses with every digit (as an animation a person made, about
# 36 MB), written by awk in the JSON format and read by the editor below.
head -n 3 "$OLDPWD/assets/animations/wave.json" >long.json
awk 'BEGIN {
  srand(11); print " \"keyframes\": [";
  for (k = 0; k < 10000; ++k) {
    printf "  {\"rbts\": [\n";
    for (i = 0; i < 22; ++i) {
      w = rand() - 0.5; x = rand() - 0.5; y = rand() - 0.5; z = rand() - 0.5; n = sqrt(w*w + x*x + y*y + z*z);
      printf "    {\"t\": [%.17g, %.17g, %.17g], \"q\": [%.17g, %.17g, %.17g, %.17g]}%s\n",
             6*rand()-3, 6*rand()-3, 6*rand()-3, w/n, x/n, y/n, z/n, i < 21 ? "," : "]}" (k < 9999 ? "," : "");
    }
  }
  print " ]}";
}' >>long.json
echo "animation: $(grep -c '"rbts"' long.json) keyframes, $(du -m long.json | cut -f1) MB"

printf 'key i\nkey w\n' >read_write.kfs
presses() { echo "key i"; for _ in $(seq 10); do echo "key >"; done; for _ in $(seq "$1"); do echo "key u"; done; echo "key w"; }
presses 200 >presses.kfs
presses 1000 >presses1000.kfs

run() {  # peak KiB of one run, and its seconds (best of 3)
  local kib
  kib=$(/usr/bin/time -f %M "$bin" --headless --script "$1" long.json 2>&1 >/dev/null | tail -1)
  echo "$kib $(best_of_3 "$bin" --headless --script "$1" long.json)"
}
read -r a_kib a_s < <(run read_write.kfs)
read -r b_kib b_s < <(run presses.kfs)
read -r c_kib c_s < <(run presses1000.kfs)
echo "run A (read, write): peak RSS $a_kib KiB, $a_s s"
echo "run B (read, 200 x u, write): peak RSS $b_kib KiB, $b_s s"
echo "run C (read, 1000 x u, write): peak RSS $c_kib KiB, $c_s s"
echo "$a_kib $b_kib $c_kib $b_s $c_s" | awk '{printf "peak RSS ratio B / A: %.3f (target <= 1.3), C / A: %.3f; time per press (C - B) / 800: %.3f ms\n", $2 / $1, $3 / $1, ($5 - $4) / 800 * 1000}'
