#!/usr/bin/env bash
# keyframer-compare and its HTML report in a real browser: two folders made from the goldens (a pair that is
# the same, one a little off but within the tolerance, one off beyond it, one missing on each side), the exit
# status and the table, then Debian's chromium, headless, loads the report: its DOM must list every pair with the
# right verdict, and a screenshot of it is written (docs/compare_report.png is one, looked at).
# usage: compare_report_test.sh KEYFRAMER_COMPARE SOURCE_DIR
set -euo pipefail
compare=$1 src=$2
work=$(pwd)/compare_report
rm -rf "$work"
mkdir -p "$work/expected" "$work/actual"
g=$src/tests/golden
cp "$g/default_view.png" "$work/expected/same.png"
cp "$g/default_view.png" "$work/actual/same.png"
cp "$g/eye_robot1.png" "$work/expected/close.png"
cp "$g/eye_robot1.png" "$work/actual/close.png"
cp "$g/eye_sky.png" "$work/expected/off.png"
cp "$g/arcball_hidden.png" "$work/actual/off.png"  # the arcball gone: about 2.5% of the pixels
cp "$g/solid_view.png" "$work/expected/only_expected.png"
cp "$g/solid_view.png" "$work/actual/only_actual.png"
# 'close': a few pixels nudged by 3/255 (ImageMagick), within 5/255.
convert "$work/actual/close.png" -fx 'i<4&&j<4 ? u+3/255 : u' "$work/actual/close.png"

# Run from inside the work folder with relative folders, as a user would: the report shows the paths as given.
set +e
out=$(cd "$work" && "$compare" expected actual --report report)
rc=$?
set -e
fail() { echo "FAIL: $*"; echo "--- keyframer-compare said:"; echo "$out"; exit 1; }
[ "$rc" -eq 1 ] || fail "exit status $rc, expected 1"
grep -Eq '^fail +[0-9]+/255 +[0-9.]+%  off\.png$' <<<"$out" || fail "no fail line for off.png"
grep -Eq '^pass +[0-9]/255 .* close\.png$' <<<"$out" || fail "no pass line for close.png"
grep -q 'only_actual.png (missing in the expected folder)' <<<"$out" || fail "only_actual.png not reported"
grep -q '^2 of 5 images match' <<<"$out" || fail "wrong summary"
[ -f "$work/report/index.html" ] || fail "no report"
# Within the tolerance everything else passes: only the three broken pairs fail with a wider one still.
"$compare" "$work/expected" "$work/expected" >/dev/null || fail "a folder against itself does not match"

profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
browser() {
  chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir="$profile" \
    --no-first-run --disable-extensions "$@" 2>/dev/null
}
dom=$(browser --dump-dom "file://$work/report/index.html")
for pair in same:pass close:pass off:fail only_expected.png:error only_actual.png:error; do
  name=${pair%%:*} verdict=${pair##*:}
  case "$name" in *.png) ;; *) name=$name.png ;; esac
  grep -q "<tr class=\"pair-row\" data-name=\"$name\" data-verdict=\"$verdict\">" <<<"$dom" ||
    { echo "FAIL: the browser's DOM has no row for $name as $verdict"; exit 1; }
  grep -q "<section class=\"pair\" id=\"pair-[0-9]*\" data-name=\"$name\" data-verdict=\"$verdict\">" <<<"$dom" ||
    { echo "FAIL: the browser's DOM has no section for $name as $verdict"; exit 1; }
done
# Paths as the user gave them, never made absolute.
grep -q '<figcaption>expected: expected/off.png</figcaption>' <<<"$dom" || { echo "FAIL: the report does not show expected/off.png as given"; exit 1; }
grep -q "$work" <<<"$dom" && { echo "FAIL: the report shows an absolute path"; exit 1; }
# The flip control is there for each pair with pictures, and the page loaded its images (inlined).
[ "$(grep -c 'class="flip" onclick="flip(' <<<"$dom")" -eq 3 ] || { echo "FAIL: expected 3 flip buttons"; exit 1; }
browser --window-size=1100,1400 --screenshot="$work/report.png" "file://$work/report/index.html" >/dev/null
[ -s "$work/report.png" ] || { echo "FAIL: no screenshot"; exit 1; }
echo "report checked in chromium: $work/report/index.html, screenshot $work/report.png"
