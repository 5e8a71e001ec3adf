#include "approx/surfaces/revolution_sweep.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "approx/analysis/mesh_report.h"
#include "approx/common/errors.h"

namespace meshpro {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Builds the mesh and, when it is closed, turns it outward (positive volume).
Mesh finish(PolygonSoup& soup) {
  Mesh mesh = Mesh::from_soup(soup);
  if (mesh.is_closed() && report_mesh(mesh).volume < 0) {
    for (size_t f = 0; f < soup.num_faces(); ++f)
      std::reverse(soup.face_vertices.begin() + soup.face_offsets[f],
                   soup.face_vertices.begin() + soup.face_offsets[f + 1]);
    mesh = Mesh::from_soup(soup);
  }
  return mesh;
}

Vec3 any_perpendicular(const Vec3& t) {
  const Vec3 helper = std::abs(t.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  return normalized(cross(t, helper));
}
}  // namespace

Mesh revolution_surface(const PointList& profile, const Vec3& point, const Vec3& direction, double angle_step) {
  const double length = norm(direction);
  if (!(length > 0) || !std::isfinite(length))
    throw std::invalid_argument("-revolution: the axis direction (vx vy vz) must be non-zero");
  if (!(angle_step > 0) || !std::isfinite(angle_step))
    throw std::invalid_argument("-revolution: angle_step must be positive");
  const size_t np = profile.points.size();
  if (np < 2) throw PreconditionError("-revolution: the profile needs at least 2 points, it has " + std::to_string(np));
  const Vec3 k = direction / length;
  const int steps = std::max(3, static_cast<int>(std::lround(2 * kPi / angle_step)));
  // The scale below which a profile point counts as on the axis.
  double extent = 0;
  for (const Vec3& p : profile.points) extent = std::max(extent, norm(p - point));
  PolygonSoup soup;
  // ids[i][j]: profile point i at step j (poles have one id for every step).
  std::vector<std::vector<uint32_t>> ids(np, std::vector<uint32_t>(steps));
  for (size_t i = 0; i < np; ++i) {
    const Vec3 v = profile.points[i] - point;
    const Vec3 along = k * dot(k, v);
    const Vec3 radial = v - along;
    if (norm(radial) <= 1e-12 * extent) {
      const uint32_t pole = static_cast<uint32_t>(soup.points.size());
      soup.points.push_back(point + along);
      for (int j = 0; j < steps; ++j) ids[i][j] = pole;
      continue;
    }
    const Vec3 side = cross(k, radial);
    for (int j = 0; j < steps; ++j) {
      const double a = 2 * kPi * j / steps;
      ids[i][j] = static_cast<uint32_t>(soup.points.size());
      soup.points.push_back(point + along + radial * std::cos(a) + side * std::sin(a));
    }
  }
  const size_t segments = profile.closed ? np : np - 1;
  for (size_t i = 0; i < segments; ++i) {
    const size_t i2 = (i + 1) % np;
    for (int j = 0; j < steps; ++j) {
      const int j2 = (j + 1) % steps;
      // A quad, or a triangle next to a pole (the builder drops the repeated corner).
      for (uint32_t v : {ids[i][j], ids[i][j2], ids[i2][j2], ids[i2][j]}) soup.face_vertices.push_back(v);
      soup.close_face();
    }
  }
  return finish(soup);
}

Mesh sweep_surface(const PointList& cross_section, const PointList& centerline) {
  const size_t nc = cross_section.points.size();
  if (nc < 3)
    throw PreconditionError("-sweep: the cross-section needs at least 3 points, it has " + std::to_string(nc));
  std::vector<Vec3> path;
  for (const Vec3& p : centerline.points)
    if (path.empty() || p != path.back()) path.push_back(p);
  if (centerline.closed && path.size() > 1 && path.front() == path.back()) path.pop_back();
  const size_t n = path.size();
  if (n < 2) throw PreconditionError("-sweep: the centerline needs at least 2 distinct points");
  const bool closed_path = centerline.closed && n >= 3;
  // Tangents: central differences inside, one-sided at open ends.
  std::vector<Vec3> tangent(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3& before = (i == 0) ? (closed_path ? path[n - 1] : path[0]) : path[i - 1];
    const Vec3& after = (i + 1 == n) ? (closed_path ? path[0] : path[n - 1]) : path[i + 1];
    tangent[i] = normalized(after - before);
  }
  // Rotation-minimizing frames by double reflection.
  std::vector<Vec3> normal(n);
  normal[0] = any_perpendicular(tangent[0]);
  for (size_t i = 0; i + 1 < n; ++i) {
    const Vec3 v1 = path[i + 1] - path[i];
    const double c1 = dot(v1, v1);
    const Vec3 r_l = normal[i] - v1 * (2 / c1 * dot(v1, normal[i]));
    const Vec3 t_l = tangent[i] - v1 * (2 / c1 * dot(v1, tangent[i]));
    const Vec3 v2 = tangent[i + 1] - t_l;
    const double c2 = dot(v2, v2);
    normal[i + 1] = c2 > 0 ? normalized(r_l - v2 * (2 / c2 * dot(v2, r_l))) : normalized(r_l);
  }
  PolygonSoup soup;
  for (size_t i = 0; i < n; ++i) {
    const Vec3 b = cross(tangent[i], normal[i]);
    for (const Vec3& c : cross_section.points)
      soup.points.push_back(path[i] + normal[i] * c.x + b * c.y + tangent[i] * c.z);
  }
  auto id = [&](size_t ring, size_t k) { return static_cast<uint32_t>((ring % n) * nc + k % nc); };
  const size_t rings = closed_path ? n : n - 1;
  for (size_t i = 0; i < rings; ++i)
    for (size_t k = 0; k < nc; ++k) {
      for (uint32_t v : {id(i, k), id(i, k + 1), id(i + 1, k + 1), id(i + 1, k)}) soup.face_vertices.push_back(v);
      soup.close_face();
    }
  if (!closed_path) {
    for (size_t k = nc; k-- > 0;) soup.face_vertices.push_back(id(0, k));
    soup.close_face();
    for (size_t k = 0; k < nc; ++k) soup.face_vertices.push_back(id(n - 1, k));
    soup.close_face();
  }
  return finish(soup);
}

}  // namespace meshpro
