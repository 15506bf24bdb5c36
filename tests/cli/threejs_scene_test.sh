#!/usr/bin/env bash
# threejs_scene_test.sh KEYFRAMER KEYFRAMER_GLTF KEYFRAMER_IMPORT KEYFRAMER_DIFF SRC SCENE MAKE.kfs: a scene of your
# own out and back. SCENE (the mannequin; a skinned tube three.js's GLTFExporter wrote) is posed and keyed in the
# editor by MAKE.kfs (picks and drags, five keyframes, a segment eased), written (the file names its scene),
# exported by keyframer-gltf (the scene's file with the keyframes as one more animation, named after the file),
# checked by the Khronos validator, played by three.js (tools/gltf/three_play.mjs: its own loader and mixer)
# against the editor's own playback node by node, and imported back with keyframer-import --scene to the same
# playback (keyframer-diff).
set -u
kf=$1 kfg=$2 kfi=$3 kfd=$4 src=$5 scene=$6 make=$7
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
name=$(basename "$scene")
cp "$scene" "$name"
cp "$make" make.kfs
"$kf" --headless --script make.kfs --scene "$name" pose.json >make.log 2>&1 || { echo "making the poses failed"; cat make.log; exit 1; }
grep -q "\"scene\": \"$name\"" pose.json || { echo "the file does not name its scene"; head -4 pose.json; exit 1; }
. "$src/tests/cli/play_steps.sh"
play_steps 10 60 119 150 200 230 239
# Without --scene: the file names it.
"$kf" --headless --script play.kfs pose.json >play.log 2>&1 || { echo "playing failed"; cat play.log; exit 1; }
"$kfg" pose.json -o walk.glb >gltf.log 2>&1 || { echo "the export failed"; cat gltf.log; exit 1; }
validated=0
if [ -n "${KEYFRAMER_NPM:-}" ] && [ -d "$KEYFRAMER_NPM/node_modules/gltf-validator" ]; then
  node "$src/tools/gltf/validate.cjs" walk.glb | tee validate.log
  grep -q '0 errors' validate.log || { echo "the export is not validator-clean"; exit 1; }
  validated=1
fi
node "$src/tools/gltf/three_play.mjs" walk.glb --clip pose "${checks[@]}" || exit 1
"$kfi" --scene "$name" walk.glb --animation pose -o back.json >import.log 2>&1 || { echo "the import failed"; cat import.log; exit 1; }
grep -q "\"scene\": \"$name\"" back.json || { echo "the import does not name its scene"; exit 1; }
"$kfd" pose.json back.json --tolerance-deg 0.001 --tolerance-pos 1e-5 >diff.log || { echo "the import plays otherwise"; cat diff.log; exit 1; }
tail -1 diff.log
# Without the validator the rest ran, but the test did not: a skip (77), not a pass.
[ "$validated" -eq 1 ] || { echo "skipped: the Khronos glTF-Validator is not in ${KEYFRAMER_NPM:-KEYFRAMER_NPM (unset)}; run tools/setup.sh"; exit 77; }
