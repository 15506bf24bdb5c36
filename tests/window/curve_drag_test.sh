#!/usr/bin/env bash
# Dragging a curve handle in a real window (Xvfb + xdotool): the wave sample, two keyframes on (keyframe 3 of 9
# starts a linear segment), g opens the curve panel, and the first handle, drawn at (395, 143) for linear's
# (1/3, 1/3), is pressed and dragged to (374, 58), which the panel's pixels make (0.2, 1.4). Then w and Esc: the
# written file gives that segment the Bezier ease [0.2, 1.4, 2/3, 2/3], and no other keyframe has an ease.
set -u
keyframer=$1 src=$2
. "$(dirname "$0")/drag_session.sh"
open_on_wave "$keyframer" "$src" curve || exit 1
xdotool key --delay 100 greater greater g
wait_for_line curve.log "curve panel: shown" || exit 1
press_and_move 395 143 "391 126" "387 109" "382 92" "378 75" "374 58"
xdotool mouseup 1
sleep 0.3  # a frame after the release, for the screenshot: nothing to wait for but the frame
import -window root shot_curve_drag.png
finish_session curve.log "wrote 9 keyframes to curve.json" w Escape
eases=$(grep -o '"ease": [^}]*' curve.json)
count=$(echo "$eases" | grep -c .)
[ "$count" -eq 1 ] || { echo "expected one keyframe with an ease, found $count: $eases"; fail=1; }
echo "$eases" | grep -qE '^"ease": \[0\.2, 1\.(4|39999[0-9]*), 0\.666666666666666[0-9]*, 0\.666666666666666[0-9]*\]$' ||
  { echo "the ease written is not [0.2, 1.4, 2/3, 2/3]: $eases"; fail=1; }
# It is the third keyframe's (list index 2): two "rbts" lines come before it, the third starts its keyframe.
nth=$(awk '/"rbts"/ { n++ } /"ease"/ { print n; exit }' curve.json)
[ "$nth" = 3 ] || { echo "the ease is on keyframe ${nth:-none} of the list, expected 3"; fail=1; }
[ $fail -eq 0 ] && echo "the handle dragged: $eases" || cat curve.log
exit $fail
