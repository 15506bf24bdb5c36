#!/usr/bin/env bash
# --video pipes raw RGBA frames into ffmpeg: a stand-in ffmpeg on the PATH counts the bytes it is given.
set -euo pipefail
render=$1 anim=$2
bin=$PWD/fake-bin
mkdir -p "$bin"
cat >"$bin/ffmpeg" <<'FAKE'
#!/usr/bin/env bash
out=${@: -1}
out=${out#file:}
wc -c >"$out"
FAKE
chmod +x "$bin/ffmpeg"
PATH=$bin:$PATH "$render" "$anim" --out video-frames --frames 0:10 --size 64x48 --video fake.mp4 >/dev/null 2>&1
echo "video bytes: $(tr -d ' ' <fake.mp4)"   # 10 frames of 64 x 48 x 4
