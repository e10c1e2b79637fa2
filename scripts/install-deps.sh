#!/usr/bin/env bash
# Installs the Debian 12 packages supple builds against. Safe to run repeatedly.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libtbb-dev libassimp-dev libstb-dev
  libcli11-dev nlohmann-json3-dev libgtest-dev libtinyobjloader-dev libtinygltf-dev libopenvdb-dev libboost-iostreams-dev libopen3d-dev
  libtorch-dev libopenblas0-openmp
  # test tools: headless Blender imports the exports (Node, below, runs the glTF validator)
  blender python3-numpy
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
command -v npm > /dev/null || missing+=(nodejs npm)
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# the Khronos glTF validator (npm), into build/tools
root="$(cd "$(dirname "$0")/.." && pwd)"
if [ ! -f "$root/build/tools/node_modules/gltf-validator/package.json" ]; then
  mkdir -p "$root/build/tools"
  npm install --silent --no-audit --no-fund --prefix "$root/build/tools" gltf-validator@2.0.0-dev.3.10 > /dev/null
fi
