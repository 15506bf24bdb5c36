#!/usr/bin/env bash
# The main job. Sets up and builds, then: with a display, the editor in a window on the bundled wave sample;
# without one, a headless render of that sample's playback to out/run/ (frames, a contact sheet, an mp4), saying
# where each went.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh >/dev/null
. tools/env.sh
sample=assets/animations/wave.json
if [ -n "${DISPLAY:-}" ] && [ "${KEYFRAMER_HEADLESS:-0}" != 1 ] && build/release/keyframer --has-window >/dev/null 2>&1; then
  exec build/release/keyframer --load "$sample" "$@"
fi
# No display: keyframer-render (no arcball, no HUD) renders the sample's playback, a contact sheet and an mp4.
out=out/run
rm -rf "$out/frames"
mkdir -p "$out"
video=()
command -v ffmpeg >/dev/null 2>&1 && video=(--video "$out/wave.mp4")
build/release/keyframer-render "$sample" --out "$out/frames" --contact-sheet "$out/contact_sheet.png" \
  "${video[@]}" "$@" 2>"$out/render.log" || { cat "$out/render.log" >&2; exit 1; }
count=$(find "$out/frames" -name 'frame_*.png' | wc -l)
echo "keyframer: no display, so rendered the playback of $sample headless with keyframer-render:"
echo "  $count frames: $PWD/$out/frames/ (frame_NNNNN.png, numbered by playback step)"
echo "  contact sheet (12 steps): $PWD/$out/contact_sheet.png"
if [ ${#video[@]} -gt 0 ]; then
  echo "  video (60 frames a second): $PWD/$out/wave.mp4"
else
  echo "  no video: ffmpeg is not on the PATH (tools/setup.sh installs Debian's ffmpeg)"
fi
