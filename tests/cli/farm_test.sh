#!/usr/bin/env bash
# The farm's range arithmetic: every index of render-part.sh run as its own process (GNU parallel), the union
# of their frames compared byte for byte with one whole run; then the same proof without the images: the parts'
# frame manifests together list the whole run's frames and hashes, `keyframer-render --verify` re-renders the
# parts' frames and finds them equal, and finds a manifest whose hash was changed wrong (exit 1, the frame named).
set -euo pipefail
render=$1 src=$2 parts=${3:-5}
work=$PWD/farm
rm -rf "$work" && mkdir -p "$work/whole" "$work/parts"
anim=$src/tests/data/square_path.json
"$render" "$anim" --out "$work/whole" --size 96x64 --steps-per-segment 7 --manifest "$work/whole.json" >/dev/null 2>&1
export KEYFRAMER_RENDER=$render KEYFRAMER_MANIFEST_DIR=$work/manifests
seq 0 $((parts - 1)) | parallel --will-cite --halt now,fail=1 \
  "$src/tools/farm/render-part.sh {} $parts $anim $work/parts --size 96x64 --steps-per-segment 7 >/dev/null 2>&1"
whole=$(ls "$work/whole" | wc -l)
[ "$whole" -eq 29 ] || { echo "whole run wrote $whole frames, expected 29 (steps 0..28)"; exit 1; }
diff -r "$work/whole" "$work/parts" || exit 1
echo "the $parts parts equal the whole run, byte for byte ($whole frames)"

# One frame a line in a manifest: the parts' lines, sorted, are the whole run's.
frames() { grep -h '^{"frame"' "$@" | sed 's/,$//' | sort; }
[ "$(ls "$work/manifests" | wc -l)" -eq "$parts" ] || { echo "expected $parts part manifests"; exit 1; }
diff <(frames "$work/whole.json") <(frames "$work"/manifests/*.json) || { echo "the manifests differ"; exit 1; }
echo "the parts' manifests list the whole run's $whole frames and hashes"
out=$("$render" --verify "$work"/manifests/*.json 2>&1) || { echo "$out"; echo "--verify failed"; exit 1; }
grep -q "verified $whole frames of $parts manifests on .*: 0 mismatches" <<<"$out" || { echo "$out"; exit 1; }
# A manifest with one pixel hash changed: --verify names that frame and exits 1.
sed '/^{"frame":3,/s/"pixels_sha256":"./"pixels_sha256":"x/' "$work/whole.json" >"$work/tampered.json"
set +e
out=$("$render" --verify "$work/tampered.json" 2>&1)
rc=$?
set -e
[ "$rc" -eq 1 ] || { echo "$out"; echo "--verify of a wrong manifest exited $rc, expected 1"; exit 1; }
grep -q 'tampered.json: frame 3 (step 3): pixels differ' <<<"$out" || { echo "$out"; exit 1; }
grep -q ': 1 mismatches$' <<<"$out" || { echo "$out"; exit 1; }
echo "--verify re-rendered the parts' frames (all equal) and found the changed hash"
