#!/usr/bin/env bash
# zup_root_test.sh KEYFRAMER KEYFRAMER_IMPORT SRC: a character laid out as Khronos' Cesium Man is (every Z-up
# export): its root node holds a `matrix`, a quarter turn about x, that no channel animates, above a skinned rig
# whose joints its own animation moves. Here that is Blender's rig (tests/data/blender/rig.glb, its action "dance")
# put under such a root, written by node below. Its own animation, imported onto it (keyframer-import --scene F F)
# and played by Keyframer, stands as three.js plays the file (tools/gltf/three_play.mjs: every node, the root
# included, within 1e-4): an import that gave the root the identity laid the figure on its back.
set -u
kf=$1 kfi=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
node - "$src/tests/data/blender/rig.glb" zup.glb <<'JS' || { echo "writing zup.glb failed"; exit 1; }
const fs = require('fs');
const [input, output] = process.argv.slice(2);
const glb = fs.readFileSync(input);
const jsonLength = glb.readUInt32LE(12);
const doc = JSON.parse(glb.subarray(20, 20 + jsonLength).toString('utf8'));
const bin = glb.subarray(20 + jsonLength);  // the BIN chunk, header and all
const scene = doc.scenes[doc.scene || 0];
doc.nodes.push({ name: 'Z_UP', matrix: [1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1], children: scene.nodes });
scene.nodes = [doc.nodes.length - 1];
let text = Buffer.from(JSON.stringify(doc), 'utf8');
text = Buffer.concat([text, Buffer.alloc((4 - (text.length % 4)) % 4, 0x20)]);
const header = Buffer.alloc(20);
header.write('glTF', 0);
header.writeUInt32LE(2, 4);
header.writeUInt32LE(12 + 8 + text.length + bin.length, 8);
header.writeUInt32LE(text.length, 12);
header.write('JSON', 16);
fs.writeFileSync(output, Buffer.concat([header, text, bin]));
JS
"$kfi" --scene zup.glb zup.glb -o zup.json >import.log 2>&1 || { echo "the import failed"; cat import.log; exit 1; }
. "$src/tests/cli/play_steps.sh"
play_steps 0 13 40 77
"$kf" --headless --script play.kfs zup.json >play.log 2>&1 || { echo "playing failed"; cat play.log; exit 1; }
grep -q '"Z_UP"' p13.json || { echo "the pose has no Z_UP node"; exit 1; }
node "$src/tools/gltf/three_play.mjs" zup.glb --clip dance "${checks[@]}"
