#!/usr/bin/env bash
# threejs_keys_test.sh KEYFRAMER KEYFRAMER_GLTF KEYFRAMER_DIFF SRC: keys of one node at a time, exported, play in
# three.js as in the editor (docs/manual.md, "Keys of one node at a time"). On the mannequin's walk (S = 40: shown
# keyframes at steps 0, 40, .., 160) a script keys the left forearm alone at step 30 (turned by a drag) and the
# right shin alone at step 45, both with K and picked by a click on their names in the dope sheet, then drags the
# forearm's key 6 steps later in the dope sheet (x 192 -> 206, row 8) and writes the file. The file has nulls
# exactly there (and nowhere else); the editor plays it and writes its pose at steps around the new keys;
# keyframer-gltf exports it (validator-clean); three.js (tools/gltf/three_play.mjs) plays the export and finds
# every node within 1e-4 of those poses; keyframer-diff finds the JSON -> glTF -> JSON round trip equal at every
# step, with every key where it was.
set -u
kf=$1 kfg=$2 kfd=$3 src=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/animations" "$work/characters"
cp "$src/assets/characters/mannequin.glb" "$work/characters/"
cp "$src/assets/animations/mannequin_walk.json" "$work/animations/keys.json"
cd "$work/animations" || exit 1
{
  printf 'key i\nkey r\nclick left 30 112\n'
  for _ in $(seq 30); do printf 'key .\n'; done
  printf 'drag left 220 330 300 330 8\nkey K\nclick left 30 220\n'
  for _ in $(seq 15); do printf 'key .\n'; done
  printf 'drag left 250 300 250 360 8\nkey K\ndrag left 192 112 206 112 4\nkey w\n'
} >make.kfs
"$kf" --headless --validate --script make.kfs keys.json >make.log 2>&1 || { echo "making the keys failed"; cat make.log; exit 1; }
for line in "K: keyed forearm.L in a new keyframe" "at step 30" "K: keyed shin.R in a new keyframe" "at step 45" \
  "moved forearm.L's key from step 30 to 36"; do
  grep -qF -- "$line" make.log || { echo "no line '$line'"; cat make.log; exit 1; }
done
python3 - keys.json <<'PY' || exit 1
import json, sys
doc = json.load(open(sys.argv[1]))
names = doc["nodes"]
gaps = [[names[i] for i, r in enumerate(k["rbts"]) if r is None] for k in doc["keyframes"]]
others = lambda keep: sorted(n for n in names if n != keep)
# In step order: the forearm alone at 36, a whole keyframe at 40, the shin alone at 45.
with_gaps = [(i, g) for i, g in enumerate(gaps) if g]
assert [sorted(g) for _, g in with_gaps] == [others("forearm.L"), others("shin.R")], with_gaps
print("keys.json: the forearm alone in keyframe", with_gaps[0][0], "and the shin alone in keyframe", with_gaps[1][0])
PY
. "$src/tests/cli/play_steps.sh"
play_steps 20 33 36 38 44 45 47 60 100
"$kf" --headless --script play.kfs keys.json >play.log 2>&1 || { echo "playing failed"; cat play.log; exit 1; }
"$kfg" keys.json -o keys.glb >gltf.log 2>&1 || { echo "the export failed"; cat gltf.log; exit 1; }
node "$src/tools/gltf/validate.cjs" keys.glb || exit 1
node "$src/tools/gltf/three_play.mjs" keys.glb "${checks[@]}" || exit 1
# Played alike at every step; keyed alike but for the nodes the scene's file cannot key (Keyframer's sky and
# ground, the skinned mesh's own node), which an import keys in every keyframe.
"$kfd" --scene ../characters/mannequin.glb keys.json keys.glb >diff.log || { cat diff.log; exit 1; }
if grep '^key ' diff.log | grep -vE '^key (sky|ground|body) at step (36|45): only in B$'; then
  echo "keys lost or gained in the round trip"
  exit 1
fi
echo "JSON -> glTF -> JSON: every key where it was"
