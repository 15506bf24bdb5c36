#!/usr/bin/env bash
# blender_keys_test.sh KEYFRAMER KEYFRAMER_IMPORT SRC: a Blender action whose bones are keyed at different frames
# (tests/data/blender/make_keyed_bones.py, exported with export_force_sampling=False; the .glb is committed beside
# it) imported onto its own scene: one keyframe per distinct key time (steps 1, 11, 21, 31, 46 and 61, and step 0,
# which no channel keys, keyed whole), each bone keyed only where Blender keyed it (null elsewhere), the nodes
# nothing animates in every keyframe; played by the editor, it matches three.js playing Blender's own file at
# steps between and on the keys, node by node.
set -u
kf=$1 kfi=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
cp "$src/tests/data/blender/keyed_bones.glb" .
"$kfi" --scene keyed_bones.glb keyed_bones.glb -o keyed.json >import.log 2>&1 || { cat import.log; exit 1; }
python3 - keyed.json <<'PY' || exit 1
import json, sys
doc = json.load(open(sys.argv[1]))
names = doc["nodes"]
rows = [{n for n, r in zip(names, k["rbts"]) if r is not None} for k in doc["keyframes"]]
everywhere = {"sky", "ground", "rig", "box"}
bones = {"upper", "lower", "hand"}
# Keyframes -1, then steps 0, 1, 11, 21, 31, 46, 61, then n: the bones Blender keyed at each.
want = [bones, bones, {"upper", "lower"}, {"lower"}, {"hand"}, {"upper"}, {"lower"}, {"upper", "hand"},
        {"upper", "hand"}]
got = [r - everywhere for r in rows]
assert all(everywhere <= r for r in rows), "a node nothing animates lacks a key"
assert got == want, f"keys per keyframe {got}, expected {want}"
print("keyed.json: each bone keyed where Blender keyed it, null elsewhere")
PY
. "$src/tests/cli/play_steps.sh"
play_steps 0 1 6 11 16 21 26 31 38 46 53 60  # not 61, the clip's end, where three.js loops to 0
"$kf" --headless --script play.kfs keyed.json >play.log 2>&1 || { echo "playing failed"; cat play.log; exit 1; }
node "$src/tools/gltf/three_play.mjs" keyed_bones.glb "${checks[@]}"
