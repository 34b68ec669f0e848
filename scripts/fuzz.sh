#!/bin/sh
# Builds the libFuzzer targets of tests/fuzz (clang, AddressSanitizer + UndefinedBehaviorSanitizer)
# and fuzzes each for KS_FUZZ_SECONDS, starting from its seeds (tests/data/seeds/FORMAT) and the
# inputs that once broke it (tests/data/bad/FORMAT; the BVH ones lie in tests/data/bad itself).
# On a finding it prints the end of the fuzzer's log and exits 1; the input that broke the
# product is left in build/fuzz/ (fix the product, then add the input to tests/data/bad/FORMAT,
# which the normal suite runs through the same target). The last lines give each target's
# executions and the total.
#   KS_FUZZ_SECONDS  seconds per target (default 10)
#   KS_FUZZ_TARGETS  the targets to fuzz (default: all, in the order below)
#   KS_JOBS          build parallelism (default: number of cores)
#   KS_FUZZ_BUILD    the build folder (default build/fuzz)
#   KS_FUZZ_SEED     libFuzzer's random seed (default 1, so that CI tries the same inputs on
#                    every run; set another for a long run)
set -eu
cd "$(dirname "$0")/.."
seconds="${KS_FUZZ_SECONDS:-10}"
targets="${KS_FUZZ_TARGETS:-bvh project analysis_cache plan joint_map label_rule label_csv \
label_distances audio}"
jobs="${KS_JOBS:-$(nproc)}"
dir="${KS_FUZZ_BUILD:-build/fuzz}"
seed="${KS_FUZZ_SEED:-1}"

CC=clang CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DKS_FUZZ=ON \
  -DKS_BUILD_APP=OFF -DKS_BUILD_TESTS=OFF -DCMAKE_UNITY_BUILD=ON \
  -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 >/dev/null
start=$(date +%s)
cmake --build "$dir" -j "$jobs" --target ks_fuzzers
echo "-- build $dir: $(($(date +%s) - start)) s"

total=0
summary=""
for target in $targets; do
  corpus="$dir/corpus/$target"  # what the fuzzer adds stays for the next run
  mkdir -p "$corpus"
  inputs="tests/data/seeds/$target"
  [ -d "tests/data/bad/$target" ] && inputs="$inputs tests/data/bad/$target"
  [ "$target" = bvh ] && cp tests/data/bad/*.bvh "$corpus"/
  log="$dir/$target.log"
  # Inputs up to 64 kB (the seeds are smaller); 10 s for one input is a hang; 2 GB of memory
  # (the longest track the reader allows is 700 MB of samples, about 1 GB while its buffer grows)
  # is a leak or a bomb.
  # shellcheck disable=SC2086
  if ! "$dir/tests/fuzz/${target}_fuzzer" -max_total_time="$seconds" -max_len=65536 \
    -timeout=10 -rss_limit_mb=2048 -seed="$seed" -print_final_stats=1 -artifact_prefix="$dir/$target-" \
    "$corpus" $inputs >"$log" 2>&1; then
    tail -40 "$log"
    echo "fuzzing $target found a failure: the input is $dir/$target-* (log: $log)"
    exit 1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  total=$((total + ${runs:-0}))
  summary="$summary$(printf '%-16s %10s executions in %s s' "$target" "${runs:-0}" "$seconds")
"
done
printf '%s' "$summary"
echo "-- fuzzing: $total executions in all, no finding"
