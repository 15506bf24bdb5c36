#!/usr/bin/env bash
# mocap_edit_test.sh KEYFRAMER KEYFRAMER_IMPORT SRC: a file keyframer-import wrote from motion capture opens in
# the editor like any other (it names its scene) and K, D and the dope sheet edit it. The shipped walk imported onto
# the mannequin; a script (written here from the file: where the head's keys are) picks the head by its row in the
# dope sheet, steps the playhead to a step where the head has no key and keys it there (K), steps on to one of its
# keys and removes it (D), drags another of its keys 6 steps later in the dope sheet, and writes the file. The head's
# keys are then the import's with those three changes, and every other node's keys are the import's.
set -u
kf=$1 kfi=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
"$kfi" --scene "$src/assets/characters/mannequin.glb" "$src/assets/motion/cmu_walk.bvh" \
  --map "$src/assets/maps/cmu_to_mannequin.json" -o walk.json >import.log 2>&1 || { cat import.log; exit 1; }
cp walk.json imported.json
python3 - imported.json edit.kfs <<'PY' || exit 1
import json, sys
doc = json.load(open(sys.argv[1]))
names = doc["nodes"]
head = names.index("head")
S = doc["steps_per_segment"]
steps, at = [], 0
for k in doc["keyframes"][1:-1]:
    steps.append(at)
    at += k.get("steps", S)
keys = [steps[j] for j, k in enumerate(doc["keyframes"][1:-1]) if k["rbts"][head] is not None]
# K where the head has no key (the first such step after its first key), D at the next head key after that.
add = next(s for s in range(keys[0] + 1, steps[-1]) if s not in keys)
remove = next(s for s in keys if s > add)
# The dope sheet drag: the head's last key but one, 6 steps later (into a step nothing else keys).
moved = [s for s in keys if s > remove][-2]
dest = moved + 6
assert dest not in keys
x0, x1 = 120, 512 - 10
x = lambda s: x0 + (x1 - x0) * s / steps[-1]
y = 10 + 12 * head + 6
lines = ["key i", "key r", f"click left 30 {y}"] + ["key ."] * add + ["key K"] + ["key ."] * (remove - add)
lines += ["key D", f"drag left {round(x(moved))} {y} {round(x(dest))} {y} 4", "key w"]
open(sys.argv[2], "w").write("\n".join(lines) + "\n")
json.dump({"add": add, "remove": remove, "moved": moved, "dest": dest}, open("plan.json", "w"))
print(f"head keys at {keys}: K at {add}, D at {remove}, {moved} dragged to {dest}")
PY
"$kf" --headless --script edit.kfs walk.json >edit.log 2>&1 || { echo "the edit failed"; cat edit.log; exit 1; }
python3 - imported.json walk.json plan.json <<'PY'
import json, sys
def keys(path):
    doc = json.load(open(path))
    S = doc["steps_per_segment"]
    steps, at = [], 0
    for k in doc["keyframes"][1:-1]:
        steps.append(at)
        at += k.get("steps", S)
    return doc, {n: {steps[j] for j, k in enumerate(doc["keyframes"][1:-1]) if k["rbts"][i] is not None}
                 for i, n in enumerate(doc["nodes"])}
a_doc, a = keys(sys.argv[1])
b_doc, b = keys(sys.argv[2])
p = json.load(open(sys.argv[3]))
assert b_doc["scene"] == a_doc["scene"], "the scene it names changed"
want = (a["head"] | {p["add"], p["dest"]}) - {p["remove"], p["moved"]}
assert b["head"] == want, f"head keys {sorted(b['head'])}, expected {sorted(want)}"
for n in a:
    if n != "head":
        assert a[n] == b[n], f"{n}'s keys changed: {sorted(a[n] ^ b[n])}"
print("K, D and the dope sheet edited the imported walk: the head's keys changed as asked, no other node's")
PY
