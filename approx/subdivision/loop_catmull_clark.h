#pragma once
// Subdivision surfaces: -loop and -catmullclark, with boundary rules for open meshes.
#include "approx/mesh/mesh.h"

namespace meshpro {

// One step of Loop subdivision (Loop 1987, with Loop's beta = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n).
// Boundary edges use the cubic B-spline curve rules: edge point (a + b) / 2, vertex 3/4 v + 1/8
// (b1 + b2). Old vertices keep their indices; edge points follow, in edge order.
// Throws PreconditionError when a face is not a triangle.
void loop_subdivision(Mesh& mesh);

// One step of Catmull-Clark subdivision on any polygon mesh: face points are centroids, interior
// edge points (a + b + f1 + f2) / 4, interior vertices (F + 2R + (n - 3) P) / n; boundary edges
// and vertices use the cubic B-spline curve rules. Every face of degree k becomes k quads.
// Old vertices keep their indices; edge points follow, then face points.
void catmull_clark_subdivision(Mesh& mesh);

}  // namespace meshpro
