#include "viewer/picking.h"

#include <cmath>
#include <limits>

#include "approx/analysis/normals_curvature.h"

namespace meshpro::viewer {

std::optional<Pick> pick_face(const Mesh& mesh, const Ray& ray) {
  double nearest = std::numeric_limits<double>::infinity();
  Index nearest_face = kInvalid;
  for (Index f = 0; f < mesh.num_faces(); ++f)
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      // Moller-Trumbore.
      const Vec3 &p0 = mesh.position(a), e1 = mesh.position(b) - p0, e2 = mesh.position(c) - p0;
      const Vec3 q = cross(ray.direction, e2);
      const double det = dot(e1, q);
      if (std::abs(det) < 1e-300) return;
      const double inv = 1 / det;
      const Vec3 s = ray.origin - p0;
      const double u = dot(s, q) * inv;
      if (u < 0 || u > 1) return;
      const Vec3 r = cross(s, e1);
      const double v = dot(ray.direction, r) * inv;
      if (v < 0 || u + v > 1) return;
      const double t = dot(e2, r) * inv;
      if (t > 0 && t < nearest) nearest = t, nearest_face = f;
    });
  if (nearest_face == kInvalid) return std::nullopt;
  return Pick{nearest_face, ray.origin + ray.direction * nearest, face_area(mesh, nearest_face)};
}

}  // namespace meshpro::viewer
