#!/usr/bin/env bash
# The passes CI adds to the default suite (tools/test.sh runs them when CI=true or with --all):
#   1. synchronization validation over the capture, picking, batch and device-layer tests;
#   2. the unit and script tests under AddressSanitizer + UndefinedBehaviorSanitizer;
#   3. each libFuzzer target for FUZZ_SECONDS (default 60) on its seed corpus.
set -euo pipefail
cd "$(dirname "$0")/.."
. tools/env.sh
export KEYFRAMER_VALIDATE=1

echo "== synchronization validation (release build)"
KEYFRAMER_SYNC_VALIDATION=1 ctest --test-dir build/release --output-on-failure -j2 \
  -R '^(GoldenTest|PickingTest|BatchTest|ReferenceTest|DeviceLayer|InstancingTest)\.'

echo "== AddressSanitizer + UndefinedBehaviorSanitizer"
cmake --preset asan -G Ninja >/dev/null
cmake --build --preset asan
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build/asan --output-on-failure -j2 -E '^window\.'  # GLFW and Xlib leak by design

echo "== libFuzzer (${FUZZ_SECONDS:-60} s a target)"
cmake --preset fuzz -G Ninja >/dev/null
cmake --build --preset fuzz --target fuzz_json fuzz_classic fuzz_script fuzz_gltf fuzz_scene fuzz_bvh
unset LSAN_OPTIONS
rm -f build/fuzz/crash_*
for target in json classic script gltf scene bvh; do
  work=$(mktemp -d)
  log=build/fuzz/fuzz_$target.log
  # New inputs go to a scratch folder; the seeds in tests/fuzz/corpus stay as committed.
  rc=0
  # The scene reader takes files up to 4 MB (deep chains, many meshes); the others' inputs are small.
  max_len=65536
  [ "$target" = scene ] && max_len=4194304
  build/fuzz/fuzz/fuzz_$target -max_total_time="${FUZZ_SECONDS:-60}" -max_len=$max_len -print_final_stats=1 \
    -artifact_prefix=build/fuzz/crash_${target}_ "$work" tests/fuzz/corpus/$target \
    $([ -d tests/fuzz/regressions/$target ] && echo tests/fuzz/regressions/$target) \
    >"$log" 2>&1 || rc=$?
  rm -rf "$work"
  grep -E "^(stat::number_of_executed_units|stat::new_units_added|==|SUMMARY)" "$log" || true
  if ls build/fuzz/crash_${target}_* >/dev/null 2>&1; then
    echo "fuzz_$target found a crash: $(ls build/fuzz/crash_${target}_*) (add it to tests/fuzz/regressions/$target)"
    exit 1
  fi
  # A fuzzer that did not run (it failed to start, or ran nothing) fails the pass: no crash file proves nothing.
  units=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  if [ "$rc" -ne 0 ] || [ -z "$units" ] || [ "$units" -eq 0 ]; then
    echo "fuzz_$target did not run (exit status $rc, ${units:-no} executed units); the end of its log ($log):"
    tail -n 5 "$log"
    exit 1
  fi
done
echo "extra passes: all passed"
