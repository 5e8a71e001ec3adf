#!/usr/bin/env bash
# The main job on a mesh the repository ships: set up, build, then read Keenan Crane's Spot (CC0),
# report on it, rotate it, subdivide it, smooth it with the feature-preserving filter, decimate it
# back to half its original size, compute normals and curvature, report again, and write a PLY.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh > build.log 2>&1 || { tail -50 build.log; echo "demo: build failed (full log: build.log)"; exit 1; }
input=tests/data/meshes/real/clean/spot.obj
output=build/demo/spot_processed.ply
mkdir -p build/demo
set -x
./build/meshpro "$input" "$output" -v -info -rotate 0.785398 0 0 0 0 1 0 -loop -smoothbilateral -simplify 0.125 -analyze -info
{ set +x; } 2>/dev/null
echo "demo: read $input, rotated it 45 degrees about y, Loop-subdivided it (x4 faces), bilateral-smoothed it,"
echo "      simplified it to 1/8 (half the original face count), and computed normals and curvature"
echo "demo: output written to $output ($(stat -c %s "$output") bytes)"
