#!/usr/bin/env bash
# Every writer under a write limit (ulimit -f) and on a full filesystem (a 64 KiB tmpfs, where the test may mount
# one): one line each, the old file intact, no temporary left; the editor goes on, the tools exit non-zero.
# usage: write_faults_test.sh KEYFRAMER KEYFRAMER_RENDER KEYFRAMER_GLTF WAVE_JSON KEYFRAMER_IMPORT limit|full
# `limit` runs the write-limit half; `full` the full filesystem, and exits 77 (CTest's SKIP_RETURN_CODE: reported
# as skipped, never as passed) where this machine does not let it mount a tmpfs.
set -u
kf=$1 kfr=$2 kfg=$3 wave=$4 kfi=$5 part=${6:-limit}
work=$(mktemp -d "$PWD/write_faults.XXXXXX")
mnt=""
cleanup() {
  [ -n "$mnt" ] && umount "$mnt" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
cd "$work" || exit 1
fail=0
check() {  # check NAME CONDITION...: report a failed expectation
  local name=$1
  shift
  if ! "$@"; then echo "FAIL: $name"; fail=1; fi
}
no_temporaries() { [ -z "$(find "$1" -name '*.tmp.*' -print -quit)" ]; }
one_line_matching() { [ "$(grep -c -- "$2" "$1")" -eq 1 ]; }

# Under `ulimit -f LIMIT` (KiB) in DIR: the editor's w (exit 0, goes on), capture and pose (script errors, exit 1),
# keyframer-render and keyframer-gltf (exit 6).
run_writers() {
  local dir=$1 limit=$2 label=$3
  cp "$wave" "$dir/anim.json"
  cp "$dir/anim.json" old_anim.json
  printf 'key i\ndrag right 100 100 140 120\nkey u\nkey w\nkey v\n' >w.kfs
  (cd "$dir" && ulimit -f "$limit" && "$kf" --headless --script "$work/w.kfs" anim.json) >w.log 2>&1
  check "$label: w exits 0 (got $?)" [ $? -eq 0 ]
  check "$label: w says why in one line" one_line_matching w.log "^w: anim.json: cannot .*; the old file is unchanged$"
  check "$label: the editor goes on after w" grep -q "^view: robot1" w.log
  check "$label: the old animation is intact" cmp -s "$dir/anim.json" old_anim.json
  check "$label: no temporary after w" no_temporaries "$dir"

  printf 'old picture' >"$dir/shot.png"
  printf 'capture shot.png\n' >c.kfs
  (cd "$dir" && ulimit -f "$limit" && "$kf" --headless --script "$work/c.kfs") >c.log 2>&1
  check "$label: capture is a script error (got $?)" [ $? -eq 1 ]
  check "$label: capture says why in one line" one_line_matching c.log "c.kfs:1: shot.png: cannot write PNG: .*; the old file is unchanged$"
  check "$label: the old picture is intact" [ "$(cat "$dir/shot.png")" = "old picture" ]
  check "$label: no temporary after capture" no_temporaries "$dir"

  mkdir -p "$dir/frames"
  (ulimit -f "$limit" && "$kfr" "$wave" --out "$dir/frames" --frames 0:3 --size 512x512) >r.log 2>&1
  check "$label: keyframer-render exits 6 (got $?)" [ $? -eq 6 ]
  check "$label: keyframer-render says why" grep -q "^keyframer-render: .*frame_0000[0-2].png: cannot write PNG: " r.log
  check "$label: no temporary after keyframer-render" no_temporaries "$dir/frames"

  printf 'old model' >"$dir/model.glb"
  (ulimit -f "$limit" && "$kfg" "$wave" -o "$dir/model.glb") >g.log 2>&1
  check "$label: keyframer-gltf exits 6 (got $?)" [ $? -eq 6 ]
  check "$label: keyframer-gltf says why in one line" one_line_matching g.log "^keyframer-gltf: .*model.glb: cannot .*; the old file is unchanged$"
  check "$label: the old model is intact" [ "$(cat "$dir/model.glb")" = "old model" ]
  check "$label: no temporary after keyframer-gltf" no_temporaries "$dir"

  "$kfg" "$wave" -o "$work/wave.glb" >/dev/null 2>&1
  printf 'old import' >"$dir/imported.json"
  (ulimit -f "$limit" && "$kfi" "$work/wave.glb" -o "$dir/imported.json") >i.log 2>&1
  check "$label: keyframer-import exits 6 (got $?)" [ $? -eq 6 ]
  check "$label: keyframer-import says why in one line" one_line_matching i.log "^keyframer-import: .*imported.json: cannot .*; the old file is unchanged$"
  check "$label: the old import is intact" [ "$(cat "$dir/imported.json")" = "old import" ]
  check "$label: no temporary after keyframer-import" no_temporaries "$dir"
}

if [ "$part" = limit ]; then
mkdir -p limit
run_writers "$work/limit" 8 "ulimit -f 8"

# pose: a one-keyframe file is small, so a tighter limit.
printf 'old pose' >limit/p.json
printf 'pose p.json\n' >p.kfs
(cd limit && ulimit -f 1 && "$kf" --headless --script "$work/p.kfs") >p.log 2>&1
check "pose is a script error (got $?)" [ $? -eq 1 ]
check "pose says why in one line" one_line_matching p.log "p.kfs:1: p.json: cannot write: .*; the old file is unchanged$"
check "the old pose is intact" [ "$(cat limit/p.json)" = "old pose" ]
fi

# A full filesystem: a 64 KiB tmpfs with the old files on it, then filled up (skipped where mounting is not
# allowed). The same expectations, with no write limit.
if [ "$part" = full ]; then
mkdir -p full
printf 'key i\ndrag right 100 100 140 120\nkey u\nkey w\nkey v\n' >w.kfs
printf 'capture shot.png\n' >c.kfs
if mount -t tmpfs -o size=64k keyframer-test-full "$work/full" 2>/dev/null; then
  mnt="$work/full"
  dir=$work/full label="full filesystem"
  cp "$wave" "$dir/anim.json"
  printf 'old picture' >"$dir/shot.png"
  printf 'old model' >"$dir/model.glb"
  head -c 1M /dev/zero >"$dir/filler" 2>/dev/null  # stops when the filesystem is full
  (cd "$dir" && "$kf" --headless --script "$work/w.kfs" anim.json) >w.log 2>&1
  check "$label: w exits 0 (got $?)" [ $? -eq 0 ]
  check "$label: w says why in one line" one_line_matching w.log "^w: anim.json: cannot .*; the old file is unchanged$"
  check "$label: the editor goes on after w" grep -q "^view: robot1" w.log
  check "$label: the old animation is intact" cmp -s "$dir/anim.json" "$wave"
  (cd "$dir" && "$kf" --headless --script "$work/c.kfs") >c.log 2>&1
  check "$label: capture is a script error (got $?)" [ $? -eq 1 ]
  check "$label: capture says why in one line" one_line_matching c.log "c.kfs:1: shot.png: cannot .*; the old file is unchanged$"
  check "$label: the old picture is intact" [ "$(cat "$dir/shot.png")" = "old picture" ]
  "$kfg" "$wave" -o "$dir/model.glb" >g.log 2>&1
  check "$label: keyframer-gltf exits 6 (got $?)" [ $? -eq 6 ]
  check "$label: the old model is intact" [ "$(cat "$dir/model.glb")" = "old model" ]
  mkdir -p "$dir/frames" 2>/dev/null
  "$kfr" "$wave" --out "$dir/frames" --frames 0:3 --size 512x512 >r.log 2>&1
  rc=$?
  check "$label: keyframer-render exits non-zero (got $rc)" [ $rc -ne 0 ]
  check "$label: no temporary left" no_temporaries "$dir"
else
  echo "full filesystem: skipped (this machine does not let the test mount a tmpfs)"
  exit 77
fi
fi

[ $fail -eq 0 ] && echo "write faults: every writer said why, kept the old file and left no temporary"
exit $fail
