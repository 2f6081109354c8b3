#!/bin/sh
# Issue 5's "identical output with 1 or 2 threads" on the quality benchmark's clouds: our
# lines of all 58 clouds (14 cases x 4 noise levels, fandisk at 5k and 100k) with
# --threads 1 and with --threads 2, compared byte for byte. About half a minute; exit status 0
# when every OBJ is identical. The OBJs are kept in build-bench/threads_check/.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
work="${FEATURELINES_BENCH_BUILD:-$root/build-bench}/threads_check"
rm -rf "$work"
for t in 1 2; do
  "$root/bench/run_quality.sh" --peers none --threads "$t" --lines-dir "$work/threads_$t" \
    > "$work.log.$t" 2>&1 || { cat "$work.log.$t"; exit 1; }
done
count=$(ls "$work/threads_1" | wc -l)
if diff -r "$work/threads_1" "$work/threads_2" > /dev/null; then
  echo "threads check: all $count OBJ files identical with 1 and 2 threads"
else
  diff -rq "$work/threads_1" "$work/threads_2"
  echo "threads check: outputs differ between 1 and 2 threads" >&2
  exit 1
fi
