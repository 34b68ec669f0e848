#!/bin/sh
# Installs every Debian package Kinesphere needs to build, test and run.
# Idempotent: installs only what is missing. Needs root (or sudo).
set -eu

PACKAGES="
  cmake ninja-build g++ pkg-config
  libglfw3-dev libimgui-dev libglm-dev libeigen3-dev
  libtinygltf-dev nlohmann-json3-dev doctest-dev python3-glad
  assimp-testmodels assimp-utils
  xvfb xauth libgl1-mesa-dri
  clang libclang-rt-14-dev

"

missing=""
for p in $PACKAGES; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done

if [ -n "$missing" ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "setup: installing$missing"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends $missing
fi
