#pragma once
// Benchmark inputs: closed spheres made in code at about 20k, 200k and 1.3M faces (triangles for
// most operations, quads for Catmull-Clark), plus real meshes of ../shared/meshes/real (clean
// models and the large scans of big/) when that folder is present.
//
// Inputs are written to files once; every case reads its own copy in its forked process, so the
// parent stays small and each case's peak memory is its own.
#include <functional>
#include <string>
#include <vector>

#include "approx/mesh/mesh.h"
#include "harness.h"

namespace meshpro::bench {

struct Input {
  std::string name;
  size_t faces = 0;
  std::string ply;  // binary PLY written by meshpro: the fastest exact way to load it in a case
};

enum class InputKind { Triangles, Quads };

// Quick mode: the 20k mesh only. Full mode: all three sizes and, when ../shared is present, the
// clean real meshes and the big scans (quad meshes for Catmull-Clark).
std::vector<Input> standard_inputs(const Options& options, InputKind kind = InputKind::Triangles);

}  // namespace meshpro::bench
