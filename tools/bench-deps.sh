#!/usr/bin/env bash
# Installs what the benchmarks compare against, beyond tools/deps.sh: Open3D
# 0.16 (VoxelBlockGrid, the TSDF peer of bench_mapping). Not part of the quick
# start or CI: without it the Open3D cases are simply not built.
set -euo pipefail
PKGS=(libopen3d-dev)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0
SUDO=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "bench-deps.sh: need root or sudo to install: ${missing[*]}" >&2; exit 2; }
  SUDO=sudo
fi
echo "bench-deps.sh: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
