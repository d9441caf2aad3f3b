#!/usr/bin/env bash
# ZooWorld setup: installs every Debian (and npm) package the project needs, skipping what is present,
# and extracts the zoo meshes used by the examples and tests. Idempotent; run as root (or with sudo).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git ccache
  # core
  libeigen3-dev libopenmesh-dev libassimp-dev libtinygltf-dev nlohmann-json3-dev zlib1g-dev libembree-dev
  # surface ARAP's CHOLMOD solver (supernodal, OpenBLAS)
  libsuitesparse-dev libopenblas-dev
  # tests and benchmarks; clang + libclang-rt (libFuzzer) + libomp for the fuzz targets (tests/fuzz);
  # clang-format for CI's formatting check (scripts/check_format.sh)
  clang libclang-rt-14-dev libomp-14-dev clang-format libgtest-dev libgmock-dev libbenchmark-dev libcgal-dev libcgal-demo
  # (libcgal-dev is also the core's: the automatic skeleton's curve skeleton)
  # editor
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libgl-dev libgl1-mesa-dri libglx-mesa0
  # headless GUI tests, screenshots (imagemagick: montage for the README's contact sheets)
  xvfb xauth imagemagick
  # interop tests: Blender imports what we export, Khronos validator via npm
  blender python3-numpy
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
# Node.js + npm for the glTF validator: any node/npm on PATH will do (some machines ship NodeSource's nodejs,
# which bundles npm and conflicts with Debian's npm package).
if ! command -v npm >/dev/null 2>&1 || ! command -v node >/dev/null 2>&1; then
  missing+=(nodejs npm)
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all Debian packages present"
fi

# Khronos glTF validator (npm), installed into the project's tools folder (ignored by git).
if [ ! -x "$here/tools/node_modules/.bin/gltf-validator" ] && [ ! -f "$here/tools/node_modules/gltf-validator/package.json" ]; then
  echo "setup: installing npm gltf-validator"
  mkdir -p "$here/tools"
  (cd "$here/tools" && npm install --silent --no-audit --no-fund gltf-validator >/dev/null)
fi

# Zoo meshes from libcgal-demo.
bash "$here/examples/fetch_zoo.sh"
