#include "viewer/shading_normals.h"

#include <cmath>

#include "approx/analysis/normals_curvature.h"

namespace meshpro::viewer {

ShadingNormals shading_normals(const Mesh& mesh, double crease_degrees) {
  const std::vector<Vec3> area_vectors = [&] {
    std::vector<Vec3> a(mesh.num_faces());
    for (Index f = 0; f < mesh.num_faces(); ++f) a[f] = face_area_vector(mesh, f);
    return a;
  }();
  const double cos_crease = crease_degrees >= 180 ? -2.0 : std::cos(crease_degrees * M_PI / 180);
  const auto sharp = [&](Index f, Index g) {
    const double la = norm(area_vectors[f]), lb = norm(area_vectors[g]);
    if (la == 0 || lb == 0) return false;  // a degenerate face has no direction to disagree with
    return dot(area_vectors[f], area_vectors[g]) < cos_crease * la * lb;
  };
  ShadingNormals out;
  out.normals.assign(mesh.num_vertices(), Vec3{0, 0, 0});
  out.mesh_vertex.resize(mesh.num_vertices());
  for (Index v = 0; v < mesh.num_vertices(); ++v) out.mesh_vertex[v] = v;
  out.corner.assign(mesh.num_halfedges(), kInvalid);

  std::vector<Index> fan;
  struct Group {
    Vec3 sum{0, 0, 0};
    std::vector<Index> corners;  // halfedges ending at the vertex, one per face of the group
  };
  std::vector<Group> groups;
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.is_isolated(v)) continue;
    fan.clear();
    mesh.for_each_outgoing(v, [&](Index h) { fan.push_back(h); });
    const size_t n = fan.size();
    // Outgoing halfedge fan[k] lies between face(fan[k]) and the face of its opposite, which is
    // face(fan[k + 1]). A new group starts at face(fan[k]) when the edge before it, fan[k - 1], has
    // no face on one side or its two faces meet at a sharp angle.
    const auto break_before = [&](size_t k) {
      const Index h = fan[(k + n - 1) % n];
      const Index f = mesh.face(h), g = mesh.face(Mesh::opposite(h));
      return f == kInvalid || g == kInvalid || sharp(f, g);
    };
    // Start after a break, so each group is one run of consecutive faces (a smooth vertex: anywhere).
    size_t start = 0;
    while (start < n && !break_before(start)) ++start;
    if (start == n) start = 0;
    groups.clear();
    for (size_t i = 0; i < n; ++i) {
      const size_t k = (start + i) % n;
      if (groups.empty() || break_before(k)) groups.emplace_back();
      const Index f = mesh.face(fan[k]);
      if (f == kInvalid) continue;
      groups.back().sum += area_vectors[f];
      groups.back().corners.push_back(mesh.prev(fan[k]));  // the corner of f at v
    }
    bool first = true;
    for (const Group& group : groups) {
      if (group.corners.empty()) continue;
      Index render = v;
      if (!first) {
        render = static_cast<Index>(out.normals.size());
        out.normals.emplace_back();
        out.mesh_vertex.push_back(v);
      }
      first = false;
      const double length = norm(group.sum);
      out.normals[render] = length > 0 ? group.sum / length : Vec3{0, 0, 0};
      for (const Index c : group.corners) out.corner[c] = render;
    }
  }
  return out;
}

}  // namespace meshpro::viewer
