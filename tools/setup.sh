#!/usr/bin/env bash
# Quick start 1: installs missing Debian packages, builds into build/, and runs
# the main job on the built-in default scene. Extra arguments go to `bcse run`.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/tools/deps.sh"
bash "$root/tools/build.sh" "$root/build"
echo "== bcse run (main job)" >&2
cd "$root"
# Exit 1 means the job ran and some episode failed (a result, recorded in
# runs/main); only a usage or input error (2) fails the quick start.
rc=0
"$root/build/bin/bcse" run --out "$root/runs/main" "$@" || rc=$?
if [[ $rc -eq 1 ]]; then
  echo "(some episodes failed; their causes are above and in runs/main/run.json)" >&2
  rc=0
fi
exit $rc
