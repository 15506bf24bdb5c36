#!/usr/bin/env bash
# threejs_bezier_test.sh KEYFRAMER KEYFRAMER_GLTF SRC: a Bezier ease baked into glTF plays in three.js as the
# editor plays it. The wave sample gets a curve on the segment after keyframe 3 (list index 2, steps 120 .. 239)
# by dragging its first handle in the curve panel ([0.2, 1.4, 2/3, 2/3]: it overshoots), and is written; the
# editor plays it and writes its pose at steps in that segment and on both sides; keyframer-gltf exports it; and
# three.js (tools/gltf/three_play.mjs) plays the export and finds every RBT node within 1e-4 of those poses.
set -u
kf=$1 kfg=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
cp "$src/assets/animations/wave.json" bezier.json
printf 'key i\nkey >\nkey >\nkey g\ndrag left 395 143 374 58\nkey w\n' >make.kfs
"$kf" --headless --script make.kfs bezier.json >make.log 2>&1 || { echo "making the curve failed"; cat make.log; exit 1; }
grep -q '"ease": \[0.2, 1.4' bezier.json || { echo "no Bezier ease was written"; cat make.log; exit 1; }
. "$src/tests/cli/play_steps.sh"
play_steps 60 125 140 160 180 200 239 260 400
"$kf" --headless --script play.kfs bezier.json >play.log 2>&1 || { echo "playing failed"; cat play.log; exit 1; }
"$kfg" bezier.json -o bezier.glb >gltf.log 2>&1 || { echo "the export failed"; cat gltf.log; exit 1; }
node "$src/tools/gltf/three_play.mjs" bezier.glb "${checks[@]}"
