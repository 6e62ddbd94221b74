#!/usr/bin/env bash
# Installs every Debian 12 package that ChainLab's build, tests, benchmarks and GUI need.
# Safe to run twice (apt-get install is idempotent). Uses sudo only when not root.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git clang clang-tidy clang-format libclang-rt-14-dev
  # core
  libeigen3-dev libboost-dev nlohmann-json3-dev libomp-dev libfftw3-dev libhdf5-dev
  # the CLI's option parser (header-only)
  libcli11-dev
  # GUI and rendering
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev qt6-svg-dev libqcustomplot-dev libqcustomplot2.1-qt6
  libgl-dev libegl-dev libegl-mesa0 libosmesa6-dev libglx-mesa0 libgl1-mesa-dri fonts-dejavu-core
  # MPI: the CLI's plugin for sweeps and maps over mpirun ranks, and its tests
  libopenmpi-dev openmpi-bin
  # Python module and its tests
  pybind11-dev python3-dev python3-numpy python3-pytest python3-h5py
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev libgsl-dev libsundials-dev xvfb xauth desktop-file-utils appstream help2man
  file dpkg-dev
)

if [[ $(id -u) -eq 0 ]]; then sudo=(); else sudo=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${packages[@]}"
