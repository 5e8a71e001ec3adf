#include "exact/self_intersection_removal.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <algorithm>
#include <exception>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "approx/errors.h"
#include "exact/exact_mesh_impl.h"

namespace meshpro::exact {

namespace PMP = CGAL::Polygon_mesh_processing;

bool remove_self_intersections(SurfaceMesh& mesh) {
  fan_triangulate(mesh);
  // CGAL's autorefinement needs proper triangles (on zero-area ones it runs for minutes).
  if (const size_t left = remove_degenerate_triangles(mesh); left > 0)
    throw PreconditionError("-fixintersections: " + std::to_string(left) +
                            " zero-area faces could not be removed, and self-intersection removal needs proper triangles");
  const bool all_removed = PMP::experimental::autorefine_and_remove_self_intersections(mesh);
  mesh.collect_garbage();
  return all_removed;
}

namespace {
// CGAL's local repair, for what autorefinement cannot cut: the faces around each intersection are
// removed and the holes refilled and smoothed until nothing crosses. It constructs in doubles (the
// refilling solves for smooth patches), so it runs on the rounded mesh; the result is accepted
// only if the exact predicates find no crossing in it and it is closed when the input was.
// Returns whether it succeeded; `mesh` is replaced only then, `failure` says why not otherwise.
bool repair_by_refilling(SurfaceMesh& mesh, size_t& replaced_faces, std::string& failure) {
  failure = "removing and refilling the crossing regions failed too";
  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  using DoubleMesh = CGAL::Surface_mesh<Epick::Point_3>;
  DoubleMesh doubles;
  std::vector<DoubleMesh::Vertex_index> vertex(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    vertex[v] = doubles.add_vertex({round_coordinate(p.x()), round_coordinate(p.y()), round_coordinate(p.z())});
  }
  for (auto f : mesh.faces()) {
    std::vector<DoubleMesh::Vertex_index> corners;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) corners.push_back(vertex[v]);
    if (doubles.add_face(corners) == DoubleMesh::null_face()) return false;
  }
  // Refilling replaces the crossing regions; when they are most of the mesh, no shape would be
  // left to keep (and CGAL's repair spends many seconds failing).
  std::vector<std::pair<DoubleMesh::Face_index, DoubleMesh::Face_index>> pairs;
  PMP::self_intersections(doubles, std::back_inserter(pairs));
  std::vector<char> crossing(doubles.number_of_faces(), 0);
  for (const auto& [f, g] : pairs) crossing[f] = crossing[g] = 1;
  const size_t crossing_faces = std::count(crossing.begin(), crossing.end(), 1);
  if (crossing_faces * 4 > doubles.number_of_faces()) {
    failure = std::to_string(crossing_faces) + " of its " + std::to_string(doubles.number_of_faces()) +
              " faces cross others, too many to remove and refill";
    return false;
  }
  const bool was_closed = CGAL::is_closed(doubles);
  const size_t faces_before = doubles.number_of_faces();
  try {
    if (!PMP::experimental::remove_self_intersections(doubles)) return false;
  } catch (const std::exception&) {
    return false;  // a precondition of CGAL's repair (checked in debug builds) failed
  }
  doubles.collect_garbage();
  if (doubles.is_empty() || PMP::does_self_intersect(doubles) || (was_closed && !CGAL::is_closed(doubles))) return false;
  replaced_faces = faces_before > doubles.number_of_faces() ? faces_before - doubles.number_of_faces() : 0;
  SurfaceMesh exact_mesh;
  std::vector<SurfaceMesh::Vertex_index> back(doubles.number_of_vertices());
  for (auto v : doubles.vertices()) {
    const auto& p = doubles.point(v);
    back[v] = exact_mesh.add_vertex(Point(p.x(), p.y(), p.z()));
  }
  for (auto f : doubles.faces()) {
    std::vector<SurfaceMesh::Vertex_index> corners;
    for (auto v : CGAL::vertices_around_face(doubles.halfedge(f), doubles)) corners.push_back(back[v]);
    exact_mesh.add_face(corners);
  }
  mesh = std::move(exact_mesh);
  return true;
}
}  // namespace

namespace {
// Whether a face that crosses another has a corner where two distinct vertices sit at one point (a
// seam cut open, copies of a split non-manifold vertex). CGAL's autorefinement treats the faces
// there as crossing and, in this version, can crash on them (a segmentation fault).
bool crosses_at_coincident_vertices(const SurfaceMesh& mesh) {
  PointMap<int> copies;
  for (auto v : mesh.vertices()) ++copies[mesh.point(v)];
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  PMP::self_intersections(mesh, std::back_inserter(pairs));
  for (const auto& pair : pairs)
    for (const auto f : {pair.first, pair.second})
      for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        if (copies[mesh.point(v)] > 1) return true;
  return false;
}
}  // namespace

SelfIntersectionReport fix_self_intersections(ExactMesh& mesh) {
  SelfIntersectionReport report;
  SurfaceMesh& surface = mesh.impl().mesh;
  const SurfaceMesh input = surface;
  fan_triangulate(surface);
  if (mesh.free_of_self_intersections || !PMP::does_self_intersect(surface)) {
    surface = input;  // nothing to cut: the mesh passes through untouched
    mesh.free_of_self_intersections = true;
    return report;
  }
  std::string refusal;
  try {
    if (crosses_at_coincident_vertices(surface))
      throw PreconditionError("-fixintersections: the mesh has distinct vertices at the same point (seams, or copies "
                              "of split non-manifold vertices) where it crosses itself, which CGAL's autorefinement "
                              "cannot cut; -fixcracks can weld them first, or -voxelremesh h makes a watertight copy without crossings");
    if (remove_self_intersections(surface)) {
      mesh.free_of_self_intersections = true;
      return report;
    }
    refusal = "some self-intersections could not be removed (the faces meet in a configuration that leaves no outer surface)";
  } catch (const PreconditionError&) {
    surface = input;
    throw;
  } catch (const std::exception& e) {
    // CGAL throws when three faces meet at one intersection point, or an intersection edge would
    // have more than two faces.
    refusal = std::string("CGAL's autorefinement cannot cut these intersections (") + e.what() +
              ": three or more faces meet at one intersection point or edge)";
  }
  surface = input;
  fan_triangulate(surface);
  // Zero-area faces were removable (remove_self_intersections got past them); CGAL's repair
  // requires that, unchecked in release builds.
  remove_degenerate_triangles(surface);
  std::string failure;
  if (!repair_by_refilling(surface, report.refilled_faces, failure)) {
    surface = input;
    throw PreconditionError("-fixintersections: " + refusal + ", and " + failure +
                            "; -voxelremesh h makes a watertight copy without crossings");
  }
  report.refilled = true;
  report.why_refilled = refusal;
  mesh.free_of_self_intersections = true;
  return report;
}

}  // namespace meshpro::exact
