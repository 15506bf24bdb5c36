#!/usr/bin/env bash
# What the window shows is the frame, byte for byte, with either presenter (--present swapchain and x11-shm, and
# auto, which picks x11-shm on lavapipe): a screenshot of the window (ImageMagick's import) of the wave sample at
# keyframe 1 equals the headless capture of the same state, at 512 x 512 and again after the window is resized to
# 300 x 200. x11-shm renders straight into shared memory on lavapipe (it says nothing); with the copying path
# (KEYFRAMER_NO_HOST_IMPORT=1, as on a device without VK_EXT_external_memory_host, or when the direct path's first
# segment cannot be had) it says so once in one line and is still exact. When x11-shm cannot get the shared memory
# for the new size (the fault hook KEYFRAMER_FAIL_SHM_AT=4 fails the fourth segment: the copying path's and the
# direct path's two at start, then the resize's first, as a system whose shared memory is used up would), the
# window says so in one line and goes on through the swapchain, still exact. A script's `size` larger, then smaller, than the window (the
# frame's top-left part is shown) runs cleanly through both (it crashed through the swapchain before). Then on an
# X server without MIT-SHM: --present x11-shm refuses in one line (exit status 3), and auto falls back to the
# swapchain and still shows the exact frame. Validation is on; any error fails the test.
set -u
keyframer=$1 imgdiff=$2 src=$3
rm -rf present && mkdir present && cd present || exit 1
cp "$src/assets/animations/wave.json" wave.json
echo "capture expected.png" >capture.kfs
"$keyframer" --headless --load --script capture.kfs wave.json >/dev/null 2>&1 && mv expected.png expected_512.png
"$keyframer" --headless --load --size 300x200 --script capture.kfs wave.json >/dev/null 2>&1 &&
  mv expected.png expected_300.png
[ -f expected_512.png ] && [ -f expected_300.png ] || { echo "no headless captures"; exit 1; }
. "$(dirname "$0")/xvfb.sh"
app=""
cleanup() { [ -n "$app" ] && kill "$app" 2>/dev/null; [ -n "${xvfb:-}" ] && kill "$xvfb" 2>/dev/null; wait 2>/dev/null; }
trap cleanup EXIT
fail=0

# same EXPECTED SHOT WINDOW: a screenshot of WINDOW equals the capture in every channel of every pixel. A loaded
# machine may not have shown the frame yet: up to three screenshots, a second apart.
same() {
  local out
  for _ in 1 2 3; do
    timeout 10 import -window "$3" "PNG32:$2"
    out=$("$imgdiff" "$1" "$2")
    case $out in "max channel difference 0/255;"*) return 0 ;; esac
    sleep 1
  done
  echo "$2 differs from $1: $out"
  fail=1
}

# shows NAME ARGS...: opens the window with ARGS, screenshots it at 512 x 512 and at 300 x 200, quits with Esc.
shows() {
  local name=$1 wid
  shift
  "$keyframer" "$@" --no-hud --load --autosave 0 wave.json >"$name.log" 2>&1 &
  app=$!
  wid=$(timeout 30 xdotool search --sync --name '^Keyframer' | head -1)
  [ -n "$wid" ] || { echo "$name: the window never appeared"; cat "$name.log"; fail=1; return; }
  sleep 1
  same expected_512.png "${name}_512.png" "$wid"
  timeout 10 xdotool windowsize --sync "$wid" 300 200 || { echo "$name: the window did not resize"; fail=1; }
  sleep 1
  same expected_300.png "${name}_300.png" "$wid"
  xdotool key --window "$wid" Escape
  for _ in $(seq 100); do kill -0 "$app" 2>/dev/null || break; sleep 0.1; done
  wait "$app"
  local rc=$?
  app=""
  [ "$rc" -eq 0 ] || { echo "$name: exit status $rc"; cat "$name.log"; fail=1; }
  if grep -q "validation error" "$name.log"; then echo "$name: validation errors"; cat "$name.log"; fail=1; fi
}

start_xvfb || exit 1
shows swapchain --present swapchain
shows shm --present x11-shm
[ -s shm.log ] && grep -q "copied" shm.log && { echo "x11-shm copied its frames on lavapipe:"; cat shm.log; fail=1; }
shows auto
export KEYFRAMER_NO_HOST_IMPORT=1
shows shm_copy --present x11-shm
unset KEYFRAMER_NO_HOST_IMPORT
want="keyframer: --present x11-shm: host memory import turned off (KEYFRAMER_NO_HOST_IMPORT=1); frames are copied into shared memory"
[ "$(grep -c "copied" shm_copy.log)" = 1 ] && grep -qxF "$want" shm_copy.log ||
  { echo "shm_copy: not once this line in its log: $want"; cat shm_copy.log; fail=1; }
export KEYFRAMER_FAIL_SHM_AT=2
shows shm_no_direct --present x11-shm
unset KEYFRAMER_FAIL_SHM_AT
want="keyframer: --present x11-shm: shmget: No space left on device; frames are copied into shared memory"
grep -qxF "$want" shm_no_direct.log || { echo "shm_no_direct: no such line in its log:"; cat shm_no_direct.log; fail=1; }
for mode in x11-shm auto; do
  export KEYFRAMER_FAIL_SHM_AT=4
  shows "shm_fails_$mode" --present "$mode"
  unset KEYFRAMER_FAIL_SHM_AT
  want="keyframer: --present x11-shm: shmget: No space left on device; the window presents through the Vulkan swapchain from now on"
  grep -qxF "$want" "shm_fails_$mode.log" || { echo "shm_fails_$mode: no such line in its log:"; cat "shm_fails_$mode.log"; fail=1; }
done
printf 'size 100 80\ntick\nsize 30 20\ntick\ncapture small.png\n' >sizes.kfs
for mode in swapchain x11-shm; do
  rm -f small.png
  timeout 60 "$keyframer" --present "$mode" --no-hud --size 64x48 --script sizes.kfs wave.json >"sizes_$mode.log" 2>&1
  rc=$?
  [ "$rc" -eq 0 ] || { echo "$mode: a script's size past the window: exit status $rc"; cat "sizes_$mode.log"; fail=1; }
  if grep -q "validation error" "sizes_$mode.log"; then echo "$mode: validation errors"; cat "sizes_$mode.log"; fail=1; fi
  identify small.png 2>/dev/null | grep -q "PNG 30x20" || { echo "$mode: no 30 x 20 capture"; fail=1; }
done
kill "$xvfb"
wait "$xvfb" 2>/dev/null
xvfb=""

start_xvfb -extension MIT-SHM || exit 1
"$keyframer" --present x11-shm --no-hud --script capture.kfs wave.json >refused.log 2>&1
rc=$?
[ "$rc" -eq 3 ] || { echo "x11-shm without MIT-SHM: exit status $rc, expected 3"; fail=1; }
[ "$(cat refused.log)" = "keyframer: --present x11-shm: the X server has no MIT-SHM" ] ||
  { echo "x11-shm without MIT-SHM said:"; cat refused.log; fail=1; }
shows fallback
exit $fail
