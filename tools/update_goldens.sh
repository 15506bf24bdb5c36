#!/usr/bin/env bash
# Regenerates every golden in tests/golden from the scripts in tests/scripts, on lavapipe, with validation on.
# Look at each changed image before committing it (git diff --stat tests/golden; open the PNGs).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh >/dev/null
. tools/env.sh
export KEYFRAMER_VALIDATE=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p tests/golden
for script in tests/scripts/*.kfs; do
  animation=assets/animations/wave.json
  first=$(head -1 "$script")
  case "$first" in "# animation: "*) animation=${first#\# animation: } ;; esac
  scene=()
  second=$(sed -n 2p "$script")
  case "$second" in "# scene: "*) scene=(--scene "$PWD/${second#\# scene: }") ;; esac
  (cd "$work" && "$OLDPWD/build/release/keyframer" --headless --script "$OLDPWD/$script" "${scene[@]}" "$OLDPWD/$animation" >/dev/null)
done
# The goldens with the HUD (--hud), checked by ctest cli.hud_capture_golden.
(cd "$work" && "$OLDPWD/build/release/keyframer" --headless --hud --script "$OLDPWD/tests/cli/hud.kfs" "$OLDPWD/assets/animations/wave.json" >/dev/null)
# The dope sheet with the HUD, checked by ctest cli.dope_sheet_golden (also docs/dope_sheet.png).
(cd "$work" && "$OLDPWD/build/release/keyframer" --headless --hud --script "$OLDPWD/tests/cli/dope_sheet.kfs" "$OLDPWD/assets/animations/wave.json" >/dev/null)
for png in "$work"/*.png; do
  cp "$png" tests/golden/
  echo "updated tests/golden/$(basename "$png")"
done
