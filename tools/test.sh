#!/usr/bin/env bash
# The whole test suite: set-up, build, then every test on lavapipe with the validation layer on.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh
. tools/env.sh
export KEYFRAMER_VALIDATE=1
ctest --test-dir build/release --output-on-failure -j2 "$@"
# CI adds synchronization validation, the sanitizers and fuzzing (tools/test_extra.sh); --all asks for them here.
if [ "${CI:-}" = true ] || [ "${KEYFRAMER_ALL_TESTS:-0}" = 1 ]; then
  tools/test_extra.sh
fi
