#!/usr/bin/env bash
# The Vulkan ecosystem's capture tools on lavapipe under Xvfb:
#  1. GFXReconstruct: a scripted window session recorded through VK_LAYER_LUNARG_gfxreconstruct, replayed by
#     gfxrecon-replay --validate (zero validation errors), its screenshots compared with the editor's own
#     captures of the same frames within the golden tolerance (keyframer-imgdiff);
#  2. RenderDoc: the same program under renderdoccmd capture, `renderdoc-capture` in the script makes a .rdc,
#     and renderdoccmd thumb reads its thumbnail back.
set -u
keyframer=$1 imgdiff=$2
src=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf gfxr rd && mkdir -p gfxr/shots rd
. "$(dirname "$0")/xvfb.sh"
trap '[ -n "${xvfb:-}" ] && kill $xvfb 2>/dev/null' EXIT
start_xvfb || exit 1
fail=0

# --- GFXReconstruct
(cd gfxr && VK_INSTANCE_LAYERS=VK_LAYER_LUNARG_gfxreconstruct GFXRECON_CAPTURE_FILE=session.gfxr \
  GFXRECON_CAPTURE_FILE_TIMESTAMP=false timeout 120 "$keyframer" --no-hud --script "$src/tests/window/gfxr_session.kfs" >app.log 2>&1)
rc=$?
[ $rc -eq 0 ] || { echo "recording: exit status $rc"; cat gfxr/app.log; fail=1; }
(cd gfxr && timeout 120 gfxrecon-replay --validate --screenshot-all --screenshot-dir shots session.gfxr >replay.log 2>&1)
rc=$?
[ $rc -eq 0 ] || { echo "replay: exit status $rc"; tail -20 gfxr/replay.log; fail=1; }
if grep -qiE "validation error|VUID-" gfxr/replay.log; then echo "replay: validation errors"; grep -iE "VUID-" gfxr/replay.log | head; fail=1; fi
for frame in 2 5 10 12; do
  bmp=gfxr/shots/screenshot_frame_$frame.bmp
  if [ ! -f "$bmp" ]; then echo "replay wrote no screenshot of frame $frame"; fail=1; continue; fi
  convert "$bmp" "gfxr/replay_$frame.png"
  if ! "$imgdiff" "gfxr/gfxr_own_$frame.png" "gfxr/replay_$frame.png" "gfxr/diff_$frame.png"; then
    echo "frame $frame: the replay differs from the editor's capture"; fail=1
  else
    echo "frame $frame: the replay matches the editor's capture"
  fi
done

# --- RenderDoc
printf 'key f\nrenderdoc-capture\nkey f\nkey v\n' >rd/rd.kfs
timeout 120 renderdoccmd capture -w -d "$PWD/rd" -c "$PWD/rd/keyframer" "$keyframer" --script "$PWD/rd/rd.kfs" >rd/app.log 2>&1
grep -q "renderdoc: capturing the next frame" rd/app.log || { echo "renderdoc: the hook did not find RenderDoc"; cat rd/app.log; fail=1; }
rdc=$(ls rd/*.rdc 2>/dev/null | head -1)
if [ -z "$rdc" ]; then
  echo "renderdoc: no .rdc written"; cat rd/app.log; fail=1
else
  renderdoccmd thumb "$rdc" -o rd/thumb.png -f png >rd/thumb.log 2>&1
  if [ -s rd/thumb.png ] && identify rd/thumb.png | grep -q "PNG 512x512"; then
    echo "renderdoc: $rdc has a 512x512 thumbnail"
  else
    echo "renderdoc: no thumbnail read back"; cat rd/thumb.log; fail=1
  fi
fi
exit $fail
