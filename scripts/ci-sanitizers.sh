#!/usr/bin/env bash
# The sanitizer and fuzz stage of CI (docs/reliability.md), with clang-14:
#  1. build-asan: ASan + UBSan (no recovery: any report fails) with libFuzzer
#     coverage; runs the unit tests (CTest label unit), then every fuzz target
#     for FUZZ_SECONDS (default 30) from its seed corpus (label fuzz).
#  2. build-tsan: TSan with LLVM's libomp and its Archer tool (which tells TSan
#     about OpenMP's barriers and reductions); runs the determinism tests.
# usage: scripts/ci-sanitizers.sh [asan|tsan]   (default: both)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
fuzz_seconds=${FUZZ_SECONDS:-30}
stage=${1:-all}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

if [ "$stage" = all ] || [ "$stage" = asan ]; then
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++-14 "${launcher[@]}" \
    -DIMPACTDEM_SANITIZE=ON -DIMPACTDEM_FUZZ=ON -DIMPACTDEM_FUZZ_SECONDS="$fuzz_seconds" >/dev/null
  cmake --build build-asan -j "$jobs"
  # halt on the first report; leaks are reported too
  export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
  OMP_WAIT_POLICY=passive ctest --test-dir build-asan --output-on-failure -j "$jobs" -L unit -E '^readers_'
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -L fuzz
fi

if [ "$stage" = all ] || [ "$stage" = tsan ]; then
  cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++-14 "${launcher[@]}" \
    -DIMPACTDEM_TSAN=ON >/dev/null
  cmake --build build-tsan -j "$jobs" --target unit_bed_determinism unit_bed_neighbor
  archer=$(ls /usr/lib/llvm-14/lib/libarcher.so)
  export OMP_TOOL_LIBRARIES="$archer" TSAN_OPTIONS="halt_on_error=1 ignore_noninstrumented_modules=1"
  OMP_WAIT_POLICY=passive ctest --test-dir build-tsan --output-on-failure -j 1 -R 'BedDeterminism|NeighborSearch'
fi
