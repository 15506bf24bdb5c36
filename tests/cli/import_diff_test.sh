#!/usr/bin/env bash
# keyframer-import's bad input (one line, exit 1, nothing written) and keyframer-diff on a slightly different
# animation: the wave through glTF and back differs from the original by float rounding only, so it is within
# the default tolerance (exit 0) and past a zero one (exit 1).
# usage: import_diff_test.sh KEYFRAMER_IMPORT KEYFRAMER_DIFF KEYFRAMER_GLTF WAVE_JSON
set -u
kfi=$1 kfd=$2 kfg=$3 wave=$4
work=$PWD/import-diff
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
check() { local name=$1; shift; if ! "$@"; then echo "FAIL: $name"; fail=1; fi; }
refused() {  # refused NAME WORDS IN: exit 1, one line with WORDS, no output file
  local name=$1 words=$2 in=$3
  "$kfi" "$in" -o out.json >log 2>&1
  local rc=$?
  check "$name: exit 1 (got $rc)" [ $rc -eq 1 ]
  check "$name: one line" [ "$(wc -l <log)" -eq 1 ]
  check "$name: saying '$words'" grep -q -- "$words" log
  check "$name: nothing written" [ ! -e out.json ]
  [ $fail -eq 0 ] || { echo "--- $name:"; cat log; }
}
refused "a keyframer file" "not a glTF file" "$wave"
printf '{"asset": {"version": "2.0"}, "nodes": [' >broken.gltf
refused "broken JSON" "broken.gltf: not a readable glTF file" broken.gltf
printf 'glTF\002\000\000\000' >short.glb
refused "a cut GLB" "short.glb: not a readable glTF binary" short.glb
printf '{"asset": {"version": "2.0"}}' >empty.gltf
refused "no animations" "empty.gltf: no animations in the file" empty.gltf
refused "a missing file" "missing.gltf: cannot open" missing.gltf

"$kfg" "$wave" -o wave.glb >/dev/null 2>&1
"$kfi" wave.glb -o back.json >import.log 2>&1
check "import of an export: exit 0" [ $? -eq 0 ]
check "import says what it read" grep -q "animation 0 'playback': 7 keyframes over 720 steps (LINEAR on whole steps" import.log
"$kfd" "$wave" back.json >diff.log
check "slightly different, default tolerance: exit 0 (got $?)" [ $? -eq 0 ]
"$kfd" "$wave" back.json --tolerance-deg 0 --tolerance-pos 0 >diff0.log
check "slightly different, zero tolerance: exit 1 (got $?)" [ $? -eq 1 ]
check "the table says past tolerance" grep -q "^past tolerance: " diff0.log
"$kfd" "$wave" back.json --keys >keys.log
check "--keys: exit 0 (got $?)" [ $? -eq 0 ]
check "--keys compares 7 keyframes" grep -q "over 7 keyframes" keys.log
"$kfd" "$wave" back.json --tolerance-deg x >bad.log 2>&1
check "a bad tolerance: exit 2 (got $?)" [ $? -eq 2 ]
[ $fail -eq 0 ] && echo "keyframer-import refused every bad file in one line; keyframer-diff judged the round trip"
exit $fail
