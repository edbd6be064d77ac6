#!/usr/bin/env bash
# Installs the Debian 12 packages BeyondCSe needs, only those that are missing.
# Runs as root, or through sudo when it is there.
set -euo pipefail

PKGS=(
  # toolchain
  build-essential cmake ninja-build pkg-config git ca-certificates
  # core
  libyaml-cpp-dev libspdlog-dev libfmt-dev libcli11-dev nlohmann-json3-dev
  libeigen3-dev libstb-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # simulated world and robot
  libembree-dev libtbb-dev libbullet-dev liburdfdom-dev liborocos-kdl-dev libassimp-dev
  # mapping backends
  liboctomap-dev
  # MLLM client
  libcpp-httplib-dev libssl-dev
  # images and point tracking (inside the plugins that need them)
  libopencv-dev
  # grasp_generator.antipodal: clouds, neighbourhoods, normals (only inside its sampler.cpp)
  libpcl-dev
  # grasp_generator.antipodal's episode picture: PNG deflate
  zlib1g-dev
  # bcse bench: plots, and the test that renders its index.html
  python3-matplotlib chromium
)
# clang only for the fuzz target; optional elsewhere but installed in CI so the fuzzer runs
if [[ "${BCSE_WITH_CLANG:-1}" == 1 ]]; then PKGS+=(clang libclang-rt-14-dev); fi

source "$(dirname "${BASH_SOURCE[0]}")/lib/apt_install.sh"
apt_install_missing deps.sh "${PKGS[@]}"
