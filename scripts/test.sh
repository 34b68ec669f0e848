#!/bin/sh
# Installs what is missing, builds and runs the whole test suite in Release, runs every test but
# the GL end-to-end one again under AddressSanitizer + UndefinedBehaviorSanitizer, the tests of
# threaded code under ThreadSanitizer, then fuzzes every file format for a bounded time
# (scripts/fuzz.sh). Warnings are errors in every build here.
#   KS_FUZZ_SECONDS  fuzzing time of each format (default 5; 0 skips)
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

echo "== ThreadSanitizer: thread pool, analysis, style library, graph rebuild, background jobs"
# One test program of the tests of threaded code (tsan_tests, listed in tests/CMakeLists.txt and
# docs/RELIABILITY.md), at -O1; only it and the core are built. A race fails the test that ran
# into it (halt_on_error); tests/tsan.supp holds suppressions for system libraries only.
cmake -S . -B build/tsan -G Ninja -DKS_WERROR=ON -DCMAKE_UNITY_BUILD=ON \
  -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" \
  -DKS_TSAN=ON -DKS_BUILD_APP=OFF >/dev/null
timed "build build/tsan" cmake --build build/tsan -j "$jobs" --target tsan_tests
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$(pwd)/tests/tsan.supp" \
  timed "tests build/tsan" ctest --test-dir build/tsan --output-on-failure -j "$jobs"

seconds="${KS_FUZZ_SECONDS:-5}"
if [ "$seconds" -gt 0 ]; then
  echo "== Fuzzing every file format for ${seconds} s each"
  timed "fuzzing" env KS_FUZZ_SECONDS="$seconds" KS_JOBS="$jobs" ./scripts/fuzz.sh
fi
echo "== All tests passed"
