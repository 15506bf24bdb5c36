#!/usr/bin/env bash
# The tools' verdicts, not only their wording: each case below fails when the verdict or the exit status is
# wrong, whatever the message says.
#  1. keyframer-diff: two animations that differ only in a translation (robot2's torso moved 0.5 in x at
#     keyframe 3) differ: exit 1, robot2 past tolerance with a max pos of 0.5; within --tolerance-pos 0.6, 0.
#  2. keyframer-render --verify: a manifest frame the render does not have is a mismatch: exit 1, "1 mismatches".
#  3. keyframer-compare: a file missing from the actual folder fails: exit 1, "1 of 2 images match".
# usage: verdicts_test.sh KEYFRAMER_DIFF KEYFRAMER_RENDER KEYFRAMER_COMPARE WAVE_JSON
set -uo pipefail
kfd=$1 kfr=$2 kfc=$3 wave=$4
rm -rf verdicts && mkdir verdicts && cd verdicts || exit 1
status=0
fail() { echo "FAIL: $*"; status=1; }

python3 - "$wave" moved.json <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
doc["keyframes"][3]["rbts"][doc["nodes"].index("robot2")]["t"][0] += 0.5
json.dump(doc, open(sys.argv[2], "w"))
PY
out=$("$kfd" "$wave" moved.json 2>&1)
rc=$?
[ $rc -eq 1 ] || fail "diff of a moved translation: exit status $rc, expected 1: $out"
grep -Eq '^robot2 +0 +0\.5 +[0-9]+$' <<<"$out" || fail "diff: robot2 not reported past tolerance with max pos 0.5: $out"
out=$("$kfd" "$wave" moved.json --tolerance-pos 0.6 2>&1)
rc=$?
[ $rc -eq 0 ] || fail "diff within --tolerance-pos 0.6: exit status $rc, expected 0: $out"

"$kfr" "$wave" --out frames --frames 0:2 --size 16x16 --manifest m.json >render.log 2>&1 || { cat render.log; fail "render"; }
python3 - m.json extra.json <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
f = dict(m["frames"][0]); f["frame"] = 99999; f["step"] = 99999
m["frames"].append(f)
json.dump(m, open(sys.argv[2], "w"))
PY
out=$("$kfr" "$wave" --verify m.json 2>&1)
rc=$?
[ $rc -eq 0 ] || fail "verify of an untouched manifest: exit status $rc: $out"
out=$("$kfr" "$wave" --verify extra.json 2>&1)
rc=$?
[ $rc -eq 1 ] || fail "verify of a frame the render lacks: exit status $rc, expected 1: $out"
grep -q 'frame 99999: not a frame of this render' <<<"$out" || fail "verify: the missing frame is not named: $out"
grep -q 'verified 3 frames of 1 manifests on .*: 1 mismatches' <<<"$out" || fail "verify: not counted as a mismatch: $out"

mkdir -p expected actual
cp frames/frame_00000.png expected/a.png
cp frames/frame_00000.png actual/a.png
cp frames/frame_00001.png expected/b.png
out=$("$kfc" expected actual 2>&1)
rc=$?
[ $rc -eq 1 ] || fail "compare with a file missing from actual: exit status $rc, expected 1: $out"
grep -q '^1 of 2 images match' <<<"$out" || fail "compare: the missing file counted as a match: $out"
grep -Eq '^(error|fail) .*b\.png \(missing in the actual folder\)' <<<"$out" || fail "compare: b.png not failed: $out"

[ $status -eq 0 ] && echo "diff, verify and compare give the right verdicts and exit statuses"
exit $status
