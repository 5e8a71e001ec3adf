#pragma once
// Benchmark inputs: closed spheres made in code at about 20k, 200k and 1.3M faces, plus the
// large real scans of ../shared/meshes/real/big when that folder is present.
#include <string>
#include <vector>

#include "approx/mesh.h"
#include "harness.h"

namespace meshpro::bench {

struct Input {
  std::string name;
  Mesh mesh;
};

// Quick mode: the 20k sphere only. Full mode: all three spheres and the big real meshes.
std::vector<Input> standard_inputs(const Options& options);

}  // namespace meshpro::bench
