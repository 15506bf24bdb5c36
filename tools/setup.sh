#!/usr/bin/env bash
# Installs every Debian package Keyframer's build and tests need. Idempotent; quiet when all is there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libglm-dev libvulkan-dev glslang-tools spirv-tools mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  libglfw3-dev libx11-dev libxext-dev libxrandr-dev libimgui-dev nlohmann-json3-dev libpng-dev libjpeg-dev
  libgtest-dev libgmock-dev libbenchmark-dev gfxreconstruct renderdoccmd librenderdoc-dev
  xvfb xdotool x11-apps x11-utils imagemagick parallel time clang-format python3
  libssl-dev libtinygltf-dev libsimdjson-dev libassimp-dev ffmpeg chromium munge slurmctld slurmd slurm-client
)
# Node.js runs the Khronos glTF-Validator; a machine may already have its own (not Debian's) on the PATH.
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
install_gltf_validator() {
  # The Khronos glTF-Validator and three.js (which plays our exports in the tests), from the npm registry, into a
  # folder of the build (never committed).
  local dir
  dir="$(cd "$(dirname "$0")/.." && pwd)/build/npm"
  [ -d "$dir/node_modules/gltf-validator" ] && [ -d "$dir/node_modules/three" ] && return 0
  echo "setup: installing gltf-validator and three (npm) into build/npm"
  mkdir -p "$dir"
  npm install --prefix "$dir" --no-audit --no-fund --loglevel=error gltf-validator@2.0.0-dev.3.10 three@0.160.0 >/dev/null
}

if [ ${#missing[@]} -eq 0 ]; then
  install_gltf_validator
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
# A fresh machine has no package lists yet.
if [ -z "$(ls -A /var/lib/apt/lists 2>/dev/null | grep -v -e lock -e partial)" ]; then
  "${sudo_cmd[@]}" apt-get update -qq
fi
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
install_gltf_validator
