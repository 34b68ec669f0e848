#!/bin/sh
# Installs every Debian package Kinesphere needs to build, test and run, and the pinned npm
# packages of the glTF tests. gunroar-data brings the recorded music the audio tests use (Kenta
# Cho's game music, BSD licence). Idempotent: installs only what is missing. Needs root (or sudo).
set -eu

PACKAGES="
  cmake ninja-build g++ pkg-config
  libglfw3-dev libimgui-dev libglm-dev libeigen3-dev
  libtinygltf-dev nlohmann-json3-dev doctest-dev python3-glad
  libsndfile1-dev libaubio-dev gunroar-data portaudio19-dev libasound2-dev libjack-jackd2-dev
  assimp-testmodels assimp-utils
  xvfb xauth libgl1-mesa-dri xdotool
  clang libclang-rt-14-dev
"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"

missing=""
for p in $PACKAGES; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
# Node.js and npm (the image may have them from elsewhere: only install when absent).
command -v node >/dev/null 2>&1 || missing="$missing nodejs"
command -v npm >/dev/null 2>&1 || missing="$missing npm"

if [ -n "$missing" ]; then
  echo "setup: installing$missing"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends $missing
fi

# npm packages of the glTF interop tests (glTF-Validator, three.js): exactly the versions in
# tests/gltf/package-lock.json, skipped when node_modules already holds them (a copy of the
# lock file marks a finished install).
gltf_dir="$(dirname "$0")/../tests/gltf"
if ! cmp -s "$gltf_dir/package-lock.json" "$gltf_dir/node_modules/.kinesphere-lock"; then
  echo "setup: npm ci in tests/gltf"
  (cd "$gltf_dir" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$gltf_dir/package-lock.json" "$gltf_dir/node_modules/.kinesphere-lock"
fi
