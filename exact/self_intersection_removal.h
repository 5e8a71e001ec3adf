#pragma once
// Self-intersection removal with exact constructions: the faces are cut along their mutual
// intersections and the parts the new edge loops pinch off inside the solid are discarded.
#include "exact/exact_mesh.h"

namespace meshpro::exact {

// Triangulates (fans) the mesh if needed, inserts every intersection edge exactly and removes the
// inner patches (CGAL's autorefine_and_remove_self_intersections). On success the mesh is marked
// free of self-intersections. Throws PreconditionError when some intersections cannot be removed
// (e.g. more than two faces meeting along an intersection edge).
void fix_self_intersections(ExactMesh& mesh);

}  // namespace meshpro::exact
