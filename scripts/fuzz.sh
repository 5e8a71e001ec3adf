#!/usr/bin/env bash
# Builds the fuzz targets with clang in build-fuzz/ and runs them.
#   scripts/fuzz.sh                 each target for the fixed number of runs ctest uses (CI)
#   scripts/fuzz.sh --seconds 600   each target for 600 seconds
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# Line tables only (-g1), as in the sanitizer build: crash reports still name file and line.
CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1" -DMESHPRO_FUZZ=ON \
  -DMESHPRO_BUILD_TESTS=OFF -DMESHPRO_BUILD_BENCHMARKS=OFF > build-fuzz.configure.log 2>&1 || { cat build-fuzz.configure.log; exit 1; }
cmake --build build-fuzz -j"$(nproc)" --target fuzz_off fuzz_ray fuzz_obj fuzz_ply fuzz_stl fuzz_image fuzz_arguments
if [ "${1:-}" = "--seconds" ]; then
  for t in off ray obj ply stl image arguments; do
    bash tests/fuzz/run_target.sh "build-fuzz/tests/fuzz/fuzz_$t" "$t" tests/data --seconds "${2:-60}"
  done
else
  cd build-fuzz && ctest --output-on-failure -j"$(nproc)"
fi
