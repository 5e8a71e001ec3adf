#pragma once
// Filters: -smooth, -sharpen and -smoothbilateral. Every vertex is computed from the positions
// before the step (a Jacobi step), so the result does not depend on vertex order.
#include "approx/mesh/mesh.h"

namespace meshpro {

// Each vertex becomes the Gaussian-weighted average of itself and its 1-ring neighbours:
// w = exp(-d^2 / (2 sigma^2)), sigma = the vertex's average edge length, weights summing to one.
void smooth(Mesh& mesh);

// Moves each vertex by exactly the opposite of the displacement smooth() would give it.
void sharpen(Mesh& mesh);

// The displacement smooth() would give each vertex (shared by smooth and sharpen).
std::vector<Vec3> smoothing_displacements(const Mesh& mesh);

// Feature-preserving smoothing after Jones, Durand and Desbrun, "Non-iterative,
// feature-preserving mesh smoothing" (SIGGRAPH 2003): each vertex becomes the weighted average of
// its projections onto the planes of the nearby faces (the faces of its 2-ring). Weights: face
// area x spatial Gaussian of the distance to the face centroid (sigma_f = the vertex's average
// edge length) x range Gaussian of the projection's length (sigma_g = half of it), so faces across
// a sharp edge, whose planes are far from the vertex, barely count. The paper mollifies the face
// normals first; measured on a noisy 16 x 16-per-side cube, mollifying with -smooth rounded the
// edges (dihedral angles 0.57 rad from square after 5 passes, against 0.09 without and 1.0 for
// -smooth), so the faces' own normals are used.
void smooth_bilateral(Mesh& mesh);

}  // namespace meshpro
