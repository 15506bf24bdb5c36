#!/usr/bin/env bash
# The dope sheet in a real window (Xvfb + xdotool): the wave sample (shown keyframes at steps 0, 120, .., 720; at
# 512 pixels the axis runs from x = 120 to 502), r opens the sheet, robot1_lower_right_arm's key at step 240,
# drawn at (247, 64) in row 4, is pressed and dragged to x = 279, step 300. Then one wheel notch down over the
# sheet scrolls it a row, so a click on the top row's name picks row 1, the ground. Then w and Esc: the written
# file holds 10 keyframes, the one at step 240 without the forearm's key (null) and a new one at 300 with it alone.
set -u
keyframer=$1 src=$2
. "$(dirname "$0")/drag_session.sh"
open_on_wave "$keyframer" "$src" dope || exit 1
xdotool key --delay 100 r
wait_for_line dope.log "dope sheet: on" || exit 1
press_and_move 247 64 "255 64" "263 64" "271 64" "279 64"
xdotool mouseup 1
wait_for_line dope.log "moved robot1_lower_right_arm's key from step 240 to 300" || exit 1
xdotool mousemove --window "$wid" 30 16 click 5
sleep 0.3  # the wheel prints nothing: a frame for it to arrive
xdotool click 1
wait_for_line dope.log "picked ground" || exit 1
import -window root shot_dope_sheet_drag.png
finish_session dope.log "wrote 10 keyframes to dope.json" w Escape
python3 - dope.json <<'PY' || fail=1
import json, sys
doc = json.load(open(sys.argv[1]))
keys = doc["keyframes"]
arm = doc["nodes"].index("robot1_lower_right_arm")
nulls = [[i for i, r in enumerate(k["rbts"]) if r is None] for k in keys]
assert len(keys) == 10, f"{len(keys)} keyframes"
assert nulls[3] == [arm], f"keyframe 4 (step 240) lacks {nulls[3]}"
assert len(nulls[4]) == len(doc["nodes"]) - 1 and arm not in nulls[4], f"keyframe 5 (step 300) lacks {nulls[4]}"
assert keys[3].get("steps") == 60 and keys[4].get("steps") == 60, (keys[3].get("steps"), keys[4].get("steps"))
assert sum(1 for n in nulls if n) == 2, nulls
print("the key moved: keyframe 4 lacks the forearm, keyframe 5 holds it alone")
PY
[ $fail -eq 0 ] || cat dope.log
exit $fail
