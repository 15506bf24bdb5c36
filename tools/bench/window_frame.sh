#!/usr/bin/env bash
# The window frame under Xvfb, with and without the HUD, against vkcube's frame and Keyframer's headless frame in
# the same run. A frame is (the time of a scripted window run of 1,000 `tick` lines - the same with 10) / 990:
# each script line presents one frame. Best of 3 each. The window presents as it does by default (auto: X11
# shared memory on lavapipe), and once more through the Vulkan swapchain (--present swapchain) for comparison.
# Figures for BENCHMARKS.md.
# usage: tools/bench/window_frame.sh [KEYFRAMER_BUILD_DIR]
# KEYFRAMER_WINDOW_SIZE (default 512x512) and KEYFRAMER_WINDOW_PRESENT (default auto) change the main runs; the
# GPU check (tools/gpu/device_check.sh) runs it on the GPU with x11-shm, since Xvfb offers a GPU's swapchain
# nothing to present to; KEYFRAMER_XVFB_ARGS are added to Xvfb's command line. A run that fails is reported with
# its first line and left out.
set -euo pipefail
cd "$(dirname "$0")/../.."
. tools/env.sh
bin=${1:-$PWD/build/release}
size=${KEYFRAMER_WINDOW_SIZE:-512x512}
present=${KEYFRAMER_WINDOW_PRESENT:-auto}
width=${size%x*} height=${size#*x}
work=$(mktemp -d)
. tests/window/xvfb.sh
. tools/bench/best_of_3.sh
xvfb=""
trap '[ -n "$xvfb" ] && kill "$xvfb" 2>/dev/null; rm -rf "$work"' EXIT
cd "$work"
# shellcheck disable=SC2086  # the extra arguments are words
XVFB_SCREEN=$((width > 1024 ? width : 1024))x$((height > 768 ? height : 768))x24 start_xvfb ${KEYFRAMER_XVFB_ARGS:-}

frame_ms() { echo "$1 $2" | awk '{printf "%.3f", ($2 - $1) / 990 * 1000}'; }

for n in 10 1000; do
  { echo "key i"; for _ in $(seq "$n"); do echo "tick"; done; } >ticks_$n.kfs
done
wave=$OLDPWD/assets/animations/wave.json

# window NAME ARGS...: the frame of a scripted window run with ARGS, or why it failed.
window() {
  local name=$1 t10 t1000
  shift
  if ! "$bin/keyframer" "$@" --size "$size" --script ticks_10.kfs "$wave" >probe.log 2>&1; then
    echo "window frame, $size, $name: failed: $(grep -m1 . probe.log)"
    return
  fi
  t10=$(best_of_3 "$bin/keyframer" "$@" --size "$size" --script ticks_10.kfs "$wave")
  t1000=$(best_of_3 "$bin/keyframer" "$@" --size "$size" --script ticks_1000.kfs "$wave")
  echo "window frame, $size, $name: $(frame_ms "$t10" "$t1000") ms (runs of 10 and 1000 lines: $t10 s, $t1000 s)"
}

{
  window "--no-hud --present $present" --no-hud --present "$present"
  window "with the HUD, --present $present" --present "$present"
  window "--no-hud --present swapchain" --no-hud --present swapchain
  if command -v vkcube >/dev/null; then
    v10=$(best_of_3 vkcube --c 10 --width "$width" --height "$height")
    v1000=$(best_of_3 vkcube --c 1000 --width "$width" --height "$height")
    echo "vkcube frame, $size: $(frame_ms "$v10" "$v1000") ms ($v10 s, $v1000 s)"
  fi
  headless=$("$bin/keyframer-bench" --benchmark_filter='BM_HeadlessFrame/500$' --benchmark_min_time=0.5 2>/dev/null |
    awk '/^BM_HeadlessFrame\/500/ {print $2}')
  echo "headless frame (BM_HeadlessFrame/500, 500 x 500): $headless ms"
} | tee frames.txt
awk '
  function ms() { return match($0, /: [0-9.]+ ms/) ? substr($0, RSTART + 2, RLENGTH - 5) + 0 : 0 }
  /^window frame/ && /--no-hud --present swapchain:/ { s = ms(); next }
  /^window frame/ && /--no-hud/ { w = ms() }
  /^window frame/ && /with the HUD/ { h = ms() }
  /^headless frame/ { headless = $NF == "ms" ? $(NF - 1) + 0 : 0 }
  END {
    if (w && headless) printf "window / headless: %.2f (target at most 1.3)\n", w / headless
    if (w && h) printf "the HUD adds %.0f%% (target at most 15%%)\n", (h / w - 1) * 100
    if (s && headless) printf "swapchain window / headless: %.2f\n", s / headless
  }' frames.txt
