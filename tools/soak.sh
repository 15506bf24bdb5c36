#!/usr/bin/env bash
# Soak: plays the wave sample for 100,000 steps headless on lavapipe; then edits, undoes and redoes 20,000 rounds on
# a 10,000-keyframe animation; prints resident memory at the start and the end of each.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh >/dev/null
. tools/env.sh
build/release/keyframer-soak "${1:-assets/animations/wave.json}" "${2:-100000}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A 10,000-keyframe animation: the wave sample's keyframes over and over (written by the editor's own format).
{
  head -n 3 assets/animations/wave.json
  echo ' "keyframes": ['
  body=$(sed -n '/"keyframes": \[/,/^ \]}/p' assets/animations/wave.json | sed '1d;$d')
  for i in $(seq 1111); do printf '%s,\n' "$body"; done
  printf '%s\n' "$body"
  echo ' ]}'
} >"$work/long.json"
build/release/keyframer-soak --edits "$work/long.json" "${3:-20000}"
