#!/usr/bin/env bash
# The main job without a display (tools/run.sh calls it after the build): keyframer-render (no arcball, no HUD)
# renders the bundled wave sample's playback into OUT: the frames, a contact sheet and, with ffmpeg on the PATH,
# an mp4; then says where each went. Tested by cli.main_job_headless.
# usage: tools/render_sample.sh BUILD_DIR OUT [keyframer-render options...]
set -euo pipefail
bin=$1 out=$2
shift 2
sample=$(cd "$(dirname "$0")/.." && pwd)/assets/animations/wave.json
rm -rf "$out/frames"
mkdir -p "$out"
out=$(cd "$out" && pwd)
video=()
command -v ffmpeg >/dev/null 2>&1 && video=(--video "$out/wave.mp4")
"$bin/keyframer-render" "$sample" --out "$out/frames" --contact-sheet "$out/contact_sheet.png" \
  "${video[@]}" "$@" 2>"$out/render.log" || { cat "$out/render.log" >&2; exit 1; }
count=$(find "$out/frames" -name 'frame_*.png' | wc -l)
echo "keyframer: no display, so rendered the playback of assets/animations/wave.json headless with keyframer-render:"
echo "  $count frames: $out/frames/ (frame_NNNNN.png, numbered by playback step)"
echo "  contact sheet (12 steps): $out/contact_sheet.png"
if [ ${#video[@]} -gt 0 ]; then
  echo "  video (60 frames a second): $out/wave.mp4"
else
  echo "  no video: ffmpeg is not on the PATH (tools/setup.sh installs Debian's ffmpeg)"
fi
