#!/usr/bin/env bash
# Quick start 2: installs missing Debian packages, builds, and runs every test:
# the sanitizer build (address + undefined), the pipeline and scene-file fuzzers
# for a bounded time each (when clang is there), then the full suite of the main build.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
fuzz_seconds=${BCSE_FUZZ_SECONDS:-30}
jobs=${BCSE_JOBS:-$(nproc)}
t0=$(date +%s)
stamp() { echo "== [$(( $(date +%s) - t0 ))s] $*"; }

stamp "packages"
bash tools/deps.sh

stamp "build (build/)"
# Line tables only (-g1): CI needs located traces, not full debug info, and -g1 compiles faster.
# Unity batches (CMake's 8 sources per unit) parse the heavy headers once per batch instead of
# once per file: a whole build takes about a fifth less (README, "CI time"). Editing one file then
# recompiles its batch, so a developer's own build directory can leave them off.
unity=-DCMAKE_UNITY_BUILD=ON
bash tools/build.sh build "$unity" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"

# Tests that read ../shared carry the label `shared`. In CI (CI=true) missing data
# fails them; on a clone without it they skip, and this one line names them all.
if [[ ! -d "$root/../shared" ]]; then
  shared_tests=$(ctest --test-dir build -N -L shared | sed -n 's/^ *Test *#[0-9]*: //p' | paste -sd ' ')
  if [[ "${CI:-}" == "true" ]]; then
    stamp "ERROR: $root/../shared not found; CI fails these tests (label shared): ${shared_tests:-none}"
  else
    stamp "WARNING: $root/../shared not found; these tests (label shared) are skipped: ${shared_tests:-none}"
  fi
fi

stamp "sanitizer build (build-asan/)"
bash tools/build.sh build-asan "$unity" -DBCSE_SANITIZE=ON -DBCSE_BUILD_BENCHMARKS=OFF -DBCSE_SLOW_TESTS=OFF
stamp "sanitizer tests"
# The SDK test installs and builds a plugin without sanitizers; the `slow` label
# (whole simulated episodes and scene sweeps, minutes each under ASan) runs in
# the main build below (so the executables holding only slow tests are not even built
# here: BCSE_SLOW_TESTS=OFF). Everything else runs under both sanitizers.
# intercept_tls_get_addr=0: GCC 12's runtime takes a malloc'd dynamic-TLS block (the
# plugins are dlopen'd) for an old glibc header when it happens to sit 16 bytes into a
# page, and LeakSanitizer's tracer then segfaults at exit after a test has passed.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan -LE 'sdk|slow' --output-on-failure -j "$jobs" --no-tests=error

if command -v clang++ >/dev/null; then
  # A framework-only build: scene_fuzz compiles just world/'s scene files (no Embree, no Bullet).
  stamp "fuzz build (build-fuzz/)"
  bash tools/build.sh build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DBCSE_FUZZ=ON -DBCSE_COMPONENTS=framework -DBCSE_BUILD_TESTS=OFF
  # fuzz TARGET SECONDS DICT SEED_FILES...: a finding (crash, leak, timeout) fails CI.
  fuzz() {
    local target=$1 seconds=$2 dict=$3 corpus
    shift 3
    corpus=$(mktemp -d)
    for f in "$@"; do cp "$f" "$corpus/$(echo "$f" | tr / _)"; done
    stamp "fuzz the $target for ${seconds}s"
    local rc=0
    ( cd "$corpus" && "$root/build-fuzz/bin/${target}_fuzz" -max_total_time="$seconds" -timeout=10 \
        -dict="$root/tests/fuzz/$dict" -artifact_prefix="$root/build-fuzz/" "$corpus" ) >"$corpus.log" 2>&1 || rc=$?
    tail -n "$([[ $rc == 0 ]] && echo 2 || echo 80)" "$corpus.log"
    rm -rf "$corpus" "$corpus.log"
    return "$rc"
  }
  fuzz pipeline "$fuzz_seconds" pipeline.dict tests/pipelines/good/*.yaml tests/pipelines/bad/*.yaml
  mapfile -t scene_seeds < <(find scenes world/tests/scenes -name '*.yaml' | sort)
  fuzz scene "${BCSE_SCENE_FUZZ_SECONDS:-20}" scene.dict "${scene_seeds[@]}"
else
  stamp "clang++ not found: fuzzer skipped"
fi

stamp "tests (build/)"
ctest --test-dir build --output-on-failure -j "$jobs" --no-tests=error
stamp "done"
