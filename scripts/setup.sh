#!/usr/bin/env bash
# Installs the Debian packages SpatialLiDAR Studio needs (only what is missing) and
# configures + builds the project into build/. Safe to run again.
#   scripts/setup.sh            # packages + release build
#   SL_BUILD_DIR=dir scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  cmake ninja-build g++ pkg-config python3
  libeigen3-dev nlohmann-json3-dev libcli11-dev libgtest-dev libbenchmark-dev
  libtorch-dev libopenblas0-pthread          # the network; OpenBLAS or libtorch runs ~10x slower
  libpcl-dev libvtk9-dev                       # PCD I/O + kd-trees, .vtp export
  libimgui-dev libglfw3-dev libosmesa6-dev libgl-dev libspng-dev fonts-dejavu-core
  libcairo2-dev poppler-utils                  # SVG / PDF figures; pdftoppm for their golden test
  xvfb xdotool imagemagick x11-utils           # GUI tests: a real window, real input, a screenshot
  python3-matplotlib                           # the figure benchmark's peer
  python3-numpy python3-jsonschema             # the trace example (examples/), the trace schema test
  clang libclang-rt-14-dev                     # libFuzzer + sanitizers
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi

BUILD_DIR=${SL_BUILD_DIR:-build}
JOBS=${SL_JOBS:-$(nproc)}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release ${SL_CMAKE_ARGS:-} >/dev/null
ninja -C "$BUILD_DIR" -j "$JOBS"
