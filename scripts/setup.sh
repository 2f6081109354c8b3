#!/usr/bin/env bash
# Installs every Debian package the build, the tests, the MeshLab plugin and the benchmarks
# need, and MeshLab's headers for the plugin. Idempotent; run as root (or through sudo).
#
#   scripts/setup.sh             everything (what CI and scripts/test.sh need)
#   scripts/setup.sh --program   only what the library and the program need (scripts/demo.sh):
#                                no MeshLab, no MeshLab sources fetched
set -euo pipefail
cd "$(dirname "$0")/.."

program_only=0
case "${1:-}" in
  --program) program_only=1 ;;
  "") ;;
  *) echo "usage: scripts/setup.sh [--program]" >&2; exit 2 ;;
esac

packages=(
  build-essential cmake pkg-config
  libopenmesh-dev libeigen3-dev libnanoflann-dev          # the library and the program
)
if [ "$program_only" -eq 0 ]; then
  packages+=(
    catch2                                                # the tests
    qtbase5-dev libqt5opengl5-dev libglew-dev meshlab xvfb xauth python3  # the MeshLab plugin and its tests
    libcgal-dev                                           # the benchmark's VCM peer
  )
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi

# MeshLab ships no headers: take them from Debian's source package of the installed build.
# Only where the plugin is built: the program alone needs none of MeshLab.
if [ "$program_only" -eq 0 ] && [ -x scripts/meshlab_headers.sh ]; then
  bash scripts/meshlab_headers.sh
fi
