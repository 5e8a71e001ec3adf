#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (in
# build-sanitize/), benchmarks and the viewer excluded (Mesa's and X11's own allocations would
# drown the leak checker, and the build must fit CI's time): run by .ci/run after the normal
# test command. Line tables only (-g1): the reports still name file and line, and full debug
# information doubled the build of the exact-kernel files. UBSan leaves out five checks
# (CMakeLists.txt says which and why): with them, GCC took more than twice as long on the
# exact-kernel and OpenVDB files.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DMESHPRO_SANITIZE=ON -DMESHPRO_BUILD_BENCHMARKS=OFF -DMESHPRO_BUILD_VIEWER=OFF > build-sanitize.configure.log 2>&1 || { cat build-sanitize.configure.log; exit 1; }
cmake --build build-sanitize -j"$(nproc)"
cd build-sanitize
# halt_on_error: any report fails the test that triggered it.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# Run in the normal test command only, to keep CI within its time: the slowest exact-kernel
# tests (seconds in release, many minutes under the sanitizers), and the voxel tests that spend
# their time inside OpenVDB's rasterizer on large grids. The voxel path's own code (adapter, winding
# number, extraction, CLI) is still covered here by the level-set, remesh and command-line tests.
# The sweep (every operation on every shipped mesh, 2,500 meshpro processes) and meshstress's 100
# cases (400 exact booleans) run in the normal test command: instrumented, they would take most of
# CI's time.
ctest --output-on-failure -j"$(nproc)" \
  -E "Sweep\.|^meshstress$|BooleanStress.HundredRandomTinyRotationsAndOffsets|BooleanStress.SphereWith|BooleanPairs\.|SnapRounding.Mends|FillHoles.HolesOfThreeToAThousandBoundaryVertices|VoxelBoolean\.|VoxelOffset\.|VoxelRemesh.ClosesABrokenScan|VoxelPipeline.OffsetAndRemesh"
