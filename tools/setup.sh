#!/usr/bin/env bash
# Quick start 1: installs missing Debian packages, builds into build/, and runs
# the main job on the built-in default scene. Extra arguments go to `bcse run`.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/tools/deps.sh"
bash "$root/tools/build.sh" "$root/build"
echo "== bcse run (main job)" >&2
cd "$root"
exec "$root/build/bin/bcse" run --out "$root/runs/main" "$@"
