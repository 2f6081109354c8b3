#!/usr/bin/env bash
# Configures, builds and runs every test (library, program, MeshLab plugin) with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
# Every package the tests need, and MeshLab's headers for the plugin: demo.sh installs the
# program's only, so without this a new user's test run would skip the plugin. Idempotent
# (under a second when everything is there).
bash scripts/setup.sh
# Tests ON explicitly: scripts/demo.sh configures the same build folder without them.
# WERROR: a new warning in our sources fails the run (and CI, which runs this script).
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DFEATURELINES_BUILD_TESTS=ON -DFEATURELINES_WERROR=ON
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
