#!/usr/bin/env bash
# Builds the VTK-free core (Filters/Core) and its GoogleTest suite
# (Testing/Core) with AddressSanitizer + UndefinedBehaviorSanitizer through
# the standalone project Testing/Sanitizers, and runs every test; then the
# tests of the threads (Batch.*, but the real meshes, BothStartsAtOnce.* and TakeBack.*) with
# ThreadSanitizer, in <build dir>-thread. Any
# sanitizer report aborts its test, so the script fails on it. Needs only
# cmake, g++ and libgtest-dev (no VTK, no ParaView).
# Overrides: SURFACEGEODESICS_SANITIZER_BUILD_DIR (default build-sanitizers/),
# SURFACEGEODESICS_JOBS (default 2); GEODESIC_FUZZ_CASES etc. reach the fuzz test.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SURFACEGEODESICS_SANITIZER_BUILD_DIR:-$root/build-sanitizers}"
jobs="${SURFACEGEODESICS_JOBS:-2}"

for tool in cmake g++; do
  command -v "$tool" >/dev/null || { echo "run-sanitizers: $tool is missing" >&2; exit 1; }
done
if [ ! -e /usr/include/gtest/gtest.h ] && [ ! -e /usr/local/include/gtest/gtest.h ]; then
  echo "run-sanitizers: GoogleTest headers missing (apt-get install libgtest-dev)" >&2
  exit 1
fi

# halt_on_error is the default for ASan; leaks and stack-use-after-return
# are checked too. UBSan prints a stack trace with each report.
asan_defaults=detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1
export ASAN_OPTIONS="${ASAN_OPTIONS:-$asan_defaults}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

echo "== Sanitizer build (ASan + UBSan): $build"
cmake -S "$root/Testing/Sanitizers" -B "$build" -DCMAKE_CXX_COMPILER=g++
cmake --build "$build" -j "$jobs"
status=0
(cd "$build" && ctest --output-on-failure -j "$jobs") || status=1

echo "== ThreadSanitizer build: $build-thread"
cmake -S "$root/Testing/Sanitizers" -B "$build-thread" -DCMAKE_CXX_COMPILER=g++ \
  -DSURFACEGEODESICS_SANITIZE=thread
cmake --build "$build-thread" -j "$jobs" --target geodesic_core_tests
TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1}" "$build-thread/core-tests/geodesic_core_tests" \
  --gtest_filter='Batch.*:BothStartsAtOnce.*:TakeBack.*:-Batch.RealMeshes*' || status=1
if [ "$status" -ne 0 ]; then
  echo "run-sanitizers: some tests FAILED (or a sanitizer reported an error)" >&2
else
  echo "run-sanitizers: all core tests passed under ASan + UBSan, the batch's threads under TSan"
fi
exit "$status"
