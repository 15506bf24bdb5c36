#!/usr/bin/env bash
# The per-index entry point of a render farm: part INDEX of COUNT of the animation's playback steps, written
# into the shared folder OUT as frame_NNNNN.png (numbered by step, so parts never collide).
# usage: render-part.sh INDEX COUNT ANIMATION_FILE OUT [keyframer-render options...]
set -euo pipefail
[ $# -ge 4 ] || { echo "usage: render-part.sh INDEX COUNT ANIMATION_FILE OUT [options...]" >&2; exit 2; }
index=$1 count=$2 animation=$3 out=$4
shift 4
render=${KEYFRAMER_RENDER:-keyframer-render}
exec "$render" "$animation" --out "$out" --part "$index/$count" "$@"
