#!/usr/bin/env bash
# Prepares the real-GPU check of BENCHMARKS.md ("On a real GPU"), run here, before a device call: builds the
# release tree and fills .gpu/ (ignored by git) with what the device machine lacks: the binaries, and the
# Debian packages of the libraries they load (the Vulkan loader, the validation layer, libpng, Google
# Benchmark). Then, with the device tool: run `bash tools/gpu/device_check.sh` with carry [".gpu"].
set -euo pipefail
cd "$(dirname "$0")/../.."
tools/setup.sh
tools/build.sh >/dev/null
rm -rf .gpu
mkdir -p .gpu/bin .gpu/debs
cp build/release/keyframer build/release/keyframer-bench build/release/keyframer-render \
  build/release/tests/keyframer_vulkan_tests .gpu/bin/
# The test binary has the source folder compiled in (goldens, scripts, its output folder): the device script
# links that path to wherever the tree lands there.
echo "$PWD" >.gpu/source_dir
(cd .gpu/debs && apt-get -o APT::Sandbox::User=root download libvulkan1 vulkan-validationlayers libpng16-16 libbenchmark1debian \
  libglfw3 libstb0 libx11-6 libxcb1 libxau6 libxdmcp6 libbsd0 libmd0 >/dev/null)
du -sh .gpu | sed 's/^/prepared: /'
