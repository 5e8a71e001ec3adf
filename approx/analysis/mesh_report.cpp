#include "approx/analysis/mesh_report.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "approx/analysis/components.h"
#include "approx/analysis/normals_curvature.h"

namespace meshpro {

MeshReport report_mesh(const Mesh& mesh) {
  MeshReport r;
  r.vertices = mesh.num_vertices();
  r.edges = mesh.num_edges();
  r.faces = mesh.num_faces();
  for (Index v = 0; v < mesh.num_vertices(); ++v) r.isolated_vertices += mesh.is_isolated(v);
  for (Index f = 0; f < mesh.num_faces(); ++f) ++r.faces_by_degree[mesh.face_degree(f)];
  r.box = bounding_box(mesh);
  r.euler_characteristic = static_cast<long long>(r.vertices - r.isolated_vertices) - static_cast<long long>(r.edges) +
                           static_cast<long long>(r.faces);

  // Genus per component: (2 - chi - boundary loops) / 2.
  std::vector<Index> component;
  r.components = label_components(mesh, component);
  std::vector<long long> chi(r.components, 0), loops(r.components, 0);
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.is_isolated(v)) continue;
    const Index h = mesh.vertex_halfedge(v);
    const Index f = mesh.face(h) != kInvalid ? mesh.face(h) : mesh.face(Mesh::opposite(h));
    ++chi[component[f]];
  }
  std::vector<char> seen(mesh.num_halfedges(), 0);
  for (Index e = 0; e < mesh.num_edges(); ++e) {
    const Index h = Mesh::edge_halfedge(e);
    const Index f = mesh.face(h) != kInvalid ? mesh.face(h) : mesh.face(Mesh::opposite(h));
    --chi[component[f]];
  }
  for (Index f = 0; f < mesh.num_faces(); ++f) ++chi[component[f]];
  for (Index h = 0; h < mesh.num_halfedges(); ++h) {
    if (!mesh.is_boundary_halfedge(h) || seen[h]) continue;
    ++r.boundary_loops;
    ++loops[component[mesh.face(Mesh::opposite(h))]];
    for (Index g = h; !seen[g]; g = mesh.next(g)) seen[g] = 1, ++r.boundary_edges;
  }
  for (size_t c = 0; c < r.components; ++c) r.genus += (2 - chi[c] - loops[c]) / 2;
  r.closed = r.boundary_edges == 0;

  const Vec3 origin = r.box.center();
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    r.area += face_area(mesh, f);
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      r.volume += dot(mesh.position(a) - origin, cross(mesh.position(b) - origin, mesh.position(c) - origin)) / 6.0;
    });
  }
  if (mesh.num_edges() > 0) {
    r.min_edge = std::numeric_limits<double>::infinity();
    double sum = 0;
    for (Index e = 0; e < mesh.num_edges(); ++e) {
      const Index h = Mesh::edge_halfedge(e);
      const double l = distance(mesh.position(mesh.from_vertex(h)), mesh.position(mesh.to_vertex(h)));
      r.min_edge = std::min(r.min_edge, l);
      r.max_edge = std::max(r.max_edge, l);
      sum += l;
    }
    r.mean_edge = sum / static_cast<double>(mesh.num_edges());
  }
  const std::vector<double> k = vertex_gaussian_curvature(mesh);
  bool first = true;
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.is_isolated(v)) continue;
    if (first) r.min_curvature = r.max_curvature = k[v], first = false;
    r.min_curvature = std::min(r.min_curvature, k[v]);
    r.max_curvature = std::max(r.max_curvature, k[v]);
  }
  return r;
}

}  // namespace meshpro
