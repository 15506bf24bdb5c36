#!/usr/bin/env bash
# Measures, in one run on this machine: keyframer-bench (all benchmarks), vkcube's frame time and start-up under
# Xvfb, Keyframer's start-up to its first headless capture, and peak resident memory of a headless run.
# Everything on lavapipe unless KEYFRAMER_USE_SYSTEM_VULKAN=1. Prints figures for BENCHMARKS.md.
# usage: tools/bench/measure.sh [--quick]
set -euo pipefail
cd "$(dirname "$0")/../.."
tools/setup.sh
tools/build.sh >/dev/null
. tools/env.sh
bin=$PWD/build/release
work=$(mktemp -d)
xvfb=""
trap '[ -n "$xvfb" ] && kill $xvfb 2>/dev/null; rm -rf "$work"' EXIT
min_time=${BENCH_MIN_TIME:-0.5}
[ "${1:-}" = --quick ] && min_time=0.05

echo "== machine"
echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores; $(free -g | awk '/Mem/ {print $2}') GiB"
vulkaninfo --summary 2>/dev/null | grep -E "deviceName|driverInfo" | sed 's/^\s*/vulkan: /' | head -2 || true

echo "== keyframer-bench"
"$bin/keyframer-bench" --benchmark_min_time="$min_time" --benchmark_format=console 2>&1 | grep -E "^(BM_|Benchmark|-)" |
  tee "$work/bench.txt"

echo "== sampling and recording targets (ratios of the run above)"
# Playback order (what playback, scrubbing and batch renders do): 100,000 keyframes within 1.2x of 10; random
# steps within 2x; Bezier eases within 1.2x of named ones (issues 28 and 29); sampling a rig with its world matrices
# at most 0.47x a node of BM_SampleFrameTimedPlayback/10, per joint (issue 29: the generated rig's frame has 104
# nodes: 100 joints, the skeleton's root, the mesh's node, the sky and the ground).
# Keys of one node at a time (issue 35): a list with gaps (200 nodes, 10,000 keyframes, 10% of the keys) sampled in
# playback order within 1.2x of the same list dense; its memory (the list, and the snapshot playback samples), load
# and save at most 0.2x the dense list's. K and a dope-sheet drag on the 10,000-keyframe list in proportion to the
# change: read here as at most 2x the same edit on 10 keyframes; `n` (the course's insert, which moves the keyframes
# after it) printed beside them for what the course's edits do.
awk '
  # A counter as the console prints it (list_bytes=14.1364M) in bytes.
  function bytes(v,   n, s) {
    n = v + 0; s = substr(v, length(v))
    return s == "k" ? n * 1e3 : s == "M" ? n * 1e6 : s == "G" ? n * 1e9 : n
  }
  $1 ~ /^BM_/ {
    t[$1] = $2
    for (i = 2; i <= NF; ++i) if (split($i, kv, "=") == 2) c[$1 " " kv[1]] = bytes(kv[2])
  }
  function memory(what, a, b, name, goal) {
    if (!((a " " name) in c) || !((b " " name) in c)) { printf "%s: not measured\n", what; return }
    r = c[a " " name] / c[b " " name]
    printf "%s: %s %s / %s = %.3f (goal %.1f: %s)\n", what, name, a, b, r, goal, r <= goal ? "met" : "NOT met"
  }
  function target(what, a, b, goal) {
    if (!(a in t) || !(b in t)) { printf "%s: not measured\n", what; return }
    r = t[a] / t[b]
    printf "%s: %s / %s = %.2f (goal %.1f: %s)\n", what, a, b, r, goal, r <= goal ? "met" : "NOT met"
  }
  # Per joint against per node: a / na over b / nb.
  function per(what, a, na, b, nb, goal) {
    if (!(a in t) || !(b in t)) { printf "%s: not measured\n", what; return }
    r = (t[a] / na) / (t[b] / nb)
    printf "%s: (%s / %d) / (%s / %d) = %.2f (goal %.2f: %s)\n", what, a, na, b, nb, r, goal, r <= goal ? "met" : "NOT met"
  }
  END {
    target("playback order", "BM_SampleFrameTimedPlayback/100000", "BM_SampleFrameTimedPlayback/10", 1.2)
    target("random steps", "BM_SampleFrameTimed/100000", "BM_SampleFrameTimed/10", 2.0)
    target("Bezier eases, 10", "BM_SampleFrameTimedBezier/10", "BM_SampleFrameTimed/10", 1.2)
    target("Bezier eases, 100000", "BM_SampleFrameTimedBezier/100000", "BM_SampleFrameTimed/100000", 1.2)
    per("a rig, robots (with world matrices)", "BM_SampleRig/22", 22, "BM_SampleFrameTimedPlayback/10", 22, 0.47)
    per("a rig, 100 joints (with world matrices)", "BM_SampleRig/100", 104, "BM_SampleFrameTimedPlayback/10", 22, 0.47)
    # Instanced crowds (issue 29): recording per robot as the crowd grows tenfold. (BM_DrawCrowdFrame/2000 against
    # an older build is a side-by-side run: tools/bench/before_after.sh.)
    per("recording a crowd, per robot", "BM_RecordFrame/2000", 2000, "BM_RecordFrame/200", 200, 1.1)
    target("a list with gaps, playback order", "BM_ChannelsPlayback/1", "BM_ChannelsPlayback/0", 1.2)
    memory("a list with gaps, the list in memory", "BM_ChannelsMemory/1/iterations:1", "BM_ChannelsMemory/0/iterations:1",
      "list_bytes", 0.2)
    memory("a list with gaps, the snapshot in memory", "BM_ChannelsMemory/1/iterations:1",
      "BM_ChannelsMemory/0/iterations:1", "snapshot_bytes", 0.2)
    target("a list with gaps, load", "BM_ChannelsLoad/1", "BM_ChannelsLoad/0", 0.2)
    target("a list with gaps, save", "BM_ChannelsSave/1", "BM_ChannelsSave/0", 0.2)
    target("K and its undo, 10,000 keyframes against 10", "BM_KeySplit/10000", "BM_KeySplit/10", 2.0)
    target("a dope-sheet drag and its undo, 10,000 keyframes against 10", "BM_DopeSheetDrag/10000",
      "BM_DopeSheetDrag/10", 2.0)
    if (("BM_InsertAndUndo/10000" in t) && ("BM_InsertAndUndo/10" in t))
      printf "(the course'"'"'s n and its undo, 10,000 keyframes against 10: %.1f; K against n at 10,000: %.2f)\n",
        t["BM_InsertAndUndo/10000"] / t["BM_InsertAndUndo/10"], t["BM_KeySplit/10000"] / t["BM_InsertAndUndo/10000"]
  }' "$work/bench.txt"

