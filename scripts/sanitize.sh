#!/usr/bin/env bash
# The library and its unit tests built with AddressSanitizer and UndefinedBehaviorSanitizer
# (-DSUPPLE_SANITIZE=address,undefined) into build/sanitize, then run with ctest. LibTorch is left
# out (-DSUPPLE_WITH_TORCH=OFF): the networks, training and the CLI tests that need them run in
# the main build only. Every other test runs here: readers, geometry, profiles, generator,
# heatmaps, metrics, assembly, skinning, exports, pictures.
# Built without -march=native, for the alignment reason given in scripts/fuzz.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
out=build/sanitize
mkdir -p "$out"
cmake -S . -B "$out" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSUPPLE_SANITIZE=address,undefined -DSUPPLE_WITH_TORCH=OFF -DSUPPLE_NATIVE=OFF \
  > "$out/configure.log" 2>&1 || { cat "$out/configure.log"; exit 1; }
cmake --build "$out" -j"$(nproc)" > "$out/build.log" 2>&1 \
  || { grep -B2 -A12 -m5 'error' "$out/build.log" || tail -n 60 "$out/build.log"; exit 1; }
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir "$out" --output-on-failure -j"$(nproc)"
