#!/usr/bin/env bash
# Sets up (packages, Release build) and runs the whole test suite, then
# builds it again under AddressSanitizer + UndefinedBehaviorSanitizer and
# runs it there too (skip that with GRAINLOG_SKIP_SANITIZERS=1).
#   scripts/test.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
jobs=$(nproc 2>/dev/null || echo 2)
scripts/setup.sh
ctest --test-dir build --output-on-failure -j "$jobs"
if [ "${GRAINLOG_SKIP_SANITIZERS:-0}" != 1 ]; then
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRAINLOG_SANITIZE=ON -DGRAINLOG_BUILD_BENCH=OFF
  cmake --build build-sanitize -j "$jobs"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-sanitize --output-on-failure -j "$jobs"
fi
