#include "approx/remeshing/face_split_star.h"

#include <array>
#include <cmath>
#include <unordered_map>

#include "approx/analysis/normals_curvature.h"
#include "approx/common/errors.h"
#include "approx/mesh/grid_cells.h"

namespace meshpro {

void split_faces(Mesh& mesh, BuildReport* repairs) {
  const size_t nv = mesh.num_vertices(), ne = mesh.num_edges();
  PolygonSoup soup;
  soup.points = mesh.positions();
  soup.points.resize(nv + ne);
  for (Index e = 0; e < ne; ++e) {
    const Index h = Mesh::edge_halfedge(e);
    soup.points[nv + e] = (mesh.position(mesh.from_vertex(h)) + mesh.position(mesh.to_vertex(h))) * 0.5;
  }
  auto mid = [&](Index h) { return static_cast<uint32_t>(nv + Mesh::edge(h)); };
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    // The corner triangles: corner to_vertex(h), between the midpoints of next(h) and h.
    mesh.for_each_face_halfedge(f, [&](Index h) {
      for (uint32_t v : {static_cast<uint32_t>(mesh.to_vertex(h)), mid(mesh.next(h)), mid(h)})
        soup.face_vertices.push_back(v);
      soup.close_face();
    });
    // The inner polygon of midpoints, in the face's order.
    mesh.for_each_face_halfedge(f, [&](Index h) { soup.face_vertices.push_back(mid(h)); });
    soup.close_face();
  }
  mesh = Mesh::from_soup(soup, repairs);
}

void star_faces(Mesh& mesh, double factor, BuildReport* repairs) {
  PolygonSoup soup;
  soup.points = mesh.positions();
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    Vec3 centroid;
    double edge_sum = 0;
    size_t n = 0;
    mesh.for_each_face_halfedge(f, [&](Index h) {
      centroid += mesh.position(mesh.to_vertex(h));
      edge_sum += distance(mesh.position(mesh.from_vertex(h)), mesh.position(mesh.to_vertex(h)));
      ++n;
    });
    const double k = static_cast<double>(n);
    const Vec3 apex = centroid / k + normalized(face_area_vector(mesh, f)) * (factor * edge_sum / k);
    const uint32_t c = static_cast<uint32_t>(soup.points.size());
    soup.points.push_back(apex);
    mesh.for_each_face_halfedge(f, [&](Index h) {
      for (uint32_t v : {static_cast<uint32_t>(mesh.from_vertex(h)), static_cast<uint32_t>(mesh.to_vertex(h)), c})
        soup.face_vertices.push_back(v);
      soup.close_face();
    });
  }
  mesh = Mesh::from_soup(soup, repairs);
}

}  // namespace meshpro
