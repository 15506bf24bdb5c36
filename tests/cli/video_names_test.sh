#!/usr/bin/env bash
# --video NAME: ffmpeg is started with an argument vector, never through a shell, so a name is only a name.
#  1. Names with a quote, a space, a $(...) and a ; each make a video of exactly that name (checked by ffprobe),
#     and run nothing: no file PWNED appears.
#  2. A video ffmpeg cannot write (a folder that does not exist): exit status 6 and one line with ffmpeg's own
#     reason.
#  3. ffmpeg failing (a stand-in that says why and exits 1): exit status 6, its line.
#  4. ffmpeg missing from the PATH: exit status 6, one line, nothing rendered.
# usage: video_names_test.sh KEYFRAMER_RENDER ANIMATION
set -uo pipefail
render=$1 anim=$2
rm -rf video-names && mkdir video-names && cd video-names || exit 1
status=0
fail() { echo "FAIL: $*"; status=1; }
frames() { ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 -- "$1"; }

for name in "x'; touch PWNED; echo '.mp4" "it's a \$(touch PWNED) \"video\".mp4" 'a `touch PWNED` b.mp4' \
  '-y.mp4' 'with:colon.mp4'; do
  if ! "$render" "$anim" --out frames --frames 0:6 --size 32x24 --video "$name" >log 2>&1; then
    cat log
    fail "--video '$name' failed"
    continue
  fi
  [ -f "$name" ] || fail "--video '$name' made no file of that name: $(ls)"
  [ "$(frames "./$name")" = 6 ] || fail "--video '$name': ffprobe does not find 6 frames"
  [ -e PWNED ] && fail "--video '$name' ran a command: PWNED exists"
  rm -f -- "$name" PWNED
done

out=$("$render" "$anim" --out frames --frames 0:3 --size 32x24 --video no/such/folder/v.mp4 2>&1)
rc=$?
line=$(grep 'v.mp4' <<<"$out")
[ $rc -eq 6 ] || fail "a folder that does not exist: exit status $rc, expected 6: $out"
grep -q '^keyframer-render: no/such/folder/v.mp4: ffmpeg could not write the video: .*No such file or directory' \
  <<<"$line" || fail "a folder that does not exist: no line with ffmpeg's reason: $out"
[ "$(grep -c 'ffmpeg could not write' <<<"$out")" = 1 ] || fail "expected one line: $out"

mkdir -p fake-bin
printf '#!/bin/sh\ncat >/dev/null\necho "fake-ffmpeg: the encoder caught fire" >&2\nexit 1\n' >fake-bin/ffmpeg
chmod +x fake-bin/ffmpeg
out=$(PATH=$PWD/fake-bin:$PATH "$render" "$anim" --out frames --frames 0:3 --size 32x24 --video v.mp4 2>&1)
rc=$?
[ $rc -eq 6 ] || fail "a failing ffmpeg: exit status $rc, expected 6: $out"
grep -qx 'keyframer-render: v.mp4: ffmpeg could not write the video: fake-ffmpeg: the encoder caught fire' <<<"$out" ||
  fail "a failing ffmpeg: its line is not passed on: $out"

# One that stops reading at once (as ffmpeg does when it cannot open its output): no SIGPIPE, status 6.
printf '#!/bin/sh\necho "fake-ffmpeg: gave up" >&2\nexit 1\n' >fake-bin/ffmpeg
out=$(PATH=$PWD/fake-bin:$PATH "$render" "$anim" --out frames --frames 0:30 --size 256x256 --video v.mp4 2>&1)
rc=$?
[ $rc -eq 6 ] || fail "an ffmpeg that reads nothing: exit status $rc, expected 6: $out"
grep -q 'fake-ffmpeg: gave up' <<<"$out" || fail "an ffmpeg that reads nothing: its line is not passed on: $out"

out=$(PATH=/nonexistent "$render" "$anim" --out missing --frames 0:3 --size 32x24 --video v.mp4 2>&1)
rc=$?
[ $rc -eq 6 ] || fail "no ffmpeg: exit status $rc, expected 6: $out"
grep -qx 'keyframer-render: --video needs ffmpeg on the PATH (Debian package ffmpeg); nothing rendered' <<<"$out" ||
  fail "no ffmpeg: $out"
[ -e missing ] && fail "no ffmpeg: something was rendered"

[ $status -eq 0 ] && echo "names are only names; ffmpeg's failures are status 6 with its reason"
exit $status
