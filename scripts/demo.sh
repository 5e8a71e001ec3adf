#!/usr/bin/env bash
# The main job on a mesh the repository ships: set up, build, then read Keenan Crane's Spot,
# report on it, rotate and scale it, compute normals and curvature, and write a binary PLY.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh > build.log 2>&1 || { tail -50 build.log; echo "demo: build failed (full log: build.log)"; exit 1; }
input=tests/data/meshes/real/clean/spot.obj
output=build/demo/spot_processed.ply
mkdir -p build/demo
set -x
./build/meshpro "$input" "$output" -v -info -rotate 0.785398 0 0 0 0 1 0 -scale 2 2 2 -analyze -info
{ set +x; } 2>/dev/null
echo "demo: read $input, rotated it by 45 degrees about y, scaled it by 2, computed normals and curvature"
echo "demo: output written to $output ($(stat -c %s "$output") bytes)"
