#!/usr/bin/env bash
# --video when something fails part way (docs/tools.md, "Video"): a stand-in ffmpeg on the PATH that writes the
# start of a video at once and then reads its input. (1) The render fails part way (PNGs under a write limit):
# keyframer-render exits 6 in one line, ffmpeg is ended and reaped (its pid is gone), and the partial video is
# removed, and ffmpeg held no descriptor of ours but its stdin, stdout and stderr. (2) ffmpeg itself fails: one line naming the video, exit 6 (an output not written), no partial video.
set -u
render=$1 anim=$2
work=$(mktemp -d "$PWD/video_partial.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
mkdir bin
cat >bin/ffmpeg <<'FAKE'
#!/usr/bin/env bash
out=${@: -1}
out=${out#file:}
echo $$ >ffmpeg.pid
ls /proc/$$/fd >ffmpeg.fds  # no pipeline: its pipes would be this shell's while ls runs
echo "the start of a video" >"$out"
if [ -n "${FAKE_FFMPEG_FAILS:-}" ]; then echo "fake ffmpeg: cannot encode" >&2; exit 1; fi
cat >/dev/null
FAKE
chmod +x bin/ffmpeg
status=0
# (allowed.txt: what keyframer-render inherits from this script, listed by a child started just as it is.)
out=$( (ulimit -f 4; bash -c 'ls /proc/$$/fd' >allowed.txt;
        PATH=$PWD/bin:$PATH "$render" "$anim" --out frames --frames 0:100 --size 256x256 --video part.mp4) 2>&1)
rc=$?
[ "$rc" -eq 6 ] || { echo "FAIL: exit $rc, expected 6: $out"; status=1; }
grep -q "cannot write PNG" <<<"$out" || { echo "FAIL: no line about the PNG: $out"; status=1; }
[ ! -e part.mp4 ] || { echo "FAIL: the partial video is left"; status=1; }
# Close-on-exec everywhere: ffmpeg holds its stdin, stdout and stderr and nothing else of ours (bash's own 255 aside).
allowed=" $(sort -n allowed.txt | tr '\n' ' ')255 "  # 255: the stand-in's own script
for fd in $(cat ffmpeg.fds 2>/dev/null); do
  case "$allowed" in *" $fd "*) ;; *) echo "FAIL: ffmpeg inherited descriptor $fd"; status=1 ;; esac
done
[ -s ffmpeg.fds ] || { echo "FAIL: no descriptor list"; status=1; }
pid=$(cat ffmpeg.pid 2>/dev/null)
[ -n "$pid" ] || { echo "FAIL: ffmpeg never started"; status=1; }
[ -n "$pid" ] && kill -0 "$pid" 2>/dev/null && { echo "FAIL: ffmpeg ($pid) still runs"; kill "$pid"; status=1; }
out=$(FAKE_FFMPEG_FAILS=1 PATH=$PWD/bin:$PATH "$render" "$anim" --out frames2 --frames 0:5 --size 64x48 --video bad.mp4 2>&1)
rc=$?
[ "$rc" -eq 6 ] || { echo "FAIL: exit $rc, expected 6: $out"; status=1; }
grep -q "^keyframer-render: bad.mp4: ffmpeg could not write the video: fake ffmpeg: cannot encode$" <<<"$out" ||
  { echo "FAIL: no line naming the video: $out"; status=1; }
[ ! -e bad.mp4 ] || { echo "FAIL: the video ffmpeg could not finish is left"; status=1; }
[ $status -eq 0 ] && echo "a failed render ends ffmpeg and leaves no partial video; a failed ffmpeg neither"
exit $status
