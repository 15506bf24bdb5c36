#!/usr/bin/env bash
# fbx_import_test.sh KEYFRAMER_IMPORT KEYFRAMER_DIFF SRC: one Blender action written both as FBX and as glTF
# (tests/data/blender/make_mocap_rig.py; the files are committed beside it). The FBX, read through assimp and
# retargeted onto the glTF file's own scene with --no-reduce, plays as the glTF file's animation imported as glTF
# does: every node within 1e-4 (radians, 0.0057 degrees; and scene units) at every step, keyframer-diff says. The
# FBX's unit is said; reduced, the FBX keeps fewer keys and stays within its stated tolerance of the glTF.
set -u
kfi=$1 kfd=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
cp "$src/tests/data/blender/rig.fbx" "$src/tests/data/blender/rig.glb" .
status=0
"$kfi" --scene rig.glb rig.glb -o gltf.json >gltf.log 2>&1 || { cat gltf.log; exit 1; }
"$kfi" --scene rig.glb rig.fbx --no-reduce -o fbx.json >fbx.log 2>&1 || { cat fbx.log; exit 1; }
grep -q "^keyframer-import: rig.fbx: units: one file unit is 1 cm" fbx.log || { echo "FAIL: no unit line"; cat fbx.log; status=1; }
grep -q ": 40 frames read, 79 steps, 790 keys -> 790 kept (--no-reduce)" fbx.log || { echo "FAIL: counts"; cat fbx.log; status=1; }
# Every FBX node is a joint of the rig's, by its own name: no assimp helper node ($AssimpFbx$) drives nothing.
! grep -q "drive no node\|AssimpFbx" fbx.log || { echo "FAIL: helper nodes"; cat fbx.log; status=1; }
"$kfd" gltf.json fbx.json --scene rig.glb --tolerance-deg 0.0057 --tolerance-pos 1e-4 >diff.log 2>&1 ||
  { echo "FAIL: the FBX import differs from the glTF import"; grep -v '^key ' diff.log; status=1; }
grep -q "within tolerance: 0 of 12 nodes" diff.log || { echo "FAIL: diff"; grep -v '^key ' diff.log; status=1; }
"$kfi" --scene rig.glb rig.fbx -o reduced.json >reduced.log 2>&1 || { cat reduced.log; exit 1; }
kept=$(sed -n 's/.*790 keys -> \([0-9]*\) kept (reduced).*/\1/p' reduced.log)
[ -n "$kept" ] && [ "$kept" -lt 395 ] || { echo "FAIL: reduced keeps $kept of 790"; cat reduced.log; status=1; }
"$kfd" gltf.json reduced.json --scene rig.glb --tolerance-deg 0.5001 --tolerance-pos 1e-3 >rdiff.log 2>&1 ||
  { echo "FAIL: the reduced FBX import is beyond its tolerance"; grep -v '^key ' rdiff.log; status=1; }
[ $status -eq 0 ] && echo "rig.fbx: equal to rig.glb's own animation within 1e-4; reduced to $kept of 790 keys"
exit $status
