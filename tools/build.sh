#!/usr/bin/env bash
# Configures and builds Keyframer into build/release (warnings are errors when CI is set).
set -euo pipefail
cd "$(dirname "$0")/.."
werror=OFF
[ "${CI:-}" = true ] && werror=ON
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DKEYFRAMER_WERROR=$werror >/dev/null
cmake --build build/release -j2
