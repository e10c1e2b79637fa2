#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/) with clang, AddressSanitizer and UndefinedBehaviorSanitizer
# into build/fuzz and runs each for RUNS executions (default 100000) or SECONDS_PER_HARNESS seconds (default
# 600), whichever comes first, starting from the seed inputs in fuzz/corpus/<harness>/. Prints one line per harness: executions, new corpus inputs, crashes.
# A crashing input is kept as build/fuzz/findings/<harness>-*; the script exits 1 if any harness crashed.
# Built without -march=native: Debian's Open3D was compiled for the baseline CPU, and with AVX-512
# Eigen would require 64-byte alignment of fixed-size matrices that Open3D allocates with 16.
# Usage: scripts/fuzz.sh [harness...]   (default: all)   RUNS=N SECONDS_PER_HARNESS=S scripts/fuzz.sh
set -uo pipefail
cd "$(dirname "$0")/.."
runs=${RUNS:-100000}
seconds=${SECONDS_PER_HARNESS:-600}
out=build/fuzz
harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then harnesses=(obj ply off stl gltf glb xyz pts pcd ply_points skeleton_json model_json weights); fi
mkdir -p "$out"
CC=clang CXX=clang++ cmake -S . -B "$out" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSUPPLE_FUZZ=ON \
  -DSUPPLE_SANITIZE=address,undefined -DSUPPLE_WITH_TORCH=OFF -DSUPPLE_BUILD_TESTS=OFF -DSUPPLE_NATIVE=OFF > "$out/configure.log" 2>&1 \
  || { cat "$out/configure.log"; exit 1; }
cmake --build "$out" -j"$(nproc)" --target $(printf 'fuzz_%s ' "${harnesses[@]}") > "$out/build.log" 2>&1 \
  || { grep -B2 -A12 -m5 'error' "$out/build.log" || tail -n 40 "$out/build.log"; exit 1; }
mkdir -p "$out/findings"
status=0
printf '%-14s %10s %8s %8s %8s\n' harness executions corpus crashes seconds
for h in "${harnesses[@]}"; do
  work="$out/corpus/$h"
  mkdir -p "$work"
  cp -n fuzz/corpus/"$h"/* "$work"/ 2>/dev/null
  start=$(date +%s)
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS=suppressions=fuzz/lsan.supp \
    "$out/fuzz_$h" -runs="$runs" -max_total_time="$seconds" -max_len=16384 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$out/findings/$h-" "$work" > "$out/$h.log" 2>&1
  rc=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$out/$h.log" | grep -o '[0-9]*$')
  crashes=$([ $rc -eq 0 ] && echo 0 || echo 1)
  [ $rc -ne 0 ] && status=1
  printf '%-14s %10s %8s %8s %8s\n' "$h" "${execs:-?}" "$(ls "$work" | wc -l)" "$crashes" "$(( $(date +%s) - start ))"
  [ $rc -ne 0 ] && grep -m3 -A8 'ERROR\|==ERROR\|runtime error\|terminate' "$out/$h.log" | head -n 20
done
exit $status
