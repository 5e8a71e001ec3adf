#pragma once
// Self-intersection test with exact predicates on the mesh's double coordinates (CGAL's
// Exact_predicates_inexact_constructions_kernel): no rounding decides whether two faces meet.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro::exact {

// The number of pairs of faces that intersect other than through the vertices and edges they
// share. Polygons are fan-triangulated for the test; pairs within one polygon are not counted.
size_t count_self_intersections(const Mesh& mesh);
// The pairs themselves (face indices, smaller first, sorted).
std::vector<std::pair<Index, Index>> self_intersecting_face_pairs(const Mesh& mesh);
// Only the pairs with at least one face marked in `suspect` (one flag per face): for a mesh known
// to be free of crossings except where some faces changed, a search a few faces wide instead of
// over every pair of neighbours.
std::vector<std::pair<Index, Index>> self_intersecting_face_pairs(const Mesh& mesh, const std::vector<char>& suspect);
// The same with the suspect faces listed, in order, each once: a few new faces of a large mesh
// are found without a pass over a flag per face.
std::vector<std::pair<Index, Index>> self_intersecting_face_pairs(const Mesh& mesh,
                                                                  const std::vector<Index>& suspect_faces);

// The number of faces whose fan triangles are all zero-area (collinear corners, exactly).
size_t count_zero_area_faces(const Mesh& mesh);
// What a surface must be free of, by the exact predicates: "" or the first defect found ("12
// zero-area faces", "3 crossing face pairs"). The check of every voxel result.
std::string zero_area_or_crossing_defect(const Mesh& mesh);

}  // namespace meshpro::exact
