#!/usr/bin/env bash
# The layers the build enforces (cmake/KeyframerLayers.cmake): each layer's include check as the build runs it
# passes on the tree, fails on a copy given one wrong include (an upward one, a sideways one, the editor core
# reaching into editor/app) with a line naming the file, the line and the rule, and a layer marked NO_VULKAN
# cannot compile a header that brings in Vulkan, even through another header.
# usage: layers_test.sh SOURCE_DIR BUILD_DIR CXX NO_VULKAN_DIR
set -euo pipefail
src=$1 build=$2 cxx=$3 no_vulkan=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "layers_test: $*" >&2; exit 1; }

# The rules exactly as the build checks them: FOLDER and ALLOWED from the build's own commands.
rules=$(grep -o 'DFOLDER=[a-z/]* -DALLOWED=[a-z/,]*' "$build/build.ninja" | sort -u)
[ "$(echo "$rules" | wc -l)" -eq 11 ] || fail "expected 11 layer checks in the build, found: $rules"
allowed_of() { echo "$rules" | sed -n "s|^DFOLDER=$1 -DALLOWED=||p"; }
[ "$(allowed_of engine/runtime)" = engine/runtime,engine/math ] || fail "runtime may use $(allowed_of engine/runtime)"
check() {  # ROOT FOLDER: the build's check of FOLDER over the tree at ROOT
  cmake -DFOLDER="$2" -DALLOWED="$(allowed_of "$2")" -DROOT="$1" -P "$src/tools/check_layers.cmake" 2>&1
}
while read -r rule; do
  folder=${rule#DFOLDER=}; folder=${folder%% *}
  check "$src" "$folder" >/dev/null || fail "the tree itself breaks $folder's rule"
done <<<"$rules"

expect_refused() {  # FOLDER FILE INCLUDE EXPECTED: a copy of FOLDER with FILE including INCLUDE fails so
  rm -rf "$tmp/tree" && mkdir -p "$tmp/tree/$1" && cp "$src/$1"/*.h "$tmp/tree/$1/"
  printf '#pragma once\n#include "%s"\n' "$3" >"$tmp/tree/$1/$2"
  if out=$(check "$tmp/tree" "$1"); then fail "$1/$2 including $3 passed the check"; fi
  grep -qF "$4" <<<"$out" || fail "no line '$4' in: $out"
}
expect_refused engine/runtime wrong.h engine/scene/scene.h \
  "engine/runtime/wrong.h:2: includes engine/scene/scene.h, but engine/runtime/ may use only engine/runtime, engine/math"
expect_refused engine/scene wrong.h engine/anim/keyframe_list.h \
  "engine/scene/wrong.h:2: includes engine/anim/keyframe_list.h, but engine/scene/ may use only"
expect_refused engine/render wrong.h engine/runtime/frame.h "engine/render/wrong.h:2: includes engine/runtime/frame.h"
expect_refused editor wrong.h editor/app/window_app.h "editor/wrong.h:2: includes editor/app/window_app.h"

# NO_VULKAN: the command line's header compiles with the blocker first on the path; a Vulkan header does not,
# directly or through engine/render/context.h.
compile() { printf '#include %s\n' "$1" >"$tmp/one.cpp"
  "$cxx" -std=c++20 -fsyntax-only -DGLM_FORCE_RADIANS -I"$no_vulkan" -I"$src" "$tmp/one.cpp" 2>&1; }
compile '"engine/cli/command_line.h"' >/dev/null || fail "engine/cli/command_line.h does not compile without Vulkan"
compile '"editor/editor.h"' >/dev/null || fail "editor/editor.h does not compile without Vulkan"
for header in '<vulkan/vulkan.h>' '"engine/render/context.h"'; do
  if out=$(compile "$header"); then fail "$header compiled past the Vulkan blocker"; fi
  grep -q "this layer sees no Vulkan" <<<"$out" || fail "no blocker line for $header in: $out"
done
echo "layers: 11 rules hold on the tree; 4 wrong includes and 2 Vulkan includes refused"
