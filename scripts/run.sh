#!/bin/sh
# Installs what is missing, builds Kinesphere (Release) and starts the desktop app. With no
# arguments it opens the default library: Debian's CMU motion capture files.
set -eu
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release
exec build/release/app/kinesphere "$@"
