#!/bin/sh
# The paper's Tables 1 and 2 next to ours with the --paper preset (issue 14): builds
# bench/paper_tables.cpp in Release in build-paper/ and writes bench/results/paper_tables.md
# (a few seconds). Needs ../shared/data (the rocker arm). Run it on an idle machine for the
# times.
set -e
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-paper"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DFEATURELINES_BUILD_PLUGIN=OFF >/dev/null
cmake --build "$build" -j2 --target featurelines_paper_tables
"$build/bench/featurelines_paper_tables" --out "$root/bench/results/paper_tables.md" "$@"
