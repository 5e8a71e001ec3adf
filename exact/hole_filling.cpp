#include "exact/hole_filling.h"


#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <iterator>
#include <vector>

#include "exact/self_intersections.h"

namespace meshpro::exact {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;
// Whether every rim vertex lies in one plane, decided exactly.
bool is_planar_loop(const SurfaceMesh& sm, SurfaceMesh::Halfedge_index h) {
  std::vector<const Kernel::Point_3*> rim;
  for (auto g : CGAL::halfedges_around_face(h, sm)) rim.push_back(&sm.point(sm.target(g)));
  size_t third = 0;
  for (size_t i = 2; i < rim.size() && third == 0; ++i)
    if (!CGAL::collinear(*rim[0], *rim[1], *rim[i])) third = i;
  if (third == 0) return true;
  for (const auto* p : rim)
    if (!CGAL::coplanar(*rim[0], *rim[1], *rim[third], *p)) return false;
  return true;
}
}  // namespace

namespace {
// Remeshes a patch isotropically at the rim's mean edge length, the rim itself kept: refinement
// and fairing give the right density, remeshing the well-shaped triangles.
void remesh_patch(SurfaceMesh& sm, const std::vector<SurfaceMesh::Face_index>& patch) {
  if (patch.empty()) return;
  std::vector<bool> in_patch(sm.number_of_faces() + sm.number_of_removed_faces(), false);
  for (auto f : patch) in_patch[f] = true;
  auto constrained = sm.add_property_map<SurfaceMesh::Edge_index, bool>("e:meshpro_rim", false).first;
  double rim_length = 0;
  size_t rim_edges = 0;
  for (auto f : patch)
    for (auto h : CGAL::halfedges_around_face(sm.halfedge(f), sm)) {
      const auto o = sm.opposite(h);
      if (sm.is_border(o) || !in_patch[sm.face(o)]) {
        constrained[sm.edge(h)] = true;
        rim_length += std::sqrt(CGAL::squared_distance(sm.point(sm.source(h)), sm.point(sm.target(h))));
        ++rim_edges;
      }
    }
  if (rim_edges > 0)
    PMP::isotropic_remeshing(patch, rim_length / rim_edges, sm,
                             CGAL::parameters::number_of_iterations(5).edge_is_constrained_map(constrained).protect_constraints(true));
  sm.remove_property_map(constrained);
}

// Back to our mesh: faces that came from one original polygon (fanned for CGAL, which refines
// only triangle meshes) are written as that polygon again; patch faces as they are.
Mesh to_mesh(const SurfaceMesh& sm, const Mesh& original, SurfaceMesh::Property_map<SurfaceMesh::Face_index, int64_t> origin) {
  PolygonSoup soup;
  std::vector<uint32_t> index(sm.number_of_vertices() + sm.number_of_removed_vertices());
  for (auto v : sm.vertices()) {
    const auto& p = sm.point(v);
    index[v] = static_cast<uint32_t>(soup.points.size());
    soup.points.push_back({p.x(), p.y(), p.z()});
  }
  std::vector<bool> written(original.num_faces(), false);
  for (auto f : sm.faces()) {
    const int64_t from = origin[f];
    if (from >= 0) {
      if (written[from]) continue;
      written[from] = true;
      // Original vertices keep their indices: they were added first and none is removed.
      original.for_each_face_halfedge(static_cast<Index>(from), [&](Index h) { soup.face_vertices.push_back(index[original.to_vertex(h)]); });
    } else {
      for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) soup.face_vertices.push_back(index[v]);
    }
    soup.close_face();
  }
  return Mesh::from_soup(soup);
}

HoleFillingReport fill(Mesh& mesh, bool allow_fairing) {
  HoleFillingReport report;
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vertex(mesh.num_vertices());
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    const Vec3& p = mesh.position(v);
    vertex[v] = sm.add_vertex(Kernel::Point_3(p.x, p.y, p.z));
  }
  auto origin = sm.add_property_map<SurfaceMesh::Face_index, int64_t>("f:meshpro_origin", -1).first;
  for (Index f = 0; f < mesh.num_faces(); ++f)
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      origin[sm.add_face(vertex[a], vertex[b], vertex[c])] = f;  // our mesh is manifold: every face goes in
    });
  // One border halfedge per loop, collected first: filling changes the border.
  std::vector<SurfaceMesh::Halfedge_index> loops;
  std::vector<bool> seen(sm.number_of_halfedges(), false);
  for (auto h : sm.halfedges()) {
    if (!sm.is_border(h) || seen[h]) continue;
    loops.push_back(h);
    for (auto g = h; !seen[g]; g = sm.next(g)) seen[g] = true;
  }
  const size_t original_faces = sm.number_of_faces();
  for (auto h : loops) {
    std::vector<SurfaceMesh::Face_index> faces;
    std::vector<SurfaceMesh::Vertex_index> added;
    ++report.holes;
    // Fairing continues the surrounding surface smoothly, which would bulge a flat cap: a planar
    // rim gets a patch in its plane.
    const bool planar = is_planar_loop(sm, h);
    if (planar || !allow_fairing) {
      PMP::triangulate_and_refine_hole(sm, h, std::back_inserter(faces), std::back_inserter(added));
      report.planar += planar;
      report.not_faired += !planar;
    } else {
      report.not_faired += !std::get<0>(PMP::triangulate_refine_and_fair_hole(sm, h, std::back_inserter(faces), std::back_inserter(added)));
    }
    remesh_patch(sm, faces);
  }
  sm.collect_garbage();
  report.faces_added = sm.number_of_faces() - original_faces;
  report.vertices_added = sm.number_of_vertices() - mesh.num_vertices();
  mesh = to_mesh(sm, mesh, origin);
  return report;
}
}  // namespace

HoleFillingReport fill_holes(Mesh& mesh) {
  if (mesh.is_closed()) return {};
  Mesh filled = mesh;
  HoleFillingReport report = fill(filled, true);
  // Faired patches of neighbouring holes can bulge into one another (a band cut out of a sphere);
  // then every patch is made without fairing.
  if (count_self_intersections(filled) > count_self_intersections(mesh)) {
    filled = mesh;
    report = fill(filled, false);
  }
  mesh = std::move(filled);
  return report;
}

}  // namespace meshpro::exact
