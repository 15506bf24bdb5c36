#!/usr/bin/env bash
# mocap_import_test.sh KEYFRAMER_IMPORT SRC: motion capture onto the mannequin (docs/manual.md, "Motion capture").
# The shipped walk (assets/motion/cmu_walk.bvh, 265 frames at 120 a second) with the CMU map: its one line of
# counts (frames, steps 0 .. 131, 16 mapped nodes keyed at every step before, the kept keys after, the largest
# differences within the tolerance), checked against the file written (its keys counted, every mapped node keyed
# in the first and the last keyframe, every other node in none, the scene named); --no-reduce keys every step.
# Then bad input: each error one line naming the file (and the line), exit status 1 (2 for a command line), and
# no file written.
set -u
kfi=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
status=0
scene=$src/assets/characters/mannequin.glb
walk=$src/assets/motion/cmu_walk.bvh
map=$src/assets/maps/cmu_to_mannequin.json

"$kfi" --scene "$scene" "$walk" --map "$map" -o walk.json >walk.log 2>&1 || { cat walk.log; exit 1; }
"$kfi" --scene "$scene" "$walk" --map "$map" -o every.json --no-reduce >every.log 2>&1 || { cat every.log; exit 1; }
python3 - walk.log walk.json every.log every.json "$map" <<'PY' || status=1
import json, re, sys
def read(log, path):
    lines = open(log).read().splitlines()
    counts = [l for l in lines if "frames read" in l]
    assert len(counts) == 1, f"{log}: one line of counts, found {lines}"
    m = re.search(r": (\d+) frames read, (\d+) steps, (\d+) keys -> (\d+) kept \((.*?)\), at most (\S+) degrees and "
                  r"(\S+) units off \(tolerance (\S+) degrees, (\S+) units\) -> (\S+)$", counts[0])
    assert m, f"{log}: {counts[0]}"
    doc = json.load(open(path))
    keys = sum(1 for k in doc["keyframes"][1:-1] for r in k["rbts"] if r is not None)
    return m, doc, keys
mapped = set(json.load(open(sys.argv[5])).values())
m, doc, keys = read(sys.argv[1], sys.argv[2])
frames, steps, before, after = (int(m.group(i)) for i in range(1, 5))
assert (frames, steps) == (265, 132), (frames, steps)
assert before == 16 * steps, before
assert keys == after, f"the file holds {keys} keys, the line says {after}"
assert after * 4 < before, f"{after} of {before} kept"
assert float(m.group(6)) <= float(m.group(8)) and float(m.group(7)) <= float(m.group(9)), m.group(0)
assert doc["scene"].endswith("mannequin.glb"), doc["scene"]
names = doc["nodes"]
for k in (doc["keyframes"][1], doc["keyframes"][-2]):
    keyed = {n for n, r in zip(names, k["rbts"]) if r is not None}
    assert keyed == mapped, f"first/last keyframe keys {sorted(keyed)}"
for k in doc["keyframes"]:
    assert all(r is None for n, r in zip(names, k["rbts"]) if n not in mapped), "an unmapped node keyed"
m2, doc2, keys2 = read(sys.argv[3], sys.argv[4])
assert m2.group(5) == "--no-reduce" and int(m2.group(4)) == before == keys2, m2.group(0)
print(f"walk: {frames} frames, {steps} steps, {before} keys -> {after} ({after / before:.3f}); --no-reduce keeps {keys2}")
PY

# Mixamo's names: the walk with its joints named as a Mixamo rig names them (LowerBack, Spine and Spine1 are
# Mixamo's Spine, Spine1 and Spine2; every name prefixed mixamorig:) imports with the Mixamo map to the same file.
sed -E 's/^(\s*(ROOT|JOINT) )Spine1$/\1Spine2/; s/^(\s*(ROOT|JOINT) )Spine$/\1Spine1/; s/^(\s*(ROOT|JOINT) )LowerBack$/\1Spine/;
        s/^(\s*(ROOT|JOINT) )/\1mixamorig:/' "$walk" >mixamo.bvh
grep -q "JOINT mixamorig:Spine2" mixamo.bvh || { echo "FAIL: no Mixamo names"; status=1; }
"$kfi" --scene "$scene" mixamo.bvh --map "$src/assets/maps/mixamo_to_mannequin.json" -o mixamo.json >mixamo.log 2>&1 ||
  { cat mixamo.log; status=1; }
cmp -s mixamo.json walk.json || { echo "FAIL: the Mixamo-named walk imports differently"; status=1; }

