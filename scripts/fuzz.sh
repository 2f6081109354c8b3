#!/usr/bin/env bash
# Builds the libFuzzer harnesses of the point-cloud readers (clang, ASan + UBSan) and runs
# each for SECONDS, one fuzzer process at a time.
#   usage: scripts/fuzz.sh [SECONDS] [READER...]      readers: ply off obj text las (default all)
# Seeds and kept reproducers: tests/data/fuzz/<reader>/ (ctest reads them too, without clang).
# The growing corpus and any crash, leak, timeout or out-of-memory input: build-fuzz/.
# Exit status 1 if a fuzzer found something (its artifact path is printed).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
readers=("$@")
[ ${#readers[@]} -eq 0 ] && readers=(ply off obj text las)
build=${FUZZ_BUILD_DIR:-build-fuzz}
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ is needed (apt install clang)" >&2; exit 2; }

CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DFEATURELINES_BUILD_TESTS=OFF -DFEATURELINES_BUILD_APPS=OFF -DFEATURELINES_BUILD_BENCH=OFF \
  -DFEATURELINES_BUILD_PLUGIN=OFF -DFEATURELINES_BUILD_FUZZERS=ON >/dev/null
targets=()
for r in "${readers[@]}"; do targets+=("fuzz_$r"); done
cmake --build "$build" -j2 --target "${targets[@]}"

status=0
for r in "${readers[@]}"; do
  corpus="$build/corpus/$r"
  artifacts="$build/artifacts/$r"
  mkdir -p "$corpus" "$artifacts"
  echo "== fuzz_$r for ${seconds}s (corpus $corpus)"
  # -timeout: one input may take 5 s at most (a hang is a find); -rss_limit_mb: a reader
  # must never need 2 GB for an input of at most 64 KiB.
  if ! "$build/tests/fuzz/fuzz_$r" "$corpus" "tests/data/fuzz/$r" \
      -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -max_len=65536 \
      -artifact_prefix="$artifacts/" -print_final_stats=1 2>"$build/fuzz_$r.log"; then
    status=1
    echo "fuzz_$r found an input that fails; see $build/fuzz_$r.log and $artifacts/" >&2
  fi
  grep -E "^stat::(number_of_executed_units|peak_rss_mb)|^#[0-9]+ *DONE" "$build/fuzz_$r.log" || true
  tail -n 1 "$build/fuzz_$r.log" | grep -q "Done" || true
done
exit $status
