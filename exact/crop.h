#pragma once
// Cropping by a plane with exact constructions, and its capping variant that closes the solid.
#include <cstddef>

#include "exact/exact_mesh.h"

namespace meshpro::exact {

struct CropReport {
  size_t clipped_faces = 0;     // faces crossing the plane, cut exactly
  size_t in_plane_kept = 0;     // faces in the plane facing the negative side: they bound the kept part
  size_t in_plane_dropped = 0;  // faces in the plane facing the positive side: they belong to the other part
  size_t cap_loops = 0;         // boundary loops closed by the cap
  size_t cap_faces = 0;
};

// Keeps the part of the mesh in the closed half-space a x + b y + c z + d >= 0. Faces crossing the
// plane are clipped exactly (a convex face stays one polygon; others are fanned first). A face
// lying in the plane is kept when its normal points to the negative side, so cropping by the plane
// and by its opposite partitions the faces, each in-plane face going to exactly one side.
// With `cap`, the mesh must be closed and the cut is closed with a planar cap (a constrained
// Delaunay triangulation of the cut's loops, holes included): the result is a closed solid.
// Throws std::invalid_argument for a zero normal, PreconditionError for `cap` on an open mesh.
void crop(ExactMesh& mesh, double a, double b, double c, double d, bool cap, CropReport* report = nullptr);

}  // namespace meshpro::exact
