#!/usr/bin/env bash
# A new user's first command: installs what the program needs (not MeshLab, whose sources
# only the plugin build fetches), builds the program, and extracts the feature lines of a
# bundled sample, printing the paper's Tables 1 and 2.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --program
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DFEATURELINES_BUILD_TESTS=OFF > /dev/null
cmake --build build -j"$(nproc)" --target featurelines_cli
mkdir -p out
sample=${1:-samples/stepped_block.ply}
build/apps/featurelines "$sample" -o out/lines.obj --report
echo "demo: feature lines of $sample written to out/lines.obj"
