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
exec tools/render_sample.sh build/release out/run "$@"
