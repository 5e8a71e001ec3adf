#include "approx/editable_mesh.h"

namespace meshpro::detail {

namespace {
// Newell normal of a face with vertices a and b replaced by a point at `with`.
Vec3 polygon_normal(const std::vector<Vec3>& points, const std::vector<Index>& face, Index replace_a, Index replace_b, const Vec3& with) {
  Vec3 n;
  const size_t k = face.size();
  auto at = [&](size_t i) {
    const Index v = face[i % k];
    return (v == replace_a || v == replace_b) ? with : points[v];
  };
  for (size_t i = 0; i < k; ++i) n += cross(at(i), at(i + 1));
  return n;
}

bool contains(const std::vector<Index>& list, Index x) { return std::find(list.begin(), list.end(), x) != list.end(); }
}  // namespace

CollapseVerdict check_collapse(const EditableMesh& em, Index a, Index b, const std::vector<Index>& shared, const Vec3& target) {
  // Link condition: the common neighbours of a and b must be exactly the third corners of the
  // triangles on the edge; and an interior edge between two boundary vertices would pinch.
  std::vector<Index> allowed;
  for (Index f : shared)
    if (em.faces[f].size() == 3)
      for (Index v : em.faces[f])
        if (v != a && v != b) allowed.push_back(v);
  std::sort(allowed.begin(), allowed.end());
  const std::vector<Index> na = em.neighbours(a), nb = em.neighbours(b);
  std::vector<Index> common;
  std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(common));
  const bool boundary_edge = shared.size() == 1;
  if (common != allowed || (em.boundary[a] && em.boundary[b] && !boundary_edge)) return CollapseVerdict::BreaksManifold;
  // Faces that would become copies of each other (the last collapse of a tetrahedron), or a face
  // holding both ends without the edge (it would visit the vertex twice).
  std::vector<std::vector<Index>> around_a;
  for (Index f : em.vertex_faces[a]) {
    if (contains(shared, f)) continue;
    if (contains(em.faces[f], b)) return CollapseVerdict::BreaksManifold;
    std::vector<Index> key = em.faces[f];
    std::sort(key.begin(), key.end());
    around_a.push_back(std::move(key));
  }
  for (Index f : em.vertex_faces[b]) {
    if (contains(shared, f)) continue;
    std::vector<Index> key = em.faces[f];
    std::replace(key.begin(), key.end(), b, a);
    std::sort(key.begin(), key.end());
    if (std::find(around_a.begin(), around_a.end(), key) != around_a.end()) return CollapseVerdict::BreaksManifold;
  }
  // No surviving face may turn over or collapse to zero area.
  for (Index v : {a, b})
    for (Index f : em.vertex_faces[v]) {
      if (contains(shared, f)) continue;
      const Vec3 before = polygon_normal(em.points, em.faces[f], kInvalid, kInvalid, target);
      const Vec3 after = polygon_normal(em.points, em.faces[f], a, b, target);
      if (!(dot(before, after) > 0)) return CollapseVerdict::FlipsFace;
    }
  return CollapseVerdict::Ok;
}

void apply_collapse(EditableMesh& em, Index a, Index b, const std::vector<Index>& shared, const Vec3& target) {
  em.points[a] = target;
  em.alive[b] = 0;
  em.boundary[a] = em.boundary[a] || em.boundary[b];
  for (Index f : shared) {
    auto& p = em.faces[f];
    if (p.size() == 3) {
      for (Index v : p) {
        auto& vf = em.vertex_faces[v];
        vf.erase(std::remove(vf.begin(), vf.end(), f), vf.end());
      }
      p.clear();
    } else {
      p.erase(std::find(p.begin(), p.end(), b));
      auto& bf = em.vertex_faces[b];
      bf.erase(std::remove(bf.begin(), bf.end(), f), bf.end());
    }
  }
  for (Index f : em.vertex_faces[b]) {
    std::replace(em.faces[f].begin(), em.faces[f].end(), b, a);
    em.vertex_faces[a].push_back(f);
  }
  em.vertex_faces[b].clear();
}

}  // namespace meshpro::detail
