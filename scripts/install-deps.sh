#!/usr/bin/env bash
# Installs the Debian 12 packages supple builds against. Safe to run repeatedly.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libtbb-dev libassimp-dev libstb-dev
  libcli11-dev nlohmann-json3-dev libgtest-dev libtinyobjloader-dev libopenvdb-dev libboost-iostreams-dev
  libtorch-dev libopenblas0-openmp
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
