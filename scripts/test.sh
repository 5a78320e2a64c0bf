#!/usr/bin/env bash
# Sets up (packages, Release build) and runs the whole test suite, then
# builds it again under AddressSanitizer + UndefinedBehaviorSanitizer and
# runs it there too, runs the engine's threaded tests under
# ThreadSanitizer, checks the naming rules (.clang-tidy) and that builds for
# plain x86-64 (and x86-64-v3 on AVX-512) and the scalar pair kernel write
# the same log as the main build, then fuzzes the log
# reader with libFuzzer (clang) for GRAINLOG_FUZZ_SECONDS (30). GRAINLOG_SKIP_SANITIZERS=1 skips the extras.
# At the end (also after a failure) it prints each phase's wall time and the
# ten costliest tests of each ctest suite, from ctest's own log.
#   scripts/test.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
jobs=$(nproc 2>/dev/null || echo 2)

phase_report=()
phase_name=
phase_start=$SECONDS
phase() {  # NAME: ends the phase under way (its time kept) and starts NAME
  [ -z "$phase_name" ] || phase_report+=("$(printf '%6d s  %s' $((SECONDS - phase_start)) "$phase_name")")
  phase_name=$1
  phase_start=$SECONDS
}
report() {
  phase ""
  echo "test.sh: phase times (wall, $jobs cores)"
  printf '  %s\n' "${phase_report[@]}"
  printf '%6d s  in all\n' "$SECONDS"
  for b in build build-sanitize build-tsan; do
    [ -f "$b/Testing/Temporary/LastTest.log" ] || continue
    echo "test.sh: the costliest tests of $b"
    scripts/costliest_tests.sh "$b" 10 | sed 's/^/  /'
  done
}
# The report never changes the command's exit status.
trap 'status=$?; report || true; exit "$status"' EXIT

phase "set-up and Release build"
# clang for the fuzzer, clang-tidy for the naming rules (setup.sh installs
# what ctest's Python tests need).
GRAINLOG_EXTRA_PACKAGES="clang libclang-rt-dev clang-tidy ${GRAINLOG_EXTRA_PACKAGES:-}" \
  scripts/setup.sh
phase "Release suite"
ctest --test-dir build --output-on-failure -j "$jobs"
if [ "${GRAINLOG_SKIP_SANITIZERS:-0}" != 1 ]; then
  # The suite again under the sanitizers. The logs its command-line tests
  # only read, and the runs beneath the campaign tests, come from the
  # Release build's engine (the same bits: Fixtures.ThisBuildsEngineWritesThem).
  # Line tables only (-g1): the sanitizers' reports name file and line, and
  # the heaviest sources compile a quarter faster than with -g.
  debug_flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG")
  phase "sanitizer build"
  cmake -S . -B build-sanitize "${debug_flags[@]}" -DGRAINLOG_SANITIZE=ON -DGRAINLOG_VALIDATE=ON \
    -DGRAINLOG_BUILD_BENCH=OFF -DGRAINLOG_FIXTURE_PROGRAMS_DIR="$root/build"
  cmake --build build-sanitize -j "$jobs"
  phase "sanitizer suite"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 LSAN_OPTIONS="suppressions=$root/tests/lsan.supp" \
    ctest --test-dir build-sanitize --output-on-failure -j "$jobs"

  phase "ThreadSanitizer build and tests"
  # The step's own threads under ThreadSanitizer: the team, and the passes
  # whose work it shares out (any thread count, any shares, the same bits),
  # FIRE's steering among them.
  cmake -S . -B build-tsan "${debug_flags[@]}" -DCMAKE_CXX_FLAGS=-fsanitize=thread \
    -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread -DGRAINLOG_BUILD_BENCH=OFF
  cmake --build build-tsan --target grainlog_tests -j "$jobs"
  TSAN_OPTIONS=halt_on_error=1 ctest --test-dir build-tsan --output-on-failure -j "$jobs" \
    -R '^((ThreadTeam|WorkSplit|ParallelPass|Determinism|ReducedModels|VectorPairs)\.|FireSteering\.SameBits)'

  phase "naming rules"
  scripts/check_naming.sh build

  # The same bits on any instruction set and either pair kernel: grainlog-sim
  # built for plain x86-64 (SSE2, the vector kernel two lanes wide) and, on a
  # machine with AVX-512 (where the main build is x86-64-v4, eight lanes),
  # for x86-64-v3 (AVX2, four lanes) writes the main build's stream, and so
  # does the scalar pair kernel, in both arithmetics, through the
  # preparation and into the frictional biaxial test.
  phase "instruction-set builds and checks"
  isa_builds="build-x86-64"
  cmake -S . -B build-x86-64 -DGRAINLOG_X86_64_V3=OFF -DGRAINLOG_BUILD_TESTS=OFF -DGRAINLOG_BUILD_BENCH=OFF
  cmake --build build-x86-64 --target grainlog-sim -j "$jobs"
  if grep -qw avx512f /proc/cpuinfo; then
    isa_builds="$isa_builds build-x86-64-v3"
    cmake -S . -B build-x86-64-v3 -DGRAINLOG_X86_64_V4=OFF -DGRAINLOG_BUILD_TESTS=OFF -DGRAINLOG_BUILD_BENCH=OFF
    cmake --build build-x86-64-v3 --target grainlog-sim -j "$jobs"
  fi
  # The third scene is the fast preparation (FIRE's steering) and a loading
  # schedule, in double.
  isa_run() {  # BUILD SCENE KERNEL
    local keys="--numerics.precision=$2"
    [[ $2 == steered ]] && keys="--prepare.fire_alpha=0.001 --biaxial.early_dsigma1=4e-5 --biaxial.early_until_tau=1"
    # shellcheck disable=SC2086
    "$1/bin/grainlog-sim" examples/quick.ini --run.max_steps=360000 $keys \
      --numerics.pair_kernel="$3" --output.dir="$1/isa_check_$2_$3" --overwrite > /dev/null
  }
  for scene in double mixed steered; do
    isa_run build "$scene" vector
    isa_run build "$scene" scalar
    cmp "build/isa_check_${scene}_vector/stream.glog" "build/isa_check_${scene}_scalar/stream.glog"
    for b in $isa_builds; do
      isa_run "$b" "$scene" vector
      cmp "build/isa_check_${scene}_vector/stream.glog" "$b/isa_check_${scene}_vector/stream.glog"
    done
    echo "isa check: $scene, the scalar kernel and the builds $isa_builds write the main build's stream"
  done

  phase "fuzzer build and run"
  # Fuzz the stream reader, seeded with the stream of a small real run.
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRAINLOG_FUZZ=ON
  cmake --build build-fuzz -j "$jobs"
  mkdir -p build-fuzz/corpus
  build/bin/grainlog-sim --grains.count=60 --prepare.phi_initial=0.6 --prepare.inertial_number=0.1 \
    --biaxial.dsigma1=1e-4 --biaxial.stop_tau=1 --output.macro_every=200 --output.dir=build-fuzz/seed_run \
    --overwrite > /dev/null
  cp build-fuzz/seed_run/stream.glog build-fuzz/corpus/seed_run.glog
  (cd build-fuzz && ./tests/fuzz/fuzz_log_reader -max_total_time="${GRAINLOG_FUZZ_SECONDS:-30}" \
    -rss_limit_mb=2048 -print_final_stats=1 corpus)
fi
