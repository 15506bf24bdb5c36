#!/usr/bin/env bash
# context_faults_test.sh KEYFRAMER KEYFRAMER_RENDER WAVE: the fault hook fails the first three creations in turn
# (KEYFRAMER_FAIL_CREATE_AT=1, 2, 3 with validation on: the instance, the debug messenger, the device) in the
# editor's headless run and in a batch render. Each ends with exit status 3 (a Vulkan failure) and exactly one
# line on stderr naming what could not be made; no validation message (nothing left undestroyed) and, in the
# sanitizer build, no leak report (which would change the exit status).
set -u
kf=$1 kfr=$2 wave=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
printf 'key n\n' >one.kfs
status=0
names=("" "the Vulkan instance" "the debug messenger" "the Vulkan device")
for n in 1 2 3; do
  for program in editor render; do
    if [ $program = editor ]; then
      cmd=("$kf" --headless --script one.kfs)
    else
      cmd=("$kfr" "$wave" --out frames --frames 0:1)
    fi
    KEYFRAMER_VALIDATE=1 KEYFRAMER_FAIL_CREATE_AT=$n "${cmd[@]}" >out.txt 2>err.txt
    rc=$?
    lines=$(wc -l <err.txt)
    if [ "$rc" -ne 3 ] || [ "$lines" -ne 1 ] || ! grep -q "creating ${names[$n]} failed" err.txt ||
      grep -qiE "VUID|validation|not destroyed|LeakSanitizer" err.txt out.txt; then
      echo "FAIL: $program, creation $n: exit status $rc, $lines lines on stderr:"
      cat err.txt
      status=1
    else
      echo "ok: $program, creation $n: $(cat err.txt)"
    fi
  done
done
exit $status
