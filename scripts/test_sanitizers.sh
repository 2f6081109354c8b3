#!/usr/bin/env bash
# Builds the library, the program and the Catch2 tests with AddressSanitizer and
# UndefinedBehaviorSanitizer in build-asan/ (RelWithDebInfo, MeshLab plugin and benchmarks
# off) and runs the whole ctest suite there: any sanitizer report fails the run.
# CI runs it after scripts/test.sh (.ci/run); extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DFEATURELINES_BUILD_PLUGIN=OFF -DFEATURELINES_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build build-asan -j"$(nproc)"
# halt_on_error: the first report ends the test with a non-zero status. Leak checking stays
# on (the default); OpenMP's runtime keeps its thread pool, which LeakSanitizer does not
# count as a leak.
export ASAN_OPTIONS="halt_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# The packaging tests (package.*: install, a consumer project, cpack) are about the
# installed files, which scripts/test.sh checks; a consumer built without the sanitizers
# cannot link the instrumented library, so they are left out here.
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -E '^package\.' "$@"
