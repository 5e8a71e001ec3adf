#pragma once
// meshstress's inputs and checks: seeded families of near-coplanar boolean operands, and the
// exact checks every boolean result must pass (closed, oriented, edge-manifold, free of crossings
// and of zero-area faces, the volume identities).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro::cli {

// What a case's results must measure, known apart from meshpro: for the boxes families, the volumes
// of the union of A's boxes (A's self-union), of B's, and of the four booleans between them, from
// coordinate compression over the boxes' corners, exactly. Each result must lie within
// `relative_tolerance` of its volume (of the larger operand's, where it is empty).
struct ExpectedVolumes {
  double a = 0, b = 0, union_ab = 0, intersection = 0, a_minus_b = 0, b_minus_a = 0;
  double relative_tolerance = 0;
};

struct StressCase {
  std::string family;  // e.g. "cube rotated about x"
  std::string name;    // unique, usable as a folder name: "rotate_x_1e-9"
  Mesh a, b;
  std::optional<ExpectedVolumes> expected = std::nullopt;  // the boxes families only
};

// The family of axis-aligned boxes with corners on a coarse grid, many per operand (sharing and
// overlapping faces, nested, touching), some cases turned by one generic rotation: one in ten in
// the default run (rotated boxes cost the arrangement and the rounding far more), every other one
// with only_boxes.
constexpr const char* kBoxesFamily = "boxes on a coarse grid";
constexpr const char* kRotatedBoxesFamily = "boxes on a coarse grid, rotated";
// How many boxes cases the default run holds, after the named cases.
constexpr size_t kDefaultBoxCases = 100;

// The named families first (a cube and copies rotated by 1e-k rad, k = 3..15, about each axis
// and a generic one; translated by 1, 2 and 10 ulps; sharing a face, an edge, a vertex; a slab
// 1e-10 thick crossing a box; coplanar overlapping faces; a sphere and a copy rotated about its
// centre; nested and touching-from-inside solids), then kDefaultBoxCases seeded boxes cases (one in
// ten rotated), then
// seeded tiny rigid motions of the shipped boolean pairs under `shipped_meshes` until there are
// `count` cases. A count below that keeps the first ones. With `only_boxes`, `count` boxes cases.
std::vector<StressCase> stress_cases(size_t count, uint64_t seed, const std::string& shipped_meshes,
                                     bool only_boxes = false);

// The first defect of a boolean result as written (a soup, indices as in the file): "" when it is
// a closed, oriented, edge-manifold solid with no zero-area faces and no face crossing another
// (exact predicates). Checked by the file's own indices: every directed edge used once, and its
// reverse once.
std::string solid_defect(const PolygonSoup& soup);

}  // namespace meshpro::cli
