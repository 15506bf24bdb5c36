#!/usr/bin/env bash
# The real-window test: Xvfb + xdotool drive the editor on lavapipe with validation on. Types keys (make
# keyframes, move between them, save with w), resizes the window a few times, quits with Esc, then checks the
# written file, what the editor printed, and the exit status. Leaves screenshots in the working folder. Further
# arguments go to the interactive session's keyframer (--present swapchain: the same session through the swapchain).
set -u
keyframer=$1
shift
out=$PWD
rm -f anim.json app.log shot_*.png
. "$(dirname "$0")/xvfb.sh"
app=""
cleanup() { [ -n "$app" ] && kill "$app" 2>/dev/null; [ -n "${xvfb:-}" ] && kill "$xvfb" 2>/dev/null; wait 2>/dev/null; }
trap cleanup EXIT
start_xvfb || exit 1

"$keyframer" "$@" anim.json >app.log 2>&1 &
app=$!
wid=$(timeout 30 xdotool search --sync --name '^Keyframer' | head -1)
[ -n "$wid" ] || { echo "the window never appeared"; cat app.log; exit 1; }
xdotool windowfocus --sync "$wid"
sleep 0.5
fail=0
check() { grep -q -- "$1" app.log || { echo "app.log lacks: $1"; fail=1; }; }

xdotool key --delay 100 n n n v          # three keyframes, then robot1's eye
sleep 0.3
import -window root shot_1_robot1_eye.png
xdotool key --delay 100 v v less less greater   # back to the sky; keyframe 1, then 2
# The HUD's timeline at 512 x 512: three marks at x = 20, 256 and 492 on the strip at y = 496. Clicking the
# first makes keyframe 1 current (as '<' would); then '>' goes back to keyframe 2 for what follows.
xdotool mousemove --window "$wid" 20 496 click 1
sleep 0.3
xdotool key --delay 100 greater
xdotool windowsize --sync "$wid" 700 400
sleep 0.3
import -window root shot_2_resized.png
xdotool windowsize --sync "$wid" 300 500
sleep 0.3
xdotool windowsize --sync "$wid" 512 512
sleep 0.3
xdotool key --delay 100 d w Escape
for _ in $(seq 100); do kill -0 "$app" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$app" 2>/dev/null; then echo "the editor did not quit on Esc"; fail=1; fi
wait "$app"
rc=$?
[ "$rc" -eq 0 ] || { echo "exit status $rc"; fail=1; }
check "new keyframe 3 of 3"
check "view: robot1"
check "now at keyframe 1 of 3"
check "now at keyframe 2 of 3"
[ "$(grep -c "now at keyframe 1 of 3" app.log)" -ge 2 ] || { echo "the timeline click did not select keyframe 1"; fail=1; }
check "deleted; now at keyframe 1 of 2"
check "wrote 2 keyframes to anim.json"
check "^quit"
frames=$(grep -c '{"rbts"' anim.json 2>/dev/null || echo 0)
[ "$frames" -eq 2 ] || { echo "anim.json holds $frames keyframes, expected 2"; fail=1; }
if grep -q "validation error" app.log; then echo "validation errors"; fail=1; fi
[ $fail -eq 0 ] || { echo "--- app.log"; cat app.log; }

# A script replayed in the window (no --headless): a frame presented after each line, then it quits by itself.
rm -f cli_capture.png cli_pose.json
src=$(cd "$(dirname "$0")/../.." && pwd)
timeout 60 "$keyframer" --script "$src/tests/cli/capture.kfs" "$src/assets/animations/wave.json" >script.log 2>&1
rc=$?
[ "$rc" -eq 0 ] || { echo "scripted window run: exit status $rc"; cat script.log; fail=1; }
[ -f cli_capture.png ] && [ -f cli_pose.json ] || { echo "scripted window run wrote no capture or pose"; fail=1; }
grep -q "read 9 keyframes" script.log || { echo "scripted window run did not read the sample"; fail=1; }
# The window renders in its swapchain's format (B8G8R8A8 here) and copies frames; its capture reads that back and
# must be byte for byte the headless run's (R8G8B8A8) capture of the same script.
mkdir -p headless_same && (cd headless_same && "$keyframer" --headless --script "$src/tests/cli/capture.kfs" \
  "$src/assets/animations/wave.json" >/dev/null 2>&1)
cmp -s cli_capture.png headless_same/cli_capture.png || { echo "the window's capture differs from the headless one"; fail=1; }
# A lost device in the window (the test hook fails the fourth submission: line 3's capture and its frame count alike): one line, the keyframes
# saved beside the file, exit status 3.
rm -f winlost.json winlost.recovery.json
KEYFRAMER_FAKE_DEVICE_LOST_AFTER=3 timeout 60 "$keyframer" --script "$src/tests/cli/device_lost.kfs" winlost.json >lost.log 2>&1
rc=$?
[ "$rc" -eq 3 ] || { echo "device lost in the window: exit status $rc, expected 3"; cat lost.log; fail=1; }
grep -q "device was lost" lost.log || { echo "device lost in the window: no message"; fail=1; }
[ "$(grep -c '{"rbts"' winlost.recovery.json 2>/dev/null)" = 2 ] || { echo "no recovery file with 2 keyframes"; cat lost.log; fail=1; }

echo "screenshots in $out"
exit $fail
