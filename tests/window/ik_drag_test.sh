#!/usr/bin/env bash
# IK posing in a real window (Xvfb + xdotool): robot1's lower right arm picked with p and a click, k, then its end
# pressed at (240, 88) and dragged in five moves to (200, 150); a screenshot mid-drag shows the target and the
# chain's line; n and w keep the pose as a keyframe. The written pose equals, bit for bit, the one the headless
# script tests/cli/ik.kfs gives for the same press and end point (the pose depends only on where the mouse is).
set -u
keyframer=$1 src=$2
rm -f ik.json ik.log ik_headless.json
. "$(dirname "$0")/drag_session.sh"
"$keyframer" --headless --script "$src/tests/cli/ik.kfs" >ik_headless.log 2>&1 && mv ik_bent.json ik_headless.json ||
  { echo "the headless run failed"; cat ik_headless.log; exit 1; }
open_window "$keyframer" ik.log ik.json --autosave 0 || exit 1
xdotool key --delay 100 a p
xdotool mousemove --window "$wid" 205 88 click 1
wait_for_line ik.log "picked robot1_lower_right_arm" || exit 1
xdotool key --delay 100 k
wait_for_line ik.log "IK posing: on" || exit 1
press_and_move 240 88 "232 100" "224 113" "216 125" "208 138" "200 150"
import -window root shot_ik_drag.png
xdotool mouseup 1
finish_session ik.log "wrote 1 keyframes to ik.json" n w Escape
# The keyframe's RBTs against the headless pose's: the same numbers.
window_rbts=$(sed -n '/"keyframes"/,$p' ik.json | grep -o '{"t": [^}]*}')
headless_rbts=$(sed -n '/"keyframes"/,$p' ik_headless.json | grep -o '{"t": [^}]*}')
[ -n "$window_rbts" ] && [ "$window_rbts" = "$headless_rbts" ] || {
  echo "the window's pose differs from the headless script's"
  diff <(echo "$window_rbts") <(echo "$headless_rbts") | head -10
  fail=1
}
[ $fail -eq 0 ] && echo "the arm dragged by its end in the window: the same pose as the headless script's" || cat ik.log
exit $fail
