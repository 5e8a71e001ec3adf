#include "approx/remeshing/quadric_simplification.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <string>

#include "approx/common/errors.h"
#include "approx/remeshing/edge_split_collapse.h"

namespace meshpro {

namespace {

// A symmetric 4x4 quadric stored as its 10 distinct entries.
struct Quadric {
  std::array<double, 10> q{};  // a2 ab ac ad b2 bc bd c2 cd d2

  static Quadric plane(const Vec3& n, double d, double weight) {
    Quadric r;
    const double a = n.x, b = n.y, c = n.z;
    r.q = {a * a, a * b, a * c, a * d, b * b, b * c, b * d, c * c, c * d, d * d};
    for (double& x : r.q) x *= weight;
    return r;
  }
  Quadric& operator+=(const Quadric& o) {
    for (int i = 0; i < 10; ++i) q[i] += o.q[i];
    return *this;
  }
  double error(const Vec3& v) const {
    const double x = v.x, y = v.y, z = v.z;
    return q[0] * x * x + 2 * q[1] * x * y + 2 * q[2] * x * z + 2 * q[3] * x + q[4] * y * y + 2 * q[5] * y * z +
           2 * q[6] * y + q[7] * z * z + 2 * q[8] * z + q[9];
  }
  // The minimizer, when the 3x3 system is well conditioned.
  bool minimizer(Vec3& out) const {
    const double a = q[0], b = q[1], c = q[2], e = q[4], f = q[5], i = q[7];
    const double det = a * (e * i - f * f) - b * (b * i - f * c) + c * (b * f - e * c);
    const double scale = std::abs(a) + std::abs(e) + std::abs(i);
    if (!(std::abs(det) > 1e-12 * scale * scale * scale)) return false;
    const double rx = -q[3], ry = -q[6], rz = -q[8];
    out.x = (rx * (e * i - f * f) - b * (ry * i - f * rz) + c * (ry * f - e * rz)) / det;
    out.y = (a * (ry * i - f * rz) - rx * (b * i - f * c) + c * (b * rz - ry * c)) / det;
    out.z = (a * (e * rz - ry * f) - b * (b * rz - ry * c) + rx * (b * f - e * c)) / det;
    return std::isfinite(out.x) && std::isfinite(out.y) && std::isfinite(out.z);
  }
};

struct Candidate {
  double cost;
  Index a, b;
  uint32_t version_a, version_b;
  Vec3 target;
};
}  // namespace

SimplifyReport simplify(Mesh& mesh, double fraction) {
  if (!(fraction >= 0 && fraction <= 1))
    throw std::invalid_argument("-simplify: f must be in [0, 1], got " + std::to_string(fraction));
  for (Index f = 0; f < mesh.num_faces(); ++f)
    if (mesh.face_degree(f) != 3)
      throw PreconditionError("-simplify: needs a triangle mesh, but face " + std::to_string(f) + " has " +
                              std::to_string(mesh.face_degree(f)) +
                              " vertices (-splitfaces or -starfaces triangulate)");
  SimplifyReport report;
  const size_t target_faces = static_cast<size_t>(std::floor(fraction * mesh.num_faces()));
  size_t faces = mesh.num_faces();

  std::vector<Quadric> quadric(mesh.num_vertices());
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    Index p[3], k = 0;
    mesh.for_each_face_halfedge(f, [&](Index h) { p[k++] = mesh.to_vertex(h); });
    const Vec3 n2 = cross(mesh.position(p[1]) - mesh.position(p[0]), mesh.position(p[2]) - mesh.position(p[0]));
    const double area2 = norm(n2);
    if (!(area2 > 0)) continue;
    const Vec3 n = n2 / area2;
    const Quadric plane = Quadric::plane(n, -dot(n, mesh.position(p[0])), 0.5 * area2);
    for (Index v : p) quadric[v] += plane;
  }
  // Boundary edges: a plane through the edge, perpendicular to its face, weighted heavily so that
  // the outline stays where it is.
  for (Index h = 0; h < mesh.num_halfedges(); ++h) {
    if (!mesh.is_boundary_halfedge(h)) continue;
    const Index inner = Mesh::opposite(h);
    const Vec3 a = mesh.position(mesh.from_vertex(h)), b = mesh.position(mesh.to_vertex(h));
    const Vec3 face_normal = normalized(cross(b - a, mesh.position(mesh.to_vertex(mesh.next(inner))) - a));
    const Vec3 n = normalized(cross(b - a, face_normal));
    if (norm(n) == 0) continue;
    const Quadric k = Quadric::plane(n, -dot(n, a), 1000.0 * dot(b - a, b - a));
    quadric[mesh.from_vertex(h)] += k;
    quadric[mesh.to_vertex(h)] += k;
  }

  std::vector<uint32_t> version(mesh.num_vertices(), 0);
  auto cheaper = [](const Candidate& x, const Candidate& y) { return x.cost > y.cost; };
  std::priority_queue<Candidate, std::vector<Candidate>, decltype(cheaper)> queue(cheaper);
  auto push = [&](Index a, Index b) {
    Quadric q = quadric[a];
    q += quadric[b];
    Vec3 best;
    double cost;
    if (q.minimizer(best)) {
      cost = q.error(best);
    } else {
      const Vec3 options[3] = {mesh.position(a), mesh.position(b), (mesh.position(a) + mesh.position(b)) * 0.5};
      best = options[0];
      cost = q.error(best);
      for (const Vec3& o : options)
        if (q.error(o) < cost) cost = q.error(o), best = o;
    }
    queue.push({std::max(cost, 0.0), a, b, version[a], version[b], best});
  };
  for (Index e = 0; e < mesh.num_edges(); ++e) {
    const Index h = Mesh::edge_halfedge(e);
    push(mesh.from_vertex(h), mesh.to_vertex(h));
  }
  while (faces > target_faces && !queue.empty()) {
    const Candidate c = queue.top();
    queue.pop();
    if (mesh.is_deleted_vertex(c.a) || mesh.is_deleted_vertex(c.b) || version[c.a] != c.version_a ||
        version[c.b] != c.version_b)
      continue;
    const Index h = mesh.find_halfedge(c.b, c.a);  // b is collapsed into a
    if (h == kInvalid) continue;
    if (check_collapse(mesh, h, c.target) != CollapseVerdict::Ok) {
      ++report.skipped;
      continue;
    }
    faces -= (mesh.is_boundary_halfedge(h) ? 0 : 1) + (mesh.is_boundary_halfedge(Mesh::opposite(h)) ? 0 : 1);
    mesh.collapse_edge(h);
    mesh.set_position(c.a, c.target);
    quadric[c.a] += quadric[c.b];
    ++version[c.a];
    ++report.collapsed;
    for (Index n : sorted_neighbours(mesh, c.a)) push(c.a, n);
  }
  mesh.garbage_collection();
  return report;
}

}  // namespace meshpro