. tools/bench/best_of_3.sh

echo "== vkcube under Xvfb (500 x 500)"
. tests/window/xvfb.sh
cd "$work"
start_xvfb  # sets $xvfb and DISPLAY
cd - >/dev/null
t10=$(best_of_3 vkcube --c 10 --width 500 --height 500)
t1000=$(best_of_3 vkcube --c 1000 --width 500 --height 500)
vk_frame_ms=$(echo "$t10 $t1000" | awk '{printf "%.3f", ($2 - $1) / 990 * 1000}')
echo "vkcube --c 10: ${t10} s; --c 1000: ${t1000} s; frame time (t1000 - t10) / 990 = ${vk_frame_ms} ms"

echo "== keyframer start-up to the first headless capture"
printf 'capture first.png\n' >"$work/first.kfs"
startup=$(cd "$work" && best_of_3 "$bin/keyframer" --headless --script first.kfs --size 500x500)
echo "keyframer --headless (one capture): ${startup} s; vkcube --c 10: ${t10} s; ratio $(echo "$startup $t10" | awk '{printf "%.2f", $1 / $2}')"

echo "== peak resident memory of a headless run (wave sample, play and capture 25 frames)"
{
  echo "key i"; echo "key y"
  for _ in $(seq 25); do echo "tick 29"; echo "capture f.png"; done
} >"$work/play.kfs"
rss=$(cd "$work" && /usr/bin/time -f %M "$bin/keyframer" --headless --script play.kfs "$PWD/assets/animations/wave.json" 2>&1 >/dev/null | tail -1)
echo "peak RSS: $rss KiB ($(echo "$rss" | awk '{printf "%.1f", $1 / 1024}') MiB)"

echo "== undo memory with 10,000 keyframes (tools/bench/undo_memory.sh)"
tools/bench/undo_memory.sh "$bin/keyframer"

echo "== the window frame (tools/bench/window_frame.sh)"
tools/bench/window_frame.sh "$bin"

echo "== the dope sheet on a 10,000-keyframe list (tools/bench/dope_sheet_frame.sh)"
tools/bench/dope_sheet_frame.sh "$bin"

echo "== the batch frame (tools/bench/batch_frame.sh)"
tools/bench/batch_frame.sh "$bin"
