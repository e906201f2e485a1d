#!/usr/bin/env bash
# Installs, with apt-get, only the Debian 12 packages Polyp needs that are missing.
# Idempotent: when everything is present it touches nothing and needs no network.
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build ccache clang-format pkg-config
  # the fuzz targets: clang with libFuzzer and its OpenMP runtime
  clang libclang-rt-14-dev libomp-dev
  # libraries (docs/architecture.md, "Build facts")
  qt6-base-dev libvtk9-dev libcgal-dev libeigen3-dev libopenmesh-dev
  libgtest-dev libgmock-dev libbenchmark-dev libtinygltf-dev nlohmann-json3-dev libassimp-dev
  # compressed glTF in: Draco and meshopt decoders (and gltfpack, which made the meshopt fixtures)
  libdraco-dev libmeshoptimizer-dev gltfpack
  # headless GUI tests: X server and Mesa's software OpenGL
  xvfb xauth libgl1-mesa-dri
  # real X input for the GUI tests that draw as a person does (press, move, release)
  xdotool
  # Node.js runs the Khronos glTF validator and three.js in the glTF tests (npm below)
  nodejs
  # Blender, headless, imports Polyp's glTF exports in the tests and made tests/fixtures/rigs
  # (its glTF add-on needs NumPy)
  blender python3-numpy
  # video renders: polyp-cli render … -o loop.mp4|.gif and File → Render Loop… encode with ffmpeg
  ffmpeg
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed$'; then
    missing+=("$p")
  fi
done

# Debian's npm is a package of its own; other Node.js builds bring the command with them.
command -v npm >/dev/null || missing+=(npm)

if [ ${#missing[@]} -eq 0 ]; then
  echo "deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "deps: installing ${missing[*]}"
sudo=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "deps: run as root or install sudo" >&2; exit 1; }
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq "${missing[@]}"
