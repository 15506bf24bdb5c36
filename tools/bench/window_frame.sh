#!/usr/bin/env bash
# The window frame under Xvfb, with and without the HUD, against vkcube's frame and Keyframer's headless frame in
# the same run. A frame is (the time of a scripted window run of 1,000 `tick` lines - the same with 10) / 990:
# each script line presents one frame. The window presents as it does by default (auto: X11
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
  # The big rig's: its bones ('b') and the dope sheet ('r') on, as a person posing a big rig works.
  { echo "key i"; echo "key b"; echo "key r"; for _ in $(seq "$n"); do echo "tick"; done; } >big_ticks_$n.kfs
done
wave=$OLDPWD/assets/animations/wave.json

# The window's runs are interleaved (each repetition runs every configuration once, 10 lines then 1,000), so the
# machine's load at any moment weighs on all of them alike; the best of KEYFRAMER_WINDOW_REPS (default 5) each.
# The fourth: x11-shm's copying path (read back, then copied into shared memory), beside the default that renders
# straight into it on lavapipe.
# The fifth: a character of your own of Khronos' Cesium Man's size (issue 38), generated: 19 joints, one skinned
# mesh of 4,560 triangles, the checked texture (keyframer-mannequin --rig 19 12 9 --textured), with a new
# animation file (nothing to read: the scene in its rest pose, as the robots stand in wave.json's first keyframe).
"$bin/keyframer-mannequin" character.glb --rig 19 12 9 --textured >/dev/null
# The sixth: a big rig (issue 38, item 2): 160 joints, 49,920 triangles (--rig 160 12 12), the bones and the dope
# sheet on, with the HUD (the dope sheet is in it).
"$bin/keyframer-mannequin" big_rig.glb --rig 160 12 12 >/dev/null
names=("--no-hud --present $present" "with the HUD, --present $present" "--no-hud --present swapchain"
  "x11-shm copying (KEYFRAMER_NO_HOST_IMPORT=1), no HUD"
  "a character (19 joints, 4,560 triangles, textured), --no-hud --present $present"
  "a big rig (160 joints, 49,920 triangles), its bones and the dope sheet on, --present $present")
args=("--no-hud --present $present" "--present $present" "--no-hud --present swapchain" "--no-hud --present x11-shm"
  "--no-hud --present $present --scene character.glb" "--present $present --scene big_rig.glb")
envs=("" "" "" "KEYFRAMER_NO_HOST_IMPORT=1" "" "")
anims=("$wave" "$wave" "$wave" "$wave" character.json big_rig.json)
scripts=(ticks ticks ticks ticks ticks big_ticks)
ok=() best10=() best1000=()
for i in "${!names[@]}"; do
  # shellcheck disable=SC2086  # the arguments are words
  if env ${envs[$i]} "$bin/keyframer" ${args[$i]} --size "$size" --script "${scripts[$i]}_10.kfs" "${anims[$i]}" >probe.log 2>&1; then
    ok[$i]=1
  else
    echo "window frame, $size, ${names[$i]}: failed: $(grep -m1 . probe.log)"
  fi
done
# The headless frame is measured in every repetition too, between the window runs, and the best kept, as theirs
# are: a single measurement at the end compared a moment of the machine with the best of five others.
headless=""
for _ in $(seq "${KEYFRAMER_WINDOW_REPS:-5}"); do
  headless=$(lower "$(headless_frame_ms "$bin")" "$headless")
  for i in "${!names[@]}"; do
    [ -n "${ok[$i]:-}" ] || continue
    # shellcheck disable=SC2086
    best10[$i]=$(lower "$(seconds env ${envs[$i]} "$bin/keyframer" ${args[$i]} --size "$size" \
      --script "${scripts[$i]}_10.kfs" "${anims[$i]}")" "${best10[$i]:-}")
    # shellcheck disable=SC2086
    best1000[$i]=$(lower "$(seconds env ${envs[$i]} "$bin/keyframer" ${args[$i]} --size "$size" \
      --script "${scripts[$i]}_1000.kfs" "${anims[$i]}")" "${best1000[$i]:-}")
  done
done

{
  for i in "${!names[@]}"; do
    [ -n "${ok[$i]:-}" ] || continue
    echo "window frame, $size, ${names[$i]}: $(frame_ms "${best10[$i]}" "${best1000[$i]}") ms (runs of 10 and 1000 lines: ${best10[$i]} s, ${best1000[$i]} s)"
  done
  if command -v vkcube >/dev/null; then
    v10=$(best_of_3 vkcube --c 10 --width "$width" --height "$height")
    v1000=$(best_of_3 vkcube --c 1000 --width "$width" --height "$height")
    echo "vkcube frame, $size: $(frame_ms "$v10" "$v1000") ms ($v10 s, $v1000 s)"
  fi
  echo "headless frame (BM_HeadlessFrame/500, 500 x 500, the best of the repetitions): $headless ms"
} | tee frames.txt
awk '
  function ms() { return match($0, /: [0-9.]+ ms/) ? substr($0, RSTART + 2, RLENGTH - 5) + 0 : 0 }
  /^window frame/ && /--no-hud --present swapchain:/ { s = ms(); next }
  /^window frame/ && /copying/ { c = ms(); next }
  /^window frame/ && /a character/ { ch = ms(); next }
  /^window frame/ && /a big rig/ { big = ms(); next }
  /^window frame/ && /--no-hud/ { w = ms() }
  /^window frame/ && /with the HUD/ { h = ms() }
  /^headless frame/ { headless = $NF == "ms" ? $(NF - 1) + 0 : 0 }
  END {
    if (w && headless) printf "window / headless: %.2f (target at most 0.85, issue 29; 1.3 before it)\n", w / headless
    if (w && c) printf "x11-shm rendering into shared memory / copying into it: %.2f\n", w / c
    if (w && h) printf "the HUD adds %.0f%% (target at most 15%%: %s)\n", (h / w - 1) * 100, h / w <= 1.15 ? "met" : "NOT met"
    if (s && headless) printf "swapchain window / headless: %.2f\n", s / headless
    if (w && big) printf "a big rig with its bones and the dope sheet / the robots: %.2f (target at most 2, issue 38: %s)\n", big / w, big / w <= 2 ? "met" : "NOT met"
    if (w && ch) printf "a character / the robots: %.2f (target at most 1.2, issue 38: %s)\n", ch / w, ch / w <= 1.2 ? "met" : "NOT met"
  }' frames.txt
