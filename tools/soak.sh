#!/usr/bin/env bash
# Soak: plays the wave sample for 100,000 steps headless on lavapipe; prints resident memory at start and end.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh >/dev/null
. tools/env.sh
build/release/keyframer-soak "${1:-assets/animations/wave.json}" "${2:-100000}"
