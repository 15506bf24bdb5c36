#!/usr/bin/env bash
# generated_rig_test.sh KEYFRAMER_MANNEQUIN KEYFRAMER: the window benchmark's character (tools/bench/window_frame.sh),
# keyframer-mannequin --rig 19 12 9 --textured: Khronos' Cesium Man's size, 19 joints and one skinned mesh of
# 2 x 12 x (9 + 1) = 240 triangles a joint (4,560), its material textured by the mannequin's 8 x 8 checks. Read
# back by node from the file's own JSON (an independent reader), opened by Keyframer, and the same bytes twice.
set -u
kfm=$1 kf=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
"$kfm" rig.glb --rig 19 12 9 --textured >/dev/null || { echo "FAIL: keyframer-mannequin"; exit 1; }
"$kfm" again.glb --rig 19 12 9 --textured >/dev/null && cmp -s rig.glb again.glb || { echo "FAIL: not the same bytes twice"; exit 1; }
node - rig.glb <<'JS' || exit 1
const fs = require('fs');
const glb = fs.readFileSync(process.argv[2]);
const doc = JSON.parse(glb.subarray(20, 20 + glb.readUInt32LE(12)).toString('utf8'));
const prim = doc.meshes[0].primitives[0];
const got = {
  joints: doc.skins[0].joints.length,
  triangles: doc.accessors[prim.indices].count / 3,
  textured: doc.materials[prim.material].pbrMetallicRoughness.baseColorTexture !== undefined && doc.images.length === 1,
  uv: prim.attributes.TEXCOORD_0 !== undefined,
};
const want = { joints: 19, triangles: 4560, textured: true, uv: true };
if (JSON.stringify(got) !== JSON.stringify(want)) { console.log('FAIL:', JSON.stringify(got)); process.exit(1); }
console.log('rig.glb:', JSON.stringify(got));
JS
printf 'capture rig.png\n' >c.kfs
"$kf" --headless --scene rig.glb --script c.kfs new.json >open.log 2>&1 || { echo "FAIL: Keyframer does not open it"; cat open.log; exit 1; }
[ -s rig.png ] || { echo "FAIL: no capture"; exit 1; }
