#!/usr/bin/env bash
# A scene of your own in a real window (Xvfb + xdotool): the editor opened with --scene on the mannequin shows what
# the headless golden shows (the screenshot key against tests/golden/mannequin_sky.png), then its left forearm is
# picked with p and a click and turned by a left drag, keyed with n and written with w: the file names its scene
# and holds the turned forearm.
set -u
keyframer=$1 imgdiff=$2 src=$3
rm -rf scene_drag && mkdir scene_drag && cd scene_drag || exit 1
cp "$src/assets/characters/mannequin.glb" .
. "$src/tests/window/drag_session.sh"
open_window "$keyframer" app.log pose.json --scene mannequin.glb --autosave 0 --no-hud || exit 1
xdotool key --delay 100 s
wait_for_line app.log "screenshot written to" || exit 1
xdotool key --delay 100 p
xdotool mousemove --window "$wid" 370 162 click 1
wait_for_line app.log "picked forearm.L" || exit 1
press_and_move 480 140 "460 115" "440 90" "420 65" "400 40" "390 30"
xdotool mouseup 1
finish_session app.log "wrote 1 keyframes to pose.json" n w Escape
grep -q '"scene": "mannequin.glb"' pose.json || { echo "the file does not name its scene"; fail=1; }
# forearm.L is the ninth RBT of the frame (sky, ground, mannequin, hips, spine, neck, head, upper_arm.L, forearm.L):
# its rotation is no longer the identity.
forearm=$(sed -n '/"keyframes"/,$p' pose.json | grep -o '{"t": [^}]*}' | sed -n 9p)
case "$forearm" in *'"q": [1, 0, 0, 0]'*|"") echo "the drag did not turn the forearm: $forearm"; fail=1 ;; esac
shot=$(ls screenshot_*.png 2>/dev/null | head -1)
if [ -z "$shot" ]; then echo "no screenshot"; fail=1
elif ! "$imgdiff" "$src/tests/golden/mannequin_sky.png" "$shot" shot.diff.png; then
  echo "the window's frame differs from the golden"; fail=1
fi
[ $fail -eq 0 ] && echo "the mannequin posed in the window: $forearm"
exit $fail
