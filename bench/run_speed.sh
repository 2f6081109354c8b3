#!/bin/sh
# The speed and scale benchmark (issue 5): builds the CLI and bench/speed.cpp in Release in
# build-speed/, samples fandisk at 10k, 100k, 1M and 4M points into build-speed/speed_scratch
# (kept between runs), times the whole command on each with 2 threads, compares with CGAL's
# compute_vcm at 100k, measures the peak memory of one run at 10M points and writes
# bench/results/speed.md (about 3 minutes; 5 more the first time, sampling the clouds). Run
# it on an otherwise idle machine.
# Extra arguments go to featurelines_speed (e.g. --sizes 10000,100000 --repeats 1).
set -e
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-speed"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DFEATURELINES_BUILD_PLUGIN=OFF >/dev/null
cmake --build "$build" -j2 --target featurelines_cli featurelines_speed
uptime
"$build/bench/featurelines_speed" --cli "$build/apps/featurelines" \
  --scratch "$build/speed_scratch" --out "$root/bench/results/speed.md" --threads 2 "$@"
