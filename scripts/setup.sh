#!/usr/bin/env bash
# Installs the Debian packages poise needs (only those missing), then configures and
# builds poise into build/ (everything, or only the CMake targets given as arguments).
# Safe to run again: apt-get runs only when a package is missing, and CMake rebuilds only
# what changed.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${POISE_BUILD_DIR:-$here/build}"
build_type="${POISE_BUILD_TYPE:-Release}"

packages=(
  build-essential cmake pkg-config
  libmujoco-dev libqhull-dev      # physics (find_package(mujoco) needs qhull)
  libeigen3-dev                   # linear algebra
  libyaml-cpp-dev                 # robot configs
  libcli11-dev                    # command line
  libfmt-dev                      # formatting
  nlohmann-json3-dev              # JSON summaries
  libgtest-dev libgmock-dev       # tests
  libbenchmark-dev                # benchmarks
  coinor-libipopt-dev             # reference QP solver (Ipopt), tests only
  gnuplot-nox                     # plots (PNG) drawn by poise push-sweep and poise plot
  clang                           # libFuzzer and the sanitizer build (scripts/fuzz.sh, sanitize.sh)
  libglfw3-dev                    # poise view: the window (GLFW)
  libegl-dev libgl-dev            # OpenGL and EGL (headless rendering for poise record)
  libgl1-mesa-dri                 # Mesa's drivers, llvmpipe included (rendering without a GPU)
  libpng-dev                      # screenshots and PNG frames
  ffmpeg                          # poise record's MP4 (and ffprobe, used by the tests)
  xvfb xauth                      # a virtual X server: the viewer's tests (xvfb-run)
  python3                         # scripts/make_variants.py (standard library only), the variants test
  python3-dev pybind11-dev        # the Python module (import poise)
  python3-numpy python3-pytest    # its arrays and its tests
  python3-matplotlib              # the Python examples' plots
  libzmq3-dev cppzmq-dev          # poise serve (ZeroMQ)
  libtinyxml2-dev                 # URDF import (poise robot init robot.urdf)
  assimp-utils                    # its COLLADA (.dae) meshes converted to STL
  slurmctld slurmd slurm-client   # studies on Slurm: the single-node Slurm of the tests
  python3-zmq                     # its Python client example and test
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing missing packages: ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then sudo=sudo; else sudo=; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type" ${POISE_CMAKE_ARGS:-} >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$build_dir" -j "$jobs" "${targets[@]}"
