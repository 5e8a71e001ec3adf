#include "approx/warps/translate_scale_rotate.h"

#include <cmath>
#include <stdexcept>

#include "approx/common/errors.h"

namespace meshpro {

void translate(Mesh& mesh, const Vec3& offset) {
  for (Vec3& p : mesh.positions_for_update()) p += offset;
}

void scale(Mesh& mesh, const Vec3& factors) {
  for (Vec3& p : mesh.positions_for_update()) p = {p.x * factors.x, p.y * factors.y, p.z * factors.z};
}

void rotate(Mesh& mesh, double angle, const Vec3& point, const Vec3& direction) {
  const double length = norm(direction);
  if (!(length > 0) || !std::isfinite(length))
    throw std::invalid_argument("-rotate: the axis direction (vx vy vz) must be a non-zero finite vector");
  const Vec3 k = direction / length;
  const double c = std::cos(angle), s = std::sin(angle);
  // Rodrigues' formula: v' = v cos + (k x v) sin + k (k . v)(1 - cos).
  for (Vec3& p : mesh.positions_for_update()) {
    const Vec3 v = p - point;
    p = point + v * c + cross(k, v) * s + k * (dot(k, v) * (1 - c));
  }
}

}  // namespace meshpro
