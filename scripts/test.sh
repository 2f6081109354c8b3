#!/usr/bin/env bash
# Configures, builds and runs every test (library, program, MeshLab plugin) with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
# Tests ON explicitly: scripts/demo.sh configures the same build folder without them.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DFEATURELINES_BUILD_TESTS=ON
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
