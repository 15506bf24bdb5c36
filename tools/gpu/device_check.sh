#!/usr/bin/env bash
# The real-GPU check (issue 6, item 4), run on the device machine from the tree's root after
# tools/gpu/prepare.sh filled .gpu/ here: the benchmark suite on the GPU, then the frame-capture tests against
# the lavapipe goldens, validation on, then the window frame under Xvfb (tools/bench/window_frame.sh with the
# x11-shm presenter on the GPU, at 512 x 512 and 1920 x 1080). Everything it prints also goes to $OUT (or
# out/gpu): gpu.txt, bench.txt, goldens.txt, window.txt, and failed_goldens.tar.gz with the actual frames and
# diffs of any that failed.
# Short by design (a few minutes of device time): run it once, read the files, then give the machine back.
set -uo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
out=${OUT:-$root/out/gpu}
mkdir -p "$out"
[ -d .gpu/bin ] || { echo "device_check: .gpu/ is missing: run tools/gpu/prepare.sh here and carry .gpu" >&2; exit 2; }

# The loader goes into / (as the device tool's notes advise); the rest beside it, found through the paths.
for f in .gpu/debs/libvulkan1_*.deb; do dpkg -x "$f" /; done
mkdir -p /tmp/kf-libs
for f in .gpu/debs/*.deb; do dpkg -x "$f" /tmp/kf-libs; done
ldconfig
export LD_LIBRARY_PATH=/tmp/kf-libs/usr/lib/x86_64-linux-gnu${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
export VK_LAYER_PATH=/tmp/kf-libs/usr/share/vulkan/explicit_layer.d
nvidia_icd=/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json
[ -z "${VK_DRIVER_FILES:-}" ] && [ -f "$nvidia_icd" ] && export VK_DRIVER_FILES=$nvidia_icd
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp/kf-runtime}
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"

src=$(cat .gpu/source_dir)
if [ "$src" != "$root" ]; then
  mkdir -p "$(dirname "$src")"
  [ -e "$src" ] || ln -s "$root" "$src"
fi
mkdir -p "$src/build/release/test-output"
marker=$(mktemp)  # diffs newer than this one are this run's

{
  date -u
  nvidia-smi -L 2>&1 || echo "nvidia-smi: not found"
  echo "VK_DRIVER_FILES=${VK_DRIVER_FILES:-}"
} | tee "$out/gpu.txt"

echo "== keyframer-bench"
timeout 240 .gpu/bin/keyframer-bench --benchmark_min_time=0.2 2>&1 | tee "$out/bench.txt"

echo "== frame captures against the lavapipe goldens (validation on)"
(cd "$src/build/release" && timeout 180 "$root/.gpu/bin/keyframer_vulkan_tests" \
  --gtest_filter='GoldenTest.*:ReferenceTest.*:BatchTest.*' 2>&1) | tee "$out/goldens.txt"
status=${PIPESTATUS[0]}
failed=$(cd "$src/build/release/test-output" && find . -name '*.diff.png' -newer "$marker" | sed 's/\.diff\.png$//')
if [ "$status" -ne 0 ] && [ -n "$failed" ]; then
  (cd "$src/build/release/test-output" &&
   tar czf "$out/failed_goldens.tar.gz" $(for f in $failed; do echo "$f.png" "$f.diff.png"; done))
fi
echo "== the window frame under Xvfb (x11-shm on the GPU)"
# Xvfb and its libraries stay in /tmp/kf-x, reached through a wrapper on the PATH, so nothing of the machine's own
# is replaced; only its keyboard compiler and data go where its compiled-in paths look, where they are missing.
# GLX is turned off, so no GL driver is needed.
mkdir -p /tmp/kf-x /usr/share/X11 /usr/local/bin
for f in .gpu/xdebs/*.deb; do dpkg -x "$f" /tmp/kf-x; done
cp -n /tmp/kf-x/usr/bin/xkbcomp /usr/bin/
[ -d /usr/share/X11/xkb ] || cp -a /tmp/kf-x/usr/share/X11/xkb /usr/share/X11/
printf '#!/bin/sh\nLD_LIBRARY_PATH=/tmp/kf-x/usr/lib/x86_64-linux-gnu exec /tmp/kf-x/usr/bin/Xvfb "$@"\n' >/usr/local/bin/Xvfb
chmod +x /usr/local/bin/Xvfb
for size in 512x512 1920x1080; do
  KEYFRAMER_USE_SYSTEM_VULKAN=1 KEYFRAMER_WINDOW_SIZE=$size KEYFRAMER_WINDOW_PRESENT=x11-shm \
    KEYFRAMER_XVFB_ARGS="-extension GLX" timeout 150 tools/bench/window_frame.sh "$root/.gpu/bin" 2>&1
done | tee "$out/window.txt"
echo "device_check: goldens exit status $status; files in $out"