# expect RC REGEX ARGS...: one line of output matching REGEX, exit status RC, no out.json.
expect() {
  local rc=$1 regex=$2
  shift 2
  rm -f out.json
  local out got
  out=$("$kfi" "$@" 2>&1)
  got=$?
  if [ "$got" -ne "$rc" ] || ! grep -Eq -- "$regex" <<<"$out" || [ -e out.json ] ||
     { [ "$rc" -eq 1 ] && [ "$(wc -l <<<"$out")" -ne 1 ]; }; then
    echo "FAIL: keyframer-import $* -> $got, expected $rc and one line /$regex/, no out.json:"
    echo "$out"
    status=1
  fi
}
head=$'HIERARCHY\nROOT hips\n{\nOFFSET 0 1 0\n'
printf '%sCHANNELS 3 Xrotation Yrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1 2\n' "$head" >count.bvh
printf '%sCHANNELS 2 Zrotation Zrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1 2\n' "$head" >twice.bvh
printf '%sCHANNELS 1 Xrotaton\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1\n' "$head" >spelled.bvh
printf '%sCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1\n2 3\n' "$head" >numbers.bvh
printf '%sCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\nNaN\n' "$head" >nan.bvh
printf '%sCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 3\nFrame Time: 0.1\n1\n2\n' "$head" >frames.bvh
printf '%sCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0\n1\n' "$head" >time.bvh
printf 'HIERARCHY\nROOT hips\nOFFSET 0 1 0\n' >syntax.bvh
printf '%sCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1\n' "$head" >good.bvh
expect 1 '^keyframer-import: count.bvh:5: CHANNELS of hips says 3 but names 2$' count.bvh -o out.json
expect 1 '^keyframer-import: twice.bvh:5: CHANNELS of hips names Zrotation twice$' twice.bvh -o out.json
expect 1 "^keyframer-import: spelled.bvh:5: CHANNELS of hips: unknown channel 'Xrotaton'" spelled.bvh -o out.json
expect 1 '^keyframer-import: numbers.bvh:11: frame 1 has 2 numbers, CHANNELS name 1$' numbers.bvh -o out.json
expect 1 "^keyframer-import: nan.bvh:10: number 1 'NaN' is not a finite number$" nan.bvh -o out.json
expect 1 '^keyframer-import: frames.bvh:11: Frames says 3 \(line 8\) but 2 frame lines follow$' frames.bvh -o out.json
expect 1 '^keyframer-import: time.bvh:9: Frame Time 0 is not above 0$' time.bvh -o out.json
expect 1 "^keyframer-import: syntax.bvh:3: expected '\{' after ROOT hips, found 'OFFSET'$" syntax.bvh -o out.json
expect 1 '^keyframer-import: missing.bvh: cannot open' missing.bvh -o out.json
# Names: a joint that drives nothing on the scene is no error by itself, but a take that drives nothing is.
printf 'HIERARCHY\nROOT tail\n{\nOFFSET 0 1 0\nCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1\n' >tail.bvh
expect 1 "^keyframer-import: tail.bvh: no joint drives a node of the scene \(joints are matched by name, or --map\); its joints: 'tail'$" --scene "$scene" tail.bvh -o out.json
expect 1 "^keyframer-import: .*cmu_walk.bvh: no joint drives a node .*; its joints: 'Hips', 'LHipJoint', .* and 19 more$" --scene "$scene" "$walk" -o out.json
printf '{"hips": "hips", "hips": "spine"}' >dup_map.json
printf '["hips"]' >list_map.json
printf '{"hips": 3}' >number_map.json
expect 1 "^keyframer-import: dup_map.json: joint 'hips' is mapped twice$" --scene "$scene" good.bvh --map dup_map.json -o out.json
expect 1 '^keyframer-import: list_map.json: a map is a JSON object' --scene "$scene" good.bvh --map list_map.json -o out.json
expect 1 "^keyframer-import: number_map.json: joint 'hips' maps to something that is not a node name$" --scene "$scene" good.bvh --map number_map.json -o out.json
expect 1 '^keyframer-import: nomap.json: cannot open' --scene "$scene" good.bvh --map nomap.json -o out.json
printf 'Kaydara FBX Binary  \0garbage' >bad.fbx
expect 1 '^keyframer-import: bad.fbx: not a readable FBX file' --scene "$scene" bad.fbx -o out.json
# Command lines.
expect 2 '--tolerance 0.5: expected DEG,LEN' --scene "$scene" good.bvh --tolerance 0.5 -o out.json
expect 2 '--tolerance 0,0.001: expected DEG,LEN' --scene "$scene" good.bvh --tolerance 0,0.001 -o out.json
expect 2 '--turn 400: expected degrees from -360 to 360' --scene "$scene" good.bvh --turn 400 -o out.json
expect 2 '--map, --turn and --no-reduce are for motion capture' --scene "$scene" "$scene" --map m.json -o out.json
expect 2 '--animation and --step-tolerance are for glTF' --scene "$scene" good.bvh --animation 0 -o out.json
# The take's line of names that drive nothing (by name: hips drives hips, tail nothing), and a tolerance of its own.
printf '%sCHANNELS 1 Xrotation\nJOINT tail\n{\nOFFSET 0 -1 0\nCHANNELS 1 Zrotation\n}\n}\nMOTION\nFrames: 2\nFrame Time: 0.5\n1 2\n3 4\n' "$head" >names.bvh
rm -f out.json
"$kfi" --scene "$scene" names.bvh -o out.json --tolerance 2,0.01 >names.log 2>&1 || { cat names.log; status=1; }
grep -qx "keyframer-import: names.bvh: joints that drive no node: 'tail'" names.log || { echo "FAIL: no line of unmapped joints"; cat names.log; status=1; }
grep -q ": 2 frames read, 31 steps, 31 keys -> .* (tolerance 2 degrees, 0.01 units) -> out.json$" names.log || { echo "FAIL: counts"; cat names.log; status=1; }
exit $status
