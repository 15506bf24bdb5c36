#!/usr/bin/env bash
# deep_chain_test.sh KEYFRAMER KEYFRAMER_GLTF KEYFRAMER_RENDER: a scene of your own whose 100,000 nodes each hold the
# next as their only child (one triangle at the root; a 4 MB .gltf written here) opens, draws, mirrors (x), copies
# and pastes the pose (ctrl+c, ctrl+v), keys, plays, writes
# and quits in the editor, exports with keyframer-gltf and renders with keyframer-render, each ending with exit
# status 0: no walk of the scene recurses (the clone, the visitors, the destruction of the chain used to, and
# ended the program with SIGSEGV).
set -u
kf=$1 kfg=$2 kfr=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
python3 - <<'PY'
import base64, json, struct
n = 100000
nodes = [{"name": f"n{i}", "children": [i + 1]} for i in range(n - 1)] + [{"name": f"n{n - 1}"}]
nodes[0]["mesh"] = 0
triangle = base64.b64encode(struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)).decode()
json.dump({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": nodes,
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0],
                          "max": [1, 1, 0]}],
           "bufferViews": [{"buffer": 0, "byteLength": 36}],
           "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64," + triangle}]},
          open("chain.gltf", "w"))
PY
printf 'capture a.png\nkey x\nkey ctrl+c\nkey ctrl+v\nkey n\nkey n\nkey n\nkey n\nkey y\ntick 30\ncapture b.png\nkey y\nkey w\n' >s.kfs
"$kf" --headless --scene chain.gltf --script s.kfs chain.json >editor.log 2>&1 || { echo "editor: exit $?"; tail editor.log; exit 1; }
grep -q "wrote 4 keyframes to chain.json" editor.log || { echo "the keyframes were not written"; cat editor.log; exit 1; }
test -s b.png || { echo "no capture"; exit 1; }
"$kfg" --scene chain.gltf chain.json -o out.gltf >gltf.log 2>&1 || { echo "keyframer-gltf: exit $?"; tail gltf.log; exit 1; }
"$kfr" chain.json --scene chain.gltf --out frames --frames 0:3 --size 64x64 >render.log 2>&1 ||
  { echo "keyframer-render: exit $?"; tail render.log; exit 1; }
echo "the 100,000-deep chain opened, played, was written, exported and rendered"
