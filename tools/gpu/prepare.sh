#!/usr/bin/env bash
# Prepares the real-GPU check of BENCHMARKS.md ("On a real GPU"), run here, before a device call: builds the
# release tree and fills .gpu/ (ignored by git) with what the device machine lacks: the binaries, and the
# Debian packages of the libraries they load (the Vulkan loader, the validation layer, libpng, Google
# Benchmark, GLFW's X libraries) and of Xvfb for the window frame (.gpu/xdebs: about 9 MB). Then, with the device
# tool: run `bash tools/gpu/device_check.sh` with carry [".gpu"].
set -euo pipefail
cd "$(dirname "$0")/../.."
tools/setup.sh
tools/build.sh >/dev/null
rm -rf .gpu
mkdir -p .gpu/bin .gpu/debs .gpu/xdebs
cp build/release/keyframer build/release/keyframer-bench build/release/keyframer-render \
  build/release/tests/keyframer_vulkan_tests .gpu/bin/
# The test binary has the source folder compiled in (goldens, scripts, its output folder): the device script
# links that path to wherever the tree lands there.
echo "$PWD" >.gpu/source_dir
(cd .gpu/debs && apt-get -o APT::Sandbox::User=root download libvulkan1 vulkan-validationlayers libpng16-16 libbenchmark1debian \
  libglfw3 libstb0 libtinygltf2d libx11-6 libxcb1 libxau6 libxdmcp6 libbsd0 libmd0 libxext6 libxrandr2 libxinerama1 \
  libxcursor1 libxi6 libx11-xcb1 libxrender1 libxfixes3 >/dev/null)
# Xvfb and what it runs with (its keyboard compiler and data); GLX stays off (-extension GLX), so no Mesa.
(cd .gpu/xdebs && apt-get -o APT::Sandbox::User=root download xvfb xserver-common x11-xkb-utils xkb-data \
  libxfont2 libpixman-1-0 libxkbfile1 libfontenc1 libfreetype6 libunwind8 libgl1 libglx0 libglvnd0 libbrotli1 \
  >/dev/null)
du -sh .gpu | sed 's/^/prepared: /'
