#!/bin/sh
# The soak (docs/RELIABILITY.md): the desktop program under Xvfb drives itself for SECONDS on a
# library (kinesphere --soak): the sliders sweep every frame, the dance is composed anew every
# 3 s, the project saved every 10 s and reopened every minute, a glTF exported every 2 minutes.
# It prints the program's report: frame time p50/p99, GL errors, failed steps, and resident
# memory and file descriptors after the first minute against the end (targets: memory grows by
# at most 5 %, descriptors not at all); the samples (one a second) are left in a CSV.
#   usage: benchmarks/soak.sh [LIBRARY] [SECONDS]
#   LIBRARY  BVH folder or files (default ../shared/mocap/bandai1), SECONDS (default 600)
#   KS_APP   the program (default build/release/app/kinesphere, as scripts/run.sh builds it)
set -eu
cd "$(dirname "$0")/.."
library="${1:-../shared/mocap/bandai1}"
seconds="${2:-600}"
app="${KS_APP:-build/release/app/kinesphere}"
if [ ! -e "$library" ]; then
  echo "soak: no library at $library: nothing to run"
  exit 0
fi
[ -x "$app" ] || { echo "soak: $app is not built (scripts/run.sh builds it)"; exit 1; }
folder=$(mktemp -d /tmp/kinesphere-soak.XXXXXX)
echo "soak: $seconds s on $library, files in $folder"
status=0
xvfb-run -a -s "-screen 0 1280x720x24" "$app" "$library" --soak "$seconds" \
  --soak-folder "$folder" 2>"$folder/stderr.txt" || status=$?
grep '^soak:' "$folder/stderr.txt" || tail -20 "$folder/stderr.txt"
echo "soak: samples in $folder/samples.csv (program exit code $status)"
exit "$status"
