#pragma once
// A private editable polygon structure for the edge-collapse and edge-split algorithms
// (edge_queue.cpp, simplification.cpp): vertex lists per face and faces per vertex, with faces
// and vertices removed in place and the shared mesh rebuilt once at the end. Not a public type.
#include <algorithm>
#include <vector>

#include "approx/mesh.h"

namespace meshpro::detail {

// Polygons as vertex lists, with per-vertex incident faces; faces may be removed (emptied).
class EditableMesh {
 public:
  explicit EditableMesh(const Mesh& mesh) : points(mesh.positions()), alive(mesh.num_vertices(), 1), vertex_faces(mesh.num_vertices()) {
    faces.resize(mesh.num_faces());
    for (Index f = 0; f < mesh.num_faces(); ++f) {
      mesh.for_each_face_halfedge(f, [&](Index h) { faces[f].push_back(mesh.to_vertex(h)); });
      for (Index v : faces[f]) vertex_faces[v].push_back(f);
    }
    boundary.assign(mesh.num_vertices(), 0);
    for (Index v = 0; v < mesh.num_vertices(); ++v) boundary[v] = mesh.is_boundary_vertex(v);
  }

  // Faces that use the edge a-b (a and b consecutive in the face, either order).
  std::vector<Index> edge_faces(Index a, Index b) const {
    std::vector<Index> out;
    for (Index f : vertex_faces[a]) {
      const auto& p = faces[f];
      for (size_t i = 0; i < p.size(); ++i) {
        const Index x = p[i], y = p[(i + 1) % p.size()];
        if ((x == a && y == b) || (x == b && y == a)) {
          out.push_back(f);
          break;
        }
      }
    }
    return out;
  }

  // The vertices joined to v by an edge.
  std::vector<Index> neighbours(Index v) const {
    std::vector<Index> out;
    for (Index f : vertex_faces[v]) {
      const auto& p = faces[f];
      const size_t n = p.size();
      for (size_t i = 0; i < n; ++i)
        if (p[i] == v) out.push_back(p[(i + 1) % n]), out.push_back(p[(i + n - 1) % n]);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  double length(Index a, Index b) const { return distance(points[a], points[b]); }

  // The surviving vertices, in order, and the non-empty faces.
  Mesh to_mesh() const {
    PolygonSoup soup;
    std::vector<uint32_t> remap(points.size(), kInvalid);
    for (size_t v = 0; v < points.size(); ++v)
      if (alive[v]) remap[v] = static_cast<uint32_t>(soup.points.size()), soup.points.push_back(points[v]);
    for (const auto& f : faces) {
      if (f.size() < 3) continue;
      for (Index v : f) soup.face_vertices.push_back(remap[v]);
      soup.close_face();
    }
    return Mesh::from_soup(soup);
  }

  std::vector<Vec3> points;
  std::vector<char> alive, boundary;
  std::vector<std::vector<Index>> faces;
  std::vector<std::vector<Index>> vertex_faces;
};

// Why collapsing edge a-b (b into a, a moved to `target`) would be invalid, if it would.
enum class CollapseVerdict { Ok, BreaksManifold, FlipsFace };
CollapseVerdict check_collapse(const EditableMesh& em, Index a, Index b, const std::vector<Index>& shared, const Vec3& target);
// Performs the collapse of b into a, placing a at `target`. `shared` are the faces on the edge.
void apply_collapse(EditableMesh& em, Index a, Index b, const std::vector<Index>& shared, const Vec3& target);

}  // namespace meshpro::detail
