#include "exact/hole_filling.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <numeric>
#include <unordered_set>
#include <vector>

#include "approx/common/errors.h"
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
// Remeshes the patches isotropically at their rims' mean edge length, the rims kept: refinement and
// fairing give the right density, remeshing the well-shaped triangles. Each call of CGAL's remesher
// costs time in proportion to the whole mesh, so patches of similar density (rim lengths within a
// factor of 1.5) are remeshed together: a scan with a hundred holes pays a few calls, not a hundred.
void remesh_patches(SurfaceMesh& sm, const std::vector<std::vector<SurfaceMesh::Face_index>>& patches) {
  std::vector<bool> patch_face(sm.number_of_faces() + sm.number_of_removed_faces(), false);
  for (const auto& patch : patches)
    for (auto f : patch) patch_face[f] = true;
  // Faces the remeshing of an earlier group made lie inside that group's patches.
  const auto in_patch = [&](SurfaceMesh::Face_index f) { return f >= patch_face.size() || patch_face[f]; };
  struct Rim {
    double mean_length;
    size_t patch;
  };
  std::vector<Rim> rims;
  for (size_t k = 0; k < patches.size(); ++k) {
    double length = 0;
    size_t edges = 0;
    for (auto f : patches[k])
      for (auto h : CGAL::halfedges_around_face(sm.halfedge(f), sm)) {
        const auto o = sm.opposite(h);
        if (sm.is_border(o) || !in_patch(sm.face(o))) {
          length += std::sqrt(CGAL::squared_distance(sm.point(sm.source(h)), sm.point(sm.target(h))));
          ++edges;
        }
      }
    if (edges > 0 && length > 0) rims.push_back({length / edges, k});
  }
  std::sort(rims.begin(), rims.end(), [](const Rim& a, const Rim& b) { return a.mean_length < b.mean_length; });
  auto constrained = sm.add_property_map<SurfaceMesh::Edge_index, bool>("e:meshpro_rim", false).first;
  for (size_t first = 0; first < rims.size();) {
    size_t last = first;
    while (last + 1 < rims.size() && rims[last + 1].mean_length <= 1.5 * rims[first].mean_length) ++last;
    std::vector<SurfaceMesh::Face_index> faces;
    double sum = 0;
    for (size_t r = first; r <= last; ++r) {
      const auto& patch = patches[rims[r].patch];
      faces.insert(faces.end(), patch.begin(), patch.end());
      sum += rims[r].mean_length;
    }
    for (auto f : faces)
      for (auto h : CGAL::halfedges_around_face(sm.halfedge(f), sm)) {
        const auto o = sm.opposite(h);
        constrained[sm.edge(h)] = sm.is_border(o) || !in_patch(sm.face(o));
      }
    // Without projection onto the patch as it was: that is the faired surface the relaxation moves
    // along anyway (a 53-edge hole in a sphere: the same largest distance from it, to 1e-4 of an
    // edge, and the same smallest angle), and the projection's closest-point queries were half the
    // remeshing's time.
    PMP::isotropic_remeshing(faces, sum / (last - first + 1), sm,
                             CGAL::parameters::number_of_iterations(5)
                                 .edge_is_constrained_map(constrained)
                                 .protect_constraints(true)
                                 .do_project(false));
    first = last + 1;
  }
  sm.remove_property_map(constrained);
}

