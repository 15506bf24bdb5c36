#!/usr/bin/env bash
# Dragging a keyframe's mark along the HUD timeline in a real window (Xvfb + xdotool): the wave sample's keyframe
# 2 (the fourth mark) pressed and dragged 20 pixels right moves it later in time by whole steps; the segments on
# both sides change and the total does not. Then w and Esc: the written file holds two own step counts that add up
# to the two segments' old 240, and the later keyframes did not move.
set -u
keyframer=$1 src=$2
. "$(dirname "$0")/drag_session.sh"
open_on_wave "$keyframer" "$src" drag || exit 1
# Nine marks on the strip at y = 496, from x = 20 to 492: the fourth (list index 3, keyframe 2) at x = 197.
press_and_move 197 496 "201 496" "205 496" "209 496" "213 496" "217 496"
xdotool mouseup 1
sleep 0.3  # a frame after the release, for the screenshot: nothing to wait for but the frame
import -window root shot_timeline_drag.png
finish_session drag.log "wrote 9 keyframes to drag.json" w Escape
steps=$(grep -o '"steps": [0-9]*' drag.json | awk '{print $2}')
count=$(echo "$steps" | grep -c .)
sum=$(echo "$steps" | awk '{s += $1} END {print s + 0}')
first=$(echo "$steps" | head -1)
[ "$count" -eq 2 ] || { echo "expected two own step counts, found $count: $steps"; fail=1; }
[ "$sum" -eq 240 ] || { echo "the two segments add up to $sum steps, expected 240"; fail=1; }
[ "${first:-0}" -gt 120 ] || { echo "the keyframe did not move later: the segment before it takes ${first:-?} steps"; fail=1; }
[ $fail -eq 0 ] && echo "the mark dragged 20 px: segments of $(echo $steps) steps (240 in all)" || cat drag.log
exit $fail
