#!/usr/bin/env bash
# --video with Debian's real ffmpeg: 30 steps of the wave at 64 x 48 (and at an odd size, which H.264's 4:2:0
# cannot hold: the video is padded to even sides), checked with ffprobe: frame count, size and duration (30 frames at
# 60 a second: 0.5 s).
# usage: ffmpeg_video_test.sh KEYFRAMER_RENDER ANIMATION
set -euo pipefail
render=$1 anim=$2
rm -rf ffmpeg-test && mkdir ffmpeg-test && cd ffmpeg-test
fail() { echo "FAIL: $*"; exit 1; }
probe() {  # frames width height duration of the first video stream
  ffprobe -v error -count_frames -select_streams v:0 \
    -show_entries stream=nb_read_frames,width,height:format=duration -of default=noprint_wrappers=1 "$1"
}
"$render" "$anim" --out frames --frames 100:130 --size 64x48 --video wave.mp4 >render.log 2>&1 ||
  { cat render.log; fail "keyframer-render --video failed"; }
info=$(probe wave.mp4)
echo "$info"
grep -qx 'nb_read_frames=30' <<<"$info" || fail "expected 30 frames"
grep -qx 'width=64' <<<"$info" || fail "expected width 64"
grep -qx 'height=48' <<<"$info" || fail "expected height 48"
duration=$(sed -n 's/^duration=//p' <<<"$info")
awk -v d="$duration" 'BEGIN { exit !(d > 0.49 && d < 0.51) }' || fail "duration $duration, expected 0.5 s"
"$render" "$anim" --out odd --frames 0:12 --size 65x49 --video odd.mp4 >render.log 2>&1 ||
  { cat render.log; fail "an odd size failed"; }
info=$(probe odd.mp4)
grep -qx 'nb_read_frames=12' <<<"$info" || fail "odd size: expected 12 frames: $info"
grep -qx 'width=66' <<<"$info" || fail "odd size: expected width 66 (padded): $info"
grep -qx 'height=50' <<<"$info" || fail "odd size: expected height 50 (padded): $info"
echo "ffprobe agrees: 30 frames, 64x48, ${duration} s; 65x49 padded to 66x50"
