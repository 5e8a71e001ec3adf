#pragma once
// Self-intersection removal with exact constructions: the faces are cut along their mutual
// intersections and the parts the new edge loops pinch off inside the solid are discarded.
#include <cstddef>
#include <string>

#include "exact/exact_mesh.h"

namespace meshpro::exact {

struct SelfIntersectionReport {
  // The faces could not all be cut exactly, so the crossing regions were removed and refilled
  // (CGAL's local repair, in doubles): the shape changes there.
  bool refilled = false;
  std::string why_refilled;   // why the exact cut was not possible
  size_t refilled_faces = 0;  // net faces the refilling removed
};

// Triangulates (fans) the mesh if needed, inserts every intersection edge exactly and removes the
// inner patches (CGAL's autorefine_and_remove_self_intersections). Where that is impossible (three
// faces meeting at one intersection point, which CGAL 5.5 does not handle), the crossing regions
// are removed and refilled instead, and the report says so. On success the mesh is marked free of
// self-intersections; otherwise PreconditionError, with the mesh unchanged.
SelfIntersectionReport fix_self_intersections(ExactMesh& mesh);
}  // namespace meshpro::exact
