#!/usr/bin/env bash
# Installs dependencies, configures and builds supple into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
mkdir -p build
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build/configure.log 2>&1 || { cat build/configure.log; exit 1; }
cmake --build build -j"$(nproc)" > build/build.log 2>&1 || { grep -B2 -A12 -m5 'error' build/build.log || tail -n 60 build/build.log; exit 1; }
echo "built: build/supple"