// Back to our mesh: faces that came from one original polygon (fanned for CGAL, which refines
// only triangle meshes) are written as that polygon again; patch faces as they are.
// The faces within kRings rings of a hole's rim: all that filling, refining, fairing (whose
// bi-Laplacian reaches two rings past the patch) and remeshing the patch read or change.
constexpr int kRings = 3;
// In face order, as a list: the surroundings are a few hundred faces of a million.
std::vector<Index> surroundings_of_holes(const Mesh& mesh, const std::vector<Index>& border) {
  std::vector<char> near_vertex(mesh.num_vertices(), 0), near_face(mesh.num_faces(), 0);
  std::vector<Index> faces;
  std::vector<Index> frontier;
  for (const Index h : border)
    if (const Index v = mesh.to_vertex(h); !near_vertex[v]) near_vertex[v] = 1, frontier.push_back(v);
  for (int ring = 0; ring < kRings; ++ring) {
    std::vector<Index> next;
    for (Index v : frontier) {
      const Index start = mesh.vertex_halfedge(v);
      Index h = start;
      do {
        const Index f = mesh.face(h);
        if (f != kInvalid && !near_face[f]) near_face[f] = 1, faces.push_back(f);
        const Index w = mesh.to_vertex(h);
        if (!near_vertex[w]) near_vertex[w] = 1, next.push_back(w);
        h = mesh.next(Mesh::opposite(h));
      } while (h != start);
    }
    frontier.swap(next);
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

// What one filling adds: points (numbered after the mesh's vertices) and triangles.
struct Patches {
  std::vector<Vec3> points;
  std::vector<std::array<Index, 3>> triangles;
  HoleFillingReport report;
};

// The boundary halfedges, from one pass over them all.
std::vector<Index> border_halfedges(const Mesh& mesh) {
  std::vector<Index> border;
  for (Index h = 0; h < mesh.num_halfedges(); ++h)
    if (mesh.is_boundary_halfedge(h)) border.push_back(h);
  return border;
}

Patches make_patches(const Mesh& mesh, const std::vector<Index>& border, bool allow_fairing) {
  Patches result;
  HoleFillingReport& report = result.report;
  // Only the holes' surroundings become a CGAL mesh; the rest is passed through.
  const std::vector<Index> near_faces = surroundings_of_holes(mesh, border);
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vertex(mesh.num_vertices());
  std::vector<Index> original_of;  // sm vertex -> mesh vertex, for the surroundings' vertices
  for (const Index f : near_faces)
    mesh.for_each_face_halfedge(f, [&](Index h) {
      const Index v = mesh.to_vertex(h);
      if (vertex[v] != SurfaceMesh::null_vertex()) return;
      const Vec3& p = mesh.position(v);
      vertex[v] = sm.add_vertex(Kernel::Point_3(p.x, p.y, p.z));
      original_of.push_back(v);
    });
  std::unordered_set<uint64_t> edges;
  const auto key = [](Index u, Index w) { return u < w ? (uint64_t{u} << 32) | w : (uint64_t{w} << 32) | u; };
  for (const Index f : near_faces)
    mesh.for_each_face_halfedge(f, [&](Index h) { edges.insert(key(mesh.from_vertex(h), mesh.to_vertex(h))); });
  std::vector<Index> corners;
  for (const Index f : near_faces) {
    corners.clear();
    mesh.for_each_face_halfedge(f, [&](Index h) { corners.push_back(mesh.to_vertex(h)); });
    // Fanned from a corner whose diagonals are no edges already (on a face that is not convex a
    // diagonal can coincide with an edge of a neighbour).
    const size_t n = corners.size();
    size_t start = 0;
    for (; start < n && n > 3; ++start) {
      bool all_new = true;
      for (size_t k = 2; k + 1 < n && all_new; ++k)
        all_new = !edges.count(key(corners[start], corners[(start + k) % n]));
      if (all_new) break;
    }
    if (start == n) start = 0;  // every fan reuses an edge: Surface_mesh will say so below
    for (size_t k = 1; k + 1 < n; ++k) {
      const auto added =
          sm.add_face(vertex[corners[start]], vertex[corners[(start + k) % n]], vertex[corners[(start + k + 1) % n]]);
      if (added == SurfaceMesh::null_face())
        throw PreconditionError("-fixholes: CGAL's surface mesh refused face " + std::to_string(f) +
                                " (a triangle of it would reuse an edge side another face has, or join fans it cannot "
                                "relink); -voxelremesh h makes a watertight copy");
    }
  }
  // The holes are the border loops on boundary edges of the mesh; the others are where the
  // surroundings end.
  std::vector<SurfaceMesh::Halfedge_index> loops;
  std::vector<bool> seen(sm.number_of_halfedges(), false);
  for (auto h : sm.halfedges()) {
    if (!sm.is_border(h) || seen[h]) continue;
    for (auto g = h; !seen[g]; g = sm.next(g)) seen[g] = true;
    const Index from = original_of[sm.source(h)], to = original_of[sm.target(h)];
    const Index e = mesh.find_halfedge(from, to);
    if (e != kInvalid && mesh.is_boundary_edge(e >> 1)) loops.push_back(h);
  }
  const size_t original_faces = sm.number_of_faces();
  std::vector<std::vector<SurfaceMesh::Face_index>> patches;
  for (auto h : loops) {
    std::vector<SurfaceMesh::Face_index> faces;
    std::vector<SurfaceMesh::Vertex_index> added;
    ++report.holes;
    const bool planar = is_planar_loop(sm, h);
    if (planar || !allow_fairing) {
      PMP::triangulate_and_refine_hole(sm, h, std::back_inserter(faces), std::back_inserter(added));
      report.planar += planar;
      report.not_faired += !planar;
    } else {
      report.not_faired += !std::get<0>(
          PMP::triangulate_refine_and_fair_hole(sm, h, std::back_inserter(faces), std::back_inserter(added)));
    }
    if (!faces.empty()) patches.push_back(std::move(faces));
  }
  remesh_patches(sm, patches);
  sm.collect_garbage();  // the surroundings' vertices stay first, in order
  // The patches' points after the mesh's vertices, in the order CGAL holds them.
  std::vector<Index> index(sm.number_of_vertices());
  for (auto v : sm.vertices()) {
    if (size_t(v) < original_of.size()) {
      index[v] = original_of[v];
      continue;
    }
    const auto& p = sm.point(v);
    index[v] = static_cast<Index>(mesh.num_vertices() + result.points.size());
    result.points.push_back({p.x(), p.y(), p.z()});
  }
  for (auto f : sm.faces()) {
    if (size_t(f) < original_faces) continue;  // the surroundings' own (fanned) faces
    std::array<Index, 3> triangle;
    size_t n = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) triangle[n++ % 3] = index[v];
    if (n != 3) throw PreconditionError("-fixholes: CGAL's hole filler made a face of " + std::to_string(n) + " sides");
    result.triangles.push_back(triangle);
  }
  report.faces_added = result.triangles.size();
  report.vertices_added = result.points.size();
  return result;
}

// The mesh as it was plus the patches, through the repairing build: a patch that only doubles a
// face (the hole of a lone triangle) is dropped as a duplicate, and the hole stays open, to be
// refused. For patches that do not fit the borders as they are (see Mesh::close_borders).
Mesh rebuilt_with(const Mesh& mesh, const Patches& patches) {
  PolygonSoup soup = mesh.to_soup();
  soup.points.insert(soup.points.end(), patches.points.begin(), patches.points.end());
  for (const auto& t : patches.triangles) {
    soup.face_vertices.insert(soup.face_vertices.end(), t.begin(), t.end());
    soup.close_face();
  }
  return Mesh::from_soup(soup, nullptr, /*points_distinct=*/true);
}

HoleFillingReport fill_by_rebuilding(Mesh& mesh, bool allow_fairing) {
  const Patches patches = make_patches(mesh, border_halfedges(mesh), allow_fairing);
  mesh = rebuilt_with(mesh, patches);
  return patches.report;
}

// The faces with a corner on a rim vertex of the input or on a vertex the filling added (beyond
// the input's vertices, which keep their indices): all the filling can have changed, so the only
// faces whose crossings can differ.
std::vector<char> faces_at_rims(const Mesh& mesh, const std::vector<char>& rim) {
  std::vector<char> near(mesh.num_faces(), 0);
  for (Index f = 0; f < mesh.num_faces(); ++f)
    mesh.for_each_face_halfedge(f, [&](Index h) {
      const Index v = mesh.to_vertex(h);
      if (v >= rim.size() || rim[v]) near[f] = 1;
    });
  return near;
}

// Whether any face from `first_new` on crosses another face. The faces before it are the input's,
// unchanged, so crossings among them are the input's own.
bool new_faces_cross(const Mesh& mesh, size_t first_new) {
  std::vector<Index> added(mesh.num_faces() - first_new);
  std::iota(added.begin(), added.end(), static_cast<Index>(first_new));
  return !self_intersecting_face_pairs(mesh, added).empty();
}

// The usual case, in place: the (faired) patches fit the borders, so only their faces are new and
// only crossings with them need a search. False, with the mesh unchanged, when the patches do not
// fit or leave it open.
bool fill_in_place(Mesh& mesh, const std::vector<Index>& border, const Patches& faired, HoleFillingReport& report) {
  Patches patches = faired;
  auto closing = mesh.close_borders(patches.points, patches.triangles);
  if (!closing) return false;
  // Faired patches of neighbouring holes can bulge into one another (a band cut out of a sphere);
  // then every patch is made without fairing.
  if (patches.report.holes > patches.report.planar && new_faces_cross(mesh, closing->faces)) {
    mesh.reopen_borders(*closing);
    patches = make_patches(mesh, border, false);
    closing = mesh.close_borders(patches.points, patches.triangles);
    if (!closing) return false;
  }
  // Closed when every border halfedge was taken (close_borders takes each at most once).
  if (closing->claimed.size() != border.size()) {
    mesh.reopen_borders(*closing);
    return false;
  }
  report = patches.report;
  return true;
}
}  // namespace

