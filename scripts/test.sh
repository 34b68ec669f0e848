#!/bin/sh
# Installs what is missing, builds and runs the whole test suite in Release, runs every test but
# the GL end-to-end one again under AddressSanitizer + UndefinedBehaviorSanitizer, then fuzzes
# the BVH parser for a bounded time. Warnings are errors in every build here.
#   KS_FUZZ_SECONDS  fuzzing time (default 60; 0 skips)
#   KS_JOBS          build and test parallelism (default: number of cores)
set -eu
cd "$(dirname "$0")/.."
./scripts/setup.sh
jobs="${KS_JOBS:-$(nproc)}"

# Prints how long the named step took, so CI logs show where the time goes.
timed() {  # label, command...
  label="$1"
  shift
  start=$(date +%s)
  "$@"
  echo "-- $label: $(($(date +%s) - start)) s"
}

# Both suites are unity builds (each module's sources compiled as one or a few translation units,
# so Eigen, nlohmann/json and doctest are parsed once per batch, not once per file): this cuts
# each build to about 40 % of its time. Names in anonymous namespaces must therefore be unique
# within a target.
run_suite() {  # build dir, tests to leave out (a ctest -E regex, or ""), extra CMake arguments...
  dir="$1"
  exclude="$2"
  shift 2
  cmake -S . -B "$dir" -G Ninja -DKS_WERROR=ON -DCMAKE_UNITY_BUILD=ON \
    -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 "$@" >/dev/null
  timed "build $dir" cmake --build "$dir" -j "$jobs"
  timed "tests $dir" ctest --test-dir "$dir" --output-on-failure -j "$jobs" ${exclude:+-E "$exclude"}
}

echo "== Release build and tests"
run_suite build/release "" -DCMAKE_BUILD_TYPE=Release -DKS_BUILD_BENCHMARKS=ON
echo "== AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
# At -O1, which compiles in half the time of -O3 under the sanitizers, and without debug
# information, so that both builds fit CI on two cores; reports still name the functions (frame
# pointers are kept). The GL end-to-end tests are Release-only (see tests/app/CMakeLists.txt),
# and so are the kill -9 loops: they check what a killed process leaves on disk, which the
# sanitizers do not change, and their runs, timed and repeated, take four times longer here.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  run_suite build/asan "kill -9" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" -DKS_SANITIZE=ON

seconds="${KS_FUZZ_SECONDS:-60}"
if [ "$seconds" -gt 0 ]; then
  echo "== Fuzzing the BVH parser for ${seconds} s"
  CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release -DKS_FUZZ=ON \
    -DKS_BUILD_APP=OFF -DKS_BUILD_TESTS=OFF >/dev/null
  timed "build build/fuzz" cmake --build build/fuzz -j "$jobs" --target bvh_fuzzer
  corpus="build/fuzz/corpus"
  mkdir -p "$corpus"
  cp tests/data/good/* tests/data/bad/* "$corpus"/
  fuzzer=build/fuzz/tests/fuzz/bvh_fuzzer
  $fuzzer -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=512 \
    -artifact_prefix=build/fuzz/ "$corpus" 2>build/fuzz/fuzz.log ||
    { tail -40 build/fuzz/fuzz.log; echo "fuzzer found a failure (see build/fuzz/)"; exit 1; }
  tail -1 build/fuzz/fuzz.log
fi
echo "== All tests passed"
