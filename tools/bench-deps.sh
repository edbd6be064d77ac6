#!/usr/bin/env bash
# Installs what the benchmarks compare against, beyond tools/deps.sh: Open3D
# 0.16 (VoxelBlockGrid, the TSDF peer of bench_mapping). Not part of the quick
# start or CI: without it the Open3D cases are simply not built.
set -euo pipefail
PKGS=(libopen3d-dev)
source "$(dirname "${BASH_SOURCE[0]}")/lib/apt_install.sh"
apt_install_missing bench-deps.sh "${PKGS[@]}"
