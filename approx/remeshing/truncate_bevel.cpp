#include "approx/remeshing/truncate_bevel.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "approx/analysis/normals_curvature.h"
#include "approx/common/errors.h"

namespace meshpro {

namespace {
void check_t(const char* op, double t, bool allow_zero) {
  if (!(t >= 0 && t <= 0.5) || (!allow_zero && t == 0))
    throw std::invalid_argument(std::string(op) + ": t must be in " + (allow_zero ? "[0, 0.5]" : "(0, 0.5]") +
                                ", got " + std::to_string(t));
}

// Outgoing halfedges of v in the order that, listed, gives an outward-facing cap (the rotation
// next(opposite(h)) turns clockwise seen from outside, so it is reversed).
std::vector<Index> cap_order(const Mesh& mesh, Index v) {
  std::vector<Index> out;
  mesh.for_each_outgoing(v, [&](Index h) { out.push_back(h); });
  std::reverse(out.begin(), out.end());
  return out;
}

void require_closed(const Mesh& mesh, const char* op) {
  if (!mesh.is_closed())
    throw PreconditionError(std::string(op) + ": needs a closed polyhedron (this mesh has boundary edges)");
}
}  // namespace

void truncate(Mesh& mesh, double t, BuildReport* repairs) {
  check_t("-truncate", t, true);
  require_closed(mesh, "-truncate");
  // The cut point on halfedge h at t from its tail. At t = 0.5 the two cuts of an edge are one
  // point, shared, so that it is one vertex.
  const bool meet = t == 0.5;
  PolygonSoup soup;
  std::vector<uint32_t> point_of(mesh.num_halfedges());
  for (Index h = 0; h < mesh.num_halfedges(); ++h) {
    if (meet && (h & 1u)) {
      point_of[h] = point_of[h ^ 1u];
      continue;
    }
    const Vec3& a = mesh.position(mesh.from_vertex(h));
    const Vec3& b = mesh.position(mesh.to_vertex(h));
    point_of[h] = static_cast<uint32_t>(soup.points.size());
    soup.points.push_back(a + (b - a) * t);
  }
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    // Along each halfedge of the face: its cut near the tail, then its cut near the head.
    mesh.for_each_face_halfedge(f, [&](Index h) {
      soup.face_vertices.push_back(point_of[h]);
      if (!meet) soup.face_vertices.push_back(point_of[h ^ 1u]);
    });
    soup.close_face();
  }
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.is_isolated(v)) continue;
    for (Index h : cap_order(mesh, v)) soup.face_vertices.push_back(point_of[h]);
    soup.close_face();
  }
  mesh = Mesh::from_soup(soup, repairs);
}

void bevel(Mesh& mesh, double t, BuildReport* repairs) {
  check_t("-bevel", t, false);
  require_closed(mesh, "-bevel");
  std::vector<Vec3> centroid(mesh.num_faces());
  for (Index f = 0; f < mesh.num_faces(); ++f) centroid[f] = face_centroid(mesh, f);
  // Each halfedge h (in face f) owns two points of f's shrunken copy: near its tail and near its head.
  PolygonSoup soup;
  std::vector<uint32_t> near_tail(mesh.num_halfedges()), near_head(mesh.num_halfedges());
  for (Index h = 0; h < mesh.num_halfedges(); ++h) {
    const Vec3& a = mesh.position(mesh.from_vertex(h));
    const Vec3& b = mesh.position(mesh.to_vertex(h));
    const Vec3& c = centroid[mesh.face(h)];
    const Vec3 at_tail = a + (b - a) * t, at_head = b + (a - b) * t;
    near_tail[h] = static_cast<uint32_t>(soup.points.size());
    soup.points.push_back(at_tail + (c - at_tail) * t);
    near_head[h] = static_cast<uint32_t>(soup.points.size());
    soup.points.push_back(at_head + (c - at_head) * t);
  }
  auto emit = [&](std::initializer_list<uint32_t> corners) {
    soup.face_vertices.insert(soup.face_vertices.end(), corners.begin(), corners.end());
    soup.close_face();
  };
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    mesh.for_each_face_halfedge(f, [&](Index h) {
      soup.face_vertices.push_back(near_tail[h]);
      soup.face_vertices.push_back(near_head[h]);
    });
    soup.close_face();
  }
  for (Index e = 0; e < mesh.num_edges(); ++e) {
    const Index h = Mesh::edge_halfedge(e), o = h ^ 1u;
    // Face(h) runs tail(h) -> head(h) along this edge, so the quad runs back the other way.
    emit({near_head[h], near_tail[h], near_head[o], near_tail[o]});
  }
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.is_isolated(v)) continue;
    for (Index out : cap_order(mesh, v)) {
      // Around v: the face of `out` holds out (leaving v) and prev(out) (arriving at v).
      soup.face_vertices.push_back(near_tail[out]);
      soup.face_vertices.push_back(near_head[mesh.prev(out)]);
    }
    soup.close_face();
  }
  mesh = Mesh::from_soup(soup, repairs);
}

}  // namespace meshpro
