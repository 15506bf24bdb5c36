#!/usr/bin/env bash
# The whole test suite: set-up, build, then every test on lavapipe with the validation layer on.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh
. tools/env.sh
export KEYFRAMER_VALIDATE=1
ctest --test-dir build/release --output-on-failure -j2 "$@"
