#pragma once
// Rigid and affine transforms of the whole mesh: -translate, -scale, -rotate.
#include "approx/mesh/mesh.h"

namespace meshpro {

void translate(Mesh& mesh, const Vec3& offset);
// Scales about the origin.
void scale(Mesh& mesh, const Vec3& factors);
// Rotates by `angle` radians, counter-clockwise when looking against `direction`
// (right-hand rule), about the line through `point`. Throws std::invalid_argument for a zero direction.
void rotate(Mesh& mesh, double angle, const Vec3& point, const Vec3& direction);

}  // namespace meshpro
