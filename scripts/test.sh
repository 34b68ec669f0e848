#!/bin/sh
# Installs what is missing, builds and runs the whole test suite in Release, runs the core and
# command-line tests again under AddressSanitizer + UndefinedBehaviorSanitizer, then fuzzes the
# BVH parser for a bounded time.
#   KS_FUZZ_SECONDS  fuzzing time (default 60; 0 skips)
#   KS_JOBS          build and test parallelism (default: number of cores)
set -eu
cd "$(dirname "$0")/.."
./scripts/setup.sh
jobs="${KS_JOBS:-$(nproc)}"

run_suite() {  # build dir, extra CMake arguments...
  dir="$1"
  shift
  cmake -S . -B "$dir" -G Ninja "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
  ctest --test-dir "$dir" --output-on-failure -j "$jobs"
}

echo "== Release build and tests"
run_suite build/release -DCMAKE_BUILD_TYPE=Release -DKS_BUILD_BENCHMARKS=ON
echo "== AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
# Core and command line only, optimised, without debug information: with the desktop app and
# debug information the two builds no longer fit CI's 30 minutes on two cores. Reports still
# name the functions (frame pointers are kept).
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  run_suite build/asan -DCMAKE_BUILD_TYPE=Release -DKS_SANITIZE=ON -DKS_BUILD_APP=OFF

seconds="${KS_FUZZ_SECONDS:-60}"
if [ "$seconds" -gt 0 ]; then
  echo "== Fuzzing the BVH parser for ${seconds} s"
  CC=clang CXX=clang++ cmake -S tests/fuzz -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build/fuzz -j "$jobs"
  corpus="build/fuzz/corpus"
  mkdir -p "$corpus"
  cp tests/data/good/* tests/data/bad/* "$corpus"/
  build/fuzz/bvh_fuzzer -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=512 \
    -artifact_prefix=build/fuzz/ "$corpus" 2>build/fuzz/fuzz.log ||
    { tail -40 build/fuzz/fuzz.log; echo "fuzzer found a failure (see build/fuzz/)"; exit 1; }
  tail -1 build/fuzz/fuzz.log
fi
echo "== All tests passed"
