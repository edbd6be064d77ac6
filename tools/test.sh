#!/usr/bin/env bash
# Quick start 2: installs missing Debian packages, builds, and runs every test:
# the sanitizer build (address + undefined), the pipeline-loader fuzzer for a
# bounded time (when clang is there), then the full suite of the main build.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
fuzz_seconds=${BCSE_FUZZ_SECONDS:-60}
jobs=${BCSE_JOBS:-$(nproc)}
t0=$(date +%s)
stamp() { echo "== [$(( $(date +%s) - t0 ))s] $*"; }

stamp "packages"
bash tools/deps.sh

stamp "build (build/)"
# Line tables only (-g1): CI needs located traces, not full debug info, and -g1 compiles faster.
bash tools/build.sh build -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"

stamp "sanitizer build (build-asan/)"
bash tools/build.sh build-asan -DBCSE_SANITIZE=ON -DBCSE_BUILD_BENCHMARKS=OFF
stamp "sanitizer tests"
# The SDK test installs and builds a plugin without sanitizers; the `slow` label
# (whole simulated episodes and scene sweeps, minutes each under ASan) runs in
# the main build below. Everything else runs under both sanitizers.
# intercept_tls_get_addr=0: GCC 12's runtime takes a malloc'd dynamic-TLS block (the
# plugins are dlopen'd) for an old glibc header when it happens to sit 16 bytes into a
# page, and LeakSanitizer's tracer then segfaults at exit after a test has passed.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan -LE 'sdk|slow' --output-on-failure -j "$jobs" --no-tests=error

if command -v clang++ >/dev/null; then
  stamp "fuzz the pipeline loader for ${fuzz_seconds}s"
  bash tools/build.sh build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DBCSE_FUZZ=ON -DBCSE_COMPONENTS=framework -DBCSE_BUILD_TESTS=OFF
  corpus=$(mktemp -d)
  cp tests/pipelines/good/*.yaml tests/pipelines/bad/*.yaml "$corpus"/
  ( cd "$corpus" && "$root/build-fuzz/bin/pipeline_fuzz" -max_total_time="$fuzz_seconds" \
      -dict="$root/tests/fuzz/pipeline.dict" -artifact_prefix="$root/build-fuzz/" "$corpus" 2>&1 | tail -n 2 )
  rm -rf "$corpus"
else
  stamp "clang++ not found: fuzzer skipped"
fi

stamp "tests (build/)"
ctest --test-dir build --output-on-failure -j "$jobs" --no-tests=error
stamp "done"
