#!/usr/bin/env bash
# Installs every Debian package that meshpro's build, tests, benchmarks and viewer need.
# Run as root (or with sudo available). Idempotent: quiet when everything is already there.
set -euo pipefail

packages=(
  # toolchain and test framework
  build-essential cmake pkg-config googletest libgtest-dev libbenchmark-dev
  # exact kernel
  libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libboost-dev
  # voxel path (Debian's FindOpenVDB module needs boost-iostreams)
  libopenvdb-dev libtbb-dev libboost-iostreams-dev libblosc-dev zlib1g-dev
  # parsing and images
  libfast-float-dev libstb-dev
  # viewer and its headless tests
  libglfw3-dev libepoxy-dev libimgui-dev xvfb xauth libgl1-mesa-dri
  # reference implementation for tests and benchmarks
  libopenmesh-dev
  # fuzzing (libFuzzer) and sanitizers
  clang libclang-rt-14-dev
  # the format check of every source file (scripts/check-format.sh)
  clang-format-14
  # timing of whole processes in benchmarks
  time
  # scripts/batch.sh's engine
  parallel
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

as_root=()
[ "$(id -u)" -ne 0 ] && as_root=(sudo)
echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# Package lists may be missing on a fresh machine; refresh them if a package is unknown.
if ! apt-cache show "${missing[@]}" >/dev/null 2>&1 || [ -z "$(ls -A /var/lib/apt/lists 2>/dev/null | grep -v lock)" ]; then
  "${as_root[@]}" apt-get update -qq
fi
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
