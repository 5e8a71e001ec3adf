#include "approx/mesh/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <string>

#include "approx/common/errors.h"

namespace meshpro {

bool BuildReport::any_repair() const { return !summary().empty(); }

std::string BuildReport::summary() const {
  std::string out;
  auto add = [&](size_t n, const char* what) {
    if (n == 0) return;
    if (!out.empty()) out += ", ";
    out += std::to_string(n) + " " + what;
  };
  add(merged_duplicate_vertices, "duplicate vertices merged");
  add(dropped_degenerate_faces, "degenerate faces dropped");
  add(split_pinched_faces, "pinched faces split");
  add(dropped_duplicate_faces, "duplicate faces dropped");
  add(flipped_faces, "faces flipped to a consistent orientation");
  add(cut_nonorientable_edges, "edges cut where no consistent orientation exists");
  add(split_nonmanifold_edges, "non-manifold edges split");
  add(split_nonmanifold_vertices, "non-manifold vertices split");
  return out;
}

Mesh Mesh::from_halfedges(std::vector<Vec3> positions, std::vector<Index> to_vertex, std::vector<Index> next,
                          std::vector<Index> face, size_t num_faces) {
  Mesh mesh;
  mesh.positions_ = std::move(positions);
  mesh.to_vertex_ = std::move(to_vertex);
  mesh.next_ = std::move(next);
  mesh.face_ = std::move(face);
  const size_t nh = mesh.to_vertex_.size();
  mesh.prev_.resize(nh);
  mesh.face_halfedge_.assign(num_faces, kInvalid);
  mesh.vertex_halfedge_.assign(mesh.positions_.size(), kInvalid);
  for (Index h = 0; h < nh; ++h) {
    mesh.prev_[mesh.next_[h]] = h;
    const Index f = mesh.face_[h];
    if (f != kInvalid && mesh.face_halfedge_[f] == kInvalid) mesh.face_halfedge_[f] = h;
    const Index from = mesh.to_vertex_[h ^ 1u];
    Index& out = mesh.vertex_halfedge_[from];
    if (out == kInvalid || (f == kInvalid && mesh.face_[out] != kInvalid)) out = h;
  }
  return mesh;
}

PolygonSoup Mesh::to_soup() const {
  PolygonSoup soup;
  soup.points = positions_;
  soup.face_offsets.reserve(num_faces() + 1);
  soup.face_vertices.reserve(num_halfedges());
  for (Index f = 0; f < num_faces(); ++f) {
    for_each_face_halfedge(f, [&](Index h) { soup.face_vertices.push_back(to_vertex_[h]); });
    soup.close_face();
  }
  if (has_normals()) soup.normals = attributes_.normals;
  return soup;
}

bool Mesh::is_closed() const {
  return std::none_of(face_.begin(), face_.end(), [](Index f) { return f == kInvalid; });
}

size_t Mesh::face_degree(Index f) const {
  size_t n = 0;
  for_each_face_halfedge(f, [&](Index) { ++n; });
  return n;
}

size_t Mesh::valence(Index v) const {
  size_t n = 0;
  for_each_outgoing(v, [&](Index) { ++n; });
  return n;
}

void Mesh::set_vertex_normals(std::vector<Vec3> normals) {
  if (attributes_.version != version_) attributes_ = VertexAttributes{version_, {}, {}};
  attributes_.normals = std::move(normals);
}

void Mesh::set_vertex_curvature(std::vector<double> curvature) {
  if (attributes_.version != version_) attributes_ = VertexAttributes{version_, {}, {}};
  attributes_.curvature = std::move(curvature);
}

}  // namespace meshpro
