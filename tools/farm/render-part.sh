#!/usr/bin/env bash
# The per-index entry point of a render farm: part INDEX of COUNT of the animation's playback steps, written
# into the shared folder OUT as frame_NNNNN.png (numbered by step, so parts never collide). With
# KEYFRAMER_MANIFEST_DIR set, the part also writes its frame manifest there as part-INDEX-of-COUNT.json (check the
# parts later with keyframer-render --verify, or compare them with a whole run's manifest).
# usage: render-part.sh INDEX COUNT ANIMATION_FILE OUT [keyframer-render options...]
set -euo pipefail
[ $# -ge 4 ] || { echo "usage: render-part.sh INDEX COUNT ANIMATION_FILE OUT [options...]" >&2; exit 2; }
index=$1 count=$2 animation=$3 out=$4
shift 4
render=${KEYFRAMER_RENDER:-keyframer-render}
manifest=()
if [ -n "${KEYFRAMER_MANIFEST_DIR:-}" ]; then
  mkdir -p "$KEYFRAMER_MANIFEST_DIR"
  manifest=(--manifest "$KEYFRAMER_MANIFEST_DIR/part-$index-of-$count.json")
fi
exec "$render" "$animation" --out "$out" --part "$index/$count" "${manifest[@]}" "$@"