HoleFillingReport fill_holes(Mesh& mesh) {
  const std::vector<Index> border = border_halfedges(mesh);
  if (border.empty()) return {};
  const Patches faired = make_patches(mesh, border, true);
  HoleFillingReport report;
  if (fill_in_place(mesh, border, faired, report)) return report;
  // Patches that meet the mesh where it has no border to take (a rim through a vertex where two
  // fans meet) go through the repairing build, on a copy kept until the result is known closed.
  // The mesh is as it was, so the faired patches made for it serve.
  Mesh filled = rebuilt_with(mesh, faired);
  report = faired.report;
  // Only crossings at the rims can have changed.
  std::vector<char> rim(mesh.num_vertices(), 0);
  for (Index v = 0; v < mesh.num_vertices(); ++v) rim[v] = mesh.is_boundary_vertex(v);
  if (self_intersecting_face_pairs(filled, faces_at_rims(filled, rim)).size() >
      self_intersecting_face_pairs(mesh, faces_at_rims(mesh, rim)).size()) {
    filled = mesh;
    report = fill_by_rebuilding(filled, false);
  }
  // A patch can meet the rest of the mesh in an edge or a vertex that already had its faces (a rim
  // through a vertex where two fans meet); rebuilding then splits it apart, which opens new, smaller
  // loops. Those are filled in turn, unfaired.
  for (int round = 0; round < 3 && !filled.is_closed(); ++round) {
    const HoleFillingReport more = fill_by_rebuilding(filled, false);
    report.holes += more.holes;
    report.faces_added += more.faces_added;
    report.vertices_added += more.vertices_added;
    report.not_faired += more.holes;
    ++report.extra_rounds;
  }
  if (!filled.is_closed()) {
    size_t boundary_edges = 0;
    for (Index e = 0; e < filled.num_edges(); ++e) boundary_edges += filled.is_boundary_edge(e);
    throw PreconditionError("-fixholes: " + std::to_string(boundary_edges) +
                            " boundary edges are left after filling every hole four times (rims that pass through "
                            "vertices shared by several fans, or cross other faces); the result would not be closed. "
                            "-fixcracks, -fixintersections or -voxelremesh may close this mesh");
  }
  mesh = std::move(filled);
  return report;
}

}  // namespace meshpro::exact
