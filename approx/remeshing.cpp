#include "approx/remeshing.h"

#include <cmath>
#include <array>
#include <unordered_map>

#include "approx/analysis.h"
#include "approx/errors.h"
#include "approx/grid_cells.h"

namespace meshpro {

void split_faces(Mesh& mesh) {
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
      for (uint32_t v : {static_cast<uint32_t>(mesh.to_vertex(h)), mid(mesh.next(h)), mid(h)}) soup.face_vertices.push_back(v);
      soup.close_face();
    });
    // The inner polygon of midpoints, in the face's order.
    mesh.for_each_face_halfedge(f, [&](Index h) { soup.face_vertices.push_back(mid(h)); });
    soup.close_face();
  }
  mesh = Mesh::from_soup(soup);
}

void star_faces(Mesh& mesh, double factor) {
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
      for (uint32_t v : {static_cast<uint32_t>(mesh.from_vertex(h)), static_cast<uint32_t>(mesh.to_vertex(h)), c}) soup.face_vertices.push_back(v);
      soup.close_face();
    });
  }
  mesh = Mesh::from_soup(soup);
}

void cluster_vertices(Mesh& mesh, const Vec3& spacing, BuildReport* report) {
  for (int i = 0; i < 3; ++i)
    if (!(spacing[i] > 0) || !std::isfinite(spacing[i])) throw UsageError("vertex clustering: every grid spacing must be positive and finite");
  const BoundingBox box = bounding_box(mesh);
  if (box.empty) return;
  std::unordered_map<GridCell, uint32_t, GridCellHash> cell_vertex;
  std::vector<uint32_t> remap(mesh.num_vertices());
  std::vector<Vec3> sums;
  std::vector<uint32_t> counts;
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    const GridCell cell = grid_cell(mesh.position(v) - box.min, spacing);
    const auto [it, inserted] = cell_vertex.emplace(cell, static_cast<uint32_t>(sums.size()));
    if (inserted) sums.push_back({}), counts.push_back(0);
    remap[v] = it->second;
    sums[it->second] += mesh.position(v);
    ++counts[it->second];
  }
  PolygonSoup soup;
  soup.points.resize(sums.size());
  for (size_t c = 0; c < sums.size(); ++c) soup.points[c] = sums[c] / static_cast<double>(counts[c]);
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    mesh.for_each_face_halfedge(f, [&](Index h) { soup.face_vertices.push_back(remap[mesh.to_vertex(h)]); });
    soup.close_face();
  }
  mesh = Mesh::from_soup(soup, report);
}

}  // namespace meshpro
