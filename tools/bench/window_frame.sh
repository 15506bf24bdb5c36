#!/usr/bin/env bash
# The window frame at 512 x 512 under Xvfb on lavapipe, with and without the HUD, against vkcube's frame and
# Keyframer's headless frame in the same run. A frame is (the time of a scripted window run of 1,000 `tick`
# lines - the same with 10) / 990: each script line presents one frame. Best of 3 each. The window presents as it
# does by default (auto: X11 shared memory on lavapipe), and once more through the Vulkan swapchain
# (--present swapchain) for comparison. Figures for BENCHMARKS.md.
# usage: tools/bench/window_frame.sh [KEYFRAMER_BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
. tools/env.sh
bin=${1:-$PWD/build/release}
work=$(mktemp -d)
. tests/window/xvfb.sh
. tools/bench/best_of_3.sh
trap '[ -n "${xvfb:-}" ] && kill "$xvfb" 2>/dev/null; rm -rf "$work"' EXIT
cd "$work"
start_xvfb

frame_ms() { echo "$1 $2" | awk '{printf "%.3f", ($2 - $1) / 990 * 1000}'; }

for n in 10 1000; do
  { echo "key i"; for _ in $(seq "$n"); do echo "tick"; done; } >ticks_$n.kfs
done
wave=$OLDPWD/assets/animations/wave.json
no_hud_10=$(best_of_3 "$bin/keyframer" --no-hud --script ticks_10.kfs "$wave")
no_hud_1000=$(best_of_3 "$bin/keyframer" --no-hud --script ticks_1000.kfs "$wave")
hud_10=$(best_of_3 "$bin/keyframer" --script ticks_10.kfs "$wave")
hud_1000=$(best_of_3 "$bin/keyframer" --script ticks_1000.kfs "$wave")
sc_10=$(best_of_3 "$bin/keyframer" --present swapchain --no-hud --script ticks_10.kfs "$wave")
sc_1000=$(best_of_3 "$bin/keyframer" --present swapchain --no-hud --script ticks_1000.kfs "$wave")
vk_10=$(best_of_3 vkcube --c 10 --width 512 --height 512)
vk_1000=$(best_of_3 vkcube --c 1000 --width 512 --height 512)
headless=$("$bin/keyframer-bench" --benchmark_filter='BM_HeadlessFrame/500$' --benchmark_min_time=0.5 2>/dev/null |
  awk '/^BM_HeadlessFrame\/500/ {print $2}')

w=$(frame_ms "$no_hud_10" "$no_hud_1000")
h=$(frame_ms "$hud_10" "$hud_1000")
v=$(frame_ms "$vk_10" "$vk_1000")
s=$(frame_ms "$sc_10" "$sc_1000")
echo "window frame, 512 x 512, --no-hud: $w ms (runs of 10 and 1000 lines: $no_hud_10 s, $no_hud_1000 s)"
echo "window frame, 512 x 512, with the HUD: $h ms ($hud_10 s, $hud_1000 s)"
echo "window frame, 512 x 512, --no-hud --present swapchain: $s ms ($sc_10 s, $sc_1000 s)"
echo "vkcube frame, 512 x 512: $v ms ($vk_10 s, $vk_1000 s)"
echo "headless frame (BM_HeadlessFrame/500): $headless ms"
echo "$w $h $headless $s" | awk '{printf "window / headless: %.2f (target at most 1.3); HUD adds %.0f%% (target at most 15%%); swapchain window / headless: %.2f\n", $1 / $3, ($2 / $1 - 1) * 100, $4 / $3}'
