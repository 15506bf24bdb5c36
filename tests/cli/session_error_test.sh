#!/usr/bin/env bash
# Any Vulkan failure in the middle of a session, not only a lost device, saves the keyframes: a script makes two
# keyframes, then `size 40 30` makes a new render target, and the fault hook KEYFRAMER_FAIL_CREATE_AT=N fails the
# first creation after start-up. N is found by bisection (the smallest N at which start-up succeeds and the run
# still fails). Expected: exit status 3, one line on stderr naming the failure and saying the keyframes are being
# saved, NAME.recovery.json with the two keyframes, and no NAME.json written. MODE is headless or window (the
# script replayed in a window under Xvfb, with the x11-shm presenter that lavapipe gets by default).
set -u
keyframer=$1 mode=$2
rm -rf "session_error_$mode" && mkdir "session_error_$mode" && cd "session_error_$mode" || exit 1
printf 'key n\nkey n\nsize 40 30\nkey n\n' >grow.kfs
if [ "$mode" = window ]; then
  . "$(dirname "$0")/../window/xvfb.sh"
  trap '[ -n "${xvfb:-}" ] && kill "$xvfb" 2>/dev/null' EXIT
  start_xvfb || exit 1
  run=("$keyframer" --no-hud --size 64x48 --script grow.kfs lost.json)
else
  run=("$keyframer" --headless --size 64x48 --script grow.kfs lost.json)
fi

# attempt N: runs with the N-th creation failing; the status in $rc, the output in out.txt and err.txt.
attempt() {
  rm -f lost.json lost.recovery.json
  KEYFRAMER_FAIL_CREATE_AT=$1 timeout 60 "${run[@]}" >out.txt 2>err.txt
  rc=$?
}
started() { grep -q "new keyframe 2 of 2" out.txt; }

attempt 100000
[ "$rc" -eq 0 ] && ! grep -q . err.txt || { echo "without a fault: exit status $rc"; cat err.txt; exit 1; }
lo=1 hi=4096  # the first creation after start-up lies in (lo - 1, hi]
attempt "$hi"
started || { echo "start-up makes more than $hi creations"; exit 1; }
while [ "$lo" -lt "$hi" ]; do
  mid=$(((lo + hi) / 2))
  attempt "$mid"
  if started; then hi=$mid; else lo=$((mid + 1)); fi
done
attempt "$lo"
fail=0
[ "$rc" -eq 3 ] || { echo "creation $lo failing: exit status $rc, expected 3"; fail=1; }
[ "$(wc -l <err.txt)" -eq 1 ] && grep -q "^keyframer: Vulkan error: creating .* failed: VK_ERROR_OUT_OF_DEVICE_MEMORY; saving the keyframes and exiting$" err.txt ||
  { echo "creation $lo failing: stderr was:"; cat err.txt; fail=1; }
grep -q "recovery: saved 2 keyframes to lost.recovery.json" out.txt || { echo "no recovery line"; cat out.txt; fail=1; }
[ "$(grep -c '{"rbts"' lost.recovery.json 2>/dev/null)" = 2 ] || { echo "lost.recovery.json lacks the 2 keyframes"; fail=1; }
[ ! -e lost.json ] || { echo "lost.json was written"; fail=1; }
[ $fail -eq 0 ] && echo "creation $lo (the first after start-up) failed: the 2 keyframes were saved"
exit $fail
