#pragma once
// meshstress's inputs and checks: seeded families of near-coplanar boolean operands, and the
// exact checks every boolean result must pass (closed, oriented, edge-manifold, free of crossings
// and of zero-area faces, the volume identities).
#include <cstdint>
#include <string>
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro::cli {

struct StressCase {
  std::string family;  // e.g. "cube rotated about x"
  std::string name;    // unique, usable as a folder name: "rotate_x_1e-9"
  Mesh a, b;
};

// The named families first (a cube and copies rotated by 1e-k rad, k = 3..15, about each axis
// and a generic one; translated by 1, 2 and 10 ulps; sharing a face, an edge, a vertex; a slab
// 1e-10 thick crossing a box; coplanar overlapping faces; a sphere and a copy rotated about its
// centre; nested and touching-from-inside solids), then seeded tiny rigid motions of the shipped
// boolean pairs under `shipped_meshes` until there are `count` cases. A count below the number of
// named cases keeps the first ones.
std::vector<StressCase> stress_cases(size_t count, uint64_t seed, const std::string& shipped_meshes);

// The first defect of a boolean result as written (a soup, indices as in the file): "" when it is
// a closed, oriented, edge-manifold solid with no zero-area faces and no face crossing another
// (exact predicates). Checked by the file's own indices: every directed edge used once, and its
// reverse once.
std::string solid_defect(const PolygonSoup& soup);

}  // namespace meshpro::cli
