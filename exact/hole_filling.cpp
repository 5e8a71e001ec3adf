#include "exact/hole_filling.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iterator>
#include <map>
#include <optional>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "approx/analysis/components.h"
#include "approx/common/errors.h"
#include "exact/exact_mesh.h"
#include "exact/rounding.h"
#include "exact/self_intersection_removal.h"
#include "exact/self_intersections.h"

namespace meshpro::exact {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;
// Whether all the points lie in one plane, decided exactly (true when they are all on a line).
bool points_coplanar(const std::vector<Kernel::Point_3>& points) {
  size_t second = 1, third = 0;
  while (second < points.size() && points[second] == points[0]) ++second;
  for (size_t i = second + 1; i < points.size() && third == 0; ++i)
    if (!CGAL::collinear(points[0], points[second], points[i])) third = i;
  if (third == 0) return true;
  for (const auto& p : points)
    if (!CGAL::coplanar(points[0], points[second], points[third], p)) return false;
  return true;
}

// Whether every rim vertex lies in one plane, decided exactly.
bool is_planar_loop(const SurfaceMesh& sm, SurfaceMesh::Halfedge_index h) {
  std::vector<Kernel::Point_3> rim;
  for (auto g : CGAL::halfedges_around_face(h, sm)) rim.push_back(sm.point(sm.target(g)));
  return points_coplanar(rim);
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
    for (auto e : sm.edges()) constrained[e] = false;  // an earlier group's rims are not this one's
    for (auto f : faces)
      for (auto h : CGAL::halfedges_around_face(sm.halfedge(f), sm)) {
        const auto o = sm.opposite(h);
        constrained[sm.edge(h)] = sm.is_border(o) || !in_patch(sm.face(o));
      }
    // CGAL requires every protected edge (the rims, and the border where the surroundings end) to
    // be at most 4/3 of the target length; a longer one raises the target to fit, and where that
    // would coarsen the patch by more than half, the group stays as refined and faired.
    const double mean = sum / (last - first + 1);
    double longest = 0;
    for (auto e : sm.edges())
      if (constrained[e] || sm.is_border(e))
        longest = std::max(longest, std::sqrt(CGAL::squared_distance(sm.point(sm.source(sm.halfedge(e))),
                                                                     sm.point(sm.target(sm.halfedge(e))))));
    const double target = std::max(mean, 0.75 * longest * (1 + 1e-6));
    if (target > 1.5 * mean) {
      first = last + 1;
      continue;
    }
    // Without projection onto the patch as it was: that is the faired surface the relaxation moves
    // along anyway (a 53-edge hole in a sphere: the same largest distance from it, to 1e-4 of an
    // edge, and the same smallest angle), and the projection's closest-point queries were half the
    // remeshing's time.
    PMP::isotropic_remeshing(faces, target, sm,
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

// The shapes a hole's patch is tried in, best first; a hole whose patch crosses the mesh or another
// patch takes the next. Smooth: refined to the surroundings' density, faired (a non-planar rim) and
// remeshed. Refined: only refined. MinimalArea: CGAL's triangulation of the rim alone (Liepa's
// weight, the largest dihedral angle and then the area), no new point. FittedPlane: the 2D
// constrained Delaunay triangulation of the rim projected on its least-squares plane, where the rim
// lies near it (CGAL searches as MinimalArea otherwise).
enum class PatchShape { Smooth, Refined, MinimalArea, FittedPlane };
constexpr int kPatchShapes = 4;
const char* shape_name(PatchShape shape) {
  switch (shape) {
    case PatchShape::Smooth:
      return "smooth";
    case PatchShape::Refined:
      return "refined, unfaired";
    case PatchShape::MinimalArea:
      return "minimal-area";
    case PatchShape::FittedPlane:
      return "fitted-plane Delaunay";
  }
  return "";
}

struct Hole {
  Index key = kInvalid;  // the smallest edge index on its rim: the same hole in every attempt
  PatchShape shape = PatchShape::Smooth;
  size_t rim_edges = 0;
  Vec3 where;  // the rim's centroid, for messages
};

std::string hole_text(const Hole& hole) {
  char text[160];
  std::snprintf(text, sizeof text, "the hole of %zu rim edges at (%.6g, %.6g, %.6g)", hole.rim_edges, hole.where.x,
                hole.where.y, hole.where.z);
  return text;
}

// What one filling adds: points (numbered after the mesh's vertices) and triangles, each with the
// hole it fills.
struct Patches {
  std::vector<Vec3> points;
  std::vector<std::array<Index, 3>> triangles;
  std::vector<size_t> triangle_hole;  // into holes
  std::vector<Hole> holes;
  HoleFillingReport report;
};

// The boundary halfedges, from one pass over them all.
std::vector<Index> border_halfedges(const Mesh& mesh) {
  std::vector<Index> border;
  for (Index h = 0; h < mesh.num_halfedges(); ++h)
    if (mesh.is_boundary_halfedge(h)) border.push_back(h);
  return border;
}

using ShapeOf = std::function<PatchShape(Index hole_key)>;

Patches make_patches(const Mesh& mesh, const std::vector<Index>& border, const ShapeOf& shape_of) {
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
    Hole hole;
    for (auto g = h; !seen[g]; g = sm.next(g)) {
      seen[g] = true;
      const Index e = mesh.find_halfedge(original_of[sm.source(g)], original_of[sm.target(g)]);
      if (e == kInvalid || !mesh.is_boundary_edge(e >> 1)) continue;
      hole.key = std::min(hole.key, e >> 1);
      const auto& p = sm.point(sm.target(g));
      hole.where += Vec3(p.x(), p.y(), p.z());
      ++hole.rim_edges;
    }
    if (hole.key == kInvalid) continue;  // where the surroundings end
    hole.where = hole.where / static_cast<double>(hole.rim_edges);
    hole.shape = shape_of(hole.key);
    result.holes.push_back(hole);
    loops.push_back(h);
  }
  const size_t original_faces = sm.number_of_faces();
  std::vector<std::vector<SurfaceMesh::Face_index>> smooth_patches;
  for (size_t k = 0; k < loops.size(); ++k) {
    const auto h = loops[k];
    std::vector<SurfaceMesh::Face_index> faces;
    std::vector<SurfaceMesh::Vertex_index> added;
    ++report.holes;
    const bool planar = is_planar_loop(sm, h);
    report.planar += planar;
    const PatchShape shape = result.holes[k].shape;
    report.reshaped += shape != PatchShape::Smooth;
    if (shape == PatchShape::Smooth && !planar) {
      report.not_faired += !std::get<0>(
          PMP::triangulate_refine_and_fair_hole(sm, h, std::back_inserter(faces), std::back_inserter(added)));
    } else if (shape == PatchShape::Smooth || shape == PatchShape::Refined) {
      PMP::triangulate_and_refine_hole(sm, h, std::back_inserter(faces), std::back_inserter(added));
      report.not_faired += !planar;
    } else {
      PMP::triangulate_hole(
          sm, h, std::back_inserter(faces),
          CGAL::parameters::use_2d_constrained_delaunay_triangulation(shape == PatchShape::FittedPlane));
      report.not_faired += !planar;
    }
    if (shape == PatchShape::Smooth && !faces.empty()) smooth_patches.push_back(std::move(faces));
  }
  remesh_patches(sm, smooth_patches);
  // Which hole each patch face fills: the faces joined to the one on its rim across edges inside
  // the patches (the rims, kept by the remeshing, separate one patch from another).
  auto hole_of = sm.add_property_map<SurfaceMesh::Face_index, size_t>("f:meshpro_hole", SIZE_MAX).first;
  for (size_t k = 0; k < loops.size(); ++k) {
    const auto start = sm.face(loops[k]);
    if (start == SurfaceMesh::null_face() || hole_of[start] != SIZE_MAX) continue;
    std::vector<SurfaceMesh::Face_index> stack = {start};
    hole_of[start] = k;
    while (!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      for (auto g : CGAL::halfedges_around_face(sm.halfedge(f), sm)) {
        const auto n = sm.face(sm.opposite(g));
        if (n == SurfaceMesh::null_face() || size_t(n) < original_faces || hole_of[n] != SIZE_MAX) continue;
        hole_of[n] = k;
        stack.push_back(n);
      }
    }
  }
  sm.collect_garbage();  // the surroundings' vertices and faces stay first, in order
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
    result.triangle_hole.push_back(hole_of[f]);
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

// A triangle by its corners' positions, in an order of their own: the same key for a patch
// triangle and the face it became, whichever way the filled mesh was built.
using CornerKey = std::array<double, 9>;
CornerKey corner_key(std::array<Vec3, 3> corners) {
  std::sort(corners.begin(), corners.end(),
            [](const Vec3& a, const Vec3& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); });
  CornerKey key;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) key[3 * k + i] = corners[k][i] == 0 ? 0.0 : corners[k][i];
  return key;
}

// One filled mesh: the holes closed in place (undone by `closing`) or a rebuilt copy, and which of
// its faces are patch faces, with the hole of each (kOpenedLoop: a loop the rebuilding opened).
constexpr size_t kOpenedLoop = SIZE_MAX;
struct Filling {
  std::optional<Mesh::BorderClosing> closing;
  std::optional<Mesh> rebuilt;
  std::unordered_map<Index, size_t> hole_of_face;
  HoleFillingReport report;
  const Mesh& mesh(const Mesh& in_place) const { return rebuilt ? *rebuilt : in_place; }
};

// The usual case, in place: the patches fit the borders and take every border halfedge (close_borders
// takes each at most once), so the input keeps every face and vertex index and the patch faces
// follow in order.
bool fill_in_place(Mesh& mesh, const std::vector<Index>& border, const Patches& patches, Filling& filling) {
  auto closing = mesh.close_borders(patches.points, patches.triangles);
  if (!closing) return false;
  if (closing->claimed.size() != border.size()) {
    mesh.reopen_borders(*closing);
    return false;
  }
  for (size_t t = 0; t < patches.triangles.size(); ++t)
    filling.hole_of_face[static_cast<Index>(closing->faces + t)] = patches.triangle_hole[t];
  filling.closing = std::move(closing);
  filling.report = patches.report;
  return true;
}

// Patches that meet the mesh where it has no border to take (a rim through a vertex where two fans
// meet) go through the repairing build, on a copy. That can split a patch from the mesh in an edge
// or vertex that already had its faces, opening new, smaller loops; those are filled in turn
// (refined, unfaired), up to three times. The patch faces are found again by their corners.
Filling fill_by_rebuilding(const Mesh& mesh, const Patches& patches) {
  Filling filling;
  filling.report = patches.report;
  std::map<CornerKey, size_t> hole_of_key;
  const auto add_keys = [&hole_of_key](const Mesh& base, const Patches& p, bool opened) {
    const auto position = [&](Index v) {
      return v < base.num_vertices() ? base.position(v) : p.points[v - base.num_vertices()];
    };
    for (size_t t = 0; t < p.triangles.size(); ++t) {
      const auto& c = p.triangles[t];
      hole_of_key[corner_key({position(c[0]), position(c[1]), position(c[2])})] =
          opened ? kOpenedLoop : p.triangle_hole[t];
    }
  };
  add_keys(mesh, patches, false);
  Mesh filled = rebuilt_with(mesh, patches);
  for (int round = 0; round < 3 && !filled.is_closed(); ++round) {
    const Patches more = make_patches(filled, border_halfedges(filled), [](Index) { return PatchShape::Refined; });
    add_keys(filled, more, true);
    filled = rebuilt_with(filled, more);
    HoleFillingReport& r = filling.report;
    r.holes += more.report.holes;
    r.faces_added += more.report.faces_added;
    r.vertices_added += more.report.vertices_added;
    r.not_faired += more.report.holes;
    ++r.extra_rounds;
  }
  std::vector<Vec3> corners;
  for (Index f = 0; f < filled.num_faces(); ++f) {
    corners.clear();
    filled.for_each_face_halfedge(f, [&](Index h) { corners.push_back(filled.position(filled.to_vertex(h))); });
    if (corners.size() != 3) continue;
    const auto found = hole_of_key.find(corner_key({corners[0], corners[1], corners[2]}));
    if (found != hole_of_key.end()) filling.hole_of_face[f] = found->second;
  }
  filling.rebuilt = std::move(filled);
  return filling;
}

// The holes whose patch faces cross a face (of the mesh or of a patch), by the exact predicates on
// the doubles, sorted. The mesh's own faces are unchanged, so crossings among them are its own.
std::vector<size_t> crossing_holes(const Mesh& filled, const Filling& filling) {
  std::vector<Index> patch_faces;
  for (const auto& [f, hole] : filling.hole_of_face) patch_faces.push_back(f);
  std::sort(patch_faces.begin(), patch_faces.end());
  std::vector<size_t> holes;
  for (const auto& [f, g] : self_intersecting_face_pairs(filled, patch_faces))
    for (const Index face : {f, g})
      if (const auto found = filling.hole_of_face.find(face); found != filling.hole_of_face.end())
        holes.push_back(found->second);
  std::sort(holes.begin(), holes.end());
  holes.erase(std::unique(holes.begin(), holes.end()), holes.end());
  return holes;
}

// Where every shape of a patch crosses, the filled mesh is closed but not a solid free of
// crossings: its exact self-union cuts patch and mesh along their crossings and keeps what the
// surface encloses (winding number positive), rounded by the checked rounding.
Mesh cut_along_crossings(const Mesh& filled) {
  // The faces as they are, each with its own corners (a fanned polygon may share an edge with more
  // than one other face, which a halfedge mesh cannot hold); the arrangement welds equal points.
  ExactMesh solid = exact_faces_as_given(filled.to_soup());
  const SelfIntersectionReport cut = fix_self_intersections(solid, /*cancel_reversed_copies=*/true);
  if (!cut.self_union) throw PreconditionError("the filled mesh is not closed in the winding sense");
  if (solid.empty()) throw PreconditionError("the filled mesh encloses no volume");
  Mesh result = round_to_mesh(std::move(solid), "fixholes");
  if (!result.is_closed() || count_self_intersections(result) != 0)
    throw PreconditionError("its rounded self-union is not a closed surface free of crossings");
  return result;
}

// A part of the mesh with a border whose every vertex lies in one plane (decided exactly) cannot be
// closed without a patch lying on the part itself: its outline is a hole whose every patch covers
// the sheet, and the closed result encloses no volume. Returns the first such part's text, or "".
std::string flat_part_with_border(const Mesh& mesh) {
  std::vector<Index> component;
  const size_t parts = label_components(mesh, component);
  std::vector<std::vector<Kernel::Point_3>> corners(parts);  // the vertices of each part, once each
  std::vector<char> has_border(parts, 0), seen(mesh.num_vertices(), 0);
  for (Index f = 0; f < mesh.num_faces(); ++f)
    mesh.for_each_face_halfedge(f, [&](Index h) {
      has_border[component[f]] |= mesh.is_boundary_edge(h >> 1);
      if (const Index v = mesh.to_vertex(h); !seen[v]) {
        seen[v] = 1;
        const Vec3& p = mesh.position(v);
        corners[component[f]].emplace_back(p.x, p.y, p.z);
      }
    });
  for (size_t part = 0; part < parts; ++part) {
    if (has_border[part] && points_coplanar(corners[part]))
      return "part " + std::to_string(part + 1) + " of " + std::to_string(parts) + " (" +
             std::to_string(corners[part].size()) +
             " vertices) is flat: every vertex lies in one plane, so a patch over its outline would lie on the part "
             "itself and the closed result would enclose no volume";
  }
  return "";
}

std::string holes_list(const Patches& patches, const std::vector<size_t>& holes) {
  std::string text;
  size_t listed = 0;
  for (const size_t k : holes) {
    if (k == kOpenedLoop) continue;
    if (listed == 2) return text + ", ...";
    text += (listed++ ? "; " : "") + hole_text(patches.holes[k]);
  }
  return listed ? text : "loops that rebuilding the patches opened";
}
}  // namespace

HoleFillingReport fill_holes(Mesh& mesh, const HoleNotes& note) {
  const std::vector<Index> border = border_halfedges(mesh);
  if (border.empty()) return {};
  if (const std::string flat = flat_part_with_border(mesh); !flat.empty())
    throw PreconditionError("-fixholes: " + flat + "; -offset or -voxelremesh give a sheet thickness");
  // The shape each hole is tried in next, by its key; a hole whose patch crosses takes the next
  // shape, and the patches are made again (every hole's: making one costs a few rings around it).
  std::unordered_map<Index, PatchShape> next_shape;
  const ShapeOf shape_of = [&next_shape](Index key) {
    const auto found = next_shape.find(key);
    return found == next_shape.end() ? PatchShape::Smooth : found->second;
  };
  for (;;) {
    const Patches patches = make_patches(mesh, border, shape_of);
    Filling filling;
    if (!fill_in_place(mesh, border, patches, filling)) filling = fill_by_rebuilding(mesh, patches);
    const Mesh& filled = filling.mesh(mesh);
    const auto undo = [&] {
      if (filling.closing) mesh.reopen_borders(*filling.closing);
    };
    if (!filled.is_closed()) {
      undo();
      size_t boundary_edges = 0;
      for (Index e = 0; e < filled.num_edges(); ++e) boundary_edges += filled.is_boundary_edge(e);
      throw PreconditionError(
          "-fixholes: " + std::to_string(boundary_edges) +
          " boundary edges are left after filling every hole four times (rims that pass through vertices shared by "
          "several fans, or cross other faces); the result would not be closed. -fixcracks, -fixintersections or "
          "-voxelremesh may close this mesh");
    }
    const std::vector<size_t> crossing = crossing_holes(filled, filling);
    bool reshaped = false;
    for (const size_t k : crossing) {
      if (k == kOpenedLoop) continue;
      const Hole& hole = patches.holes[k];
      if (static_cast<int>(hole.shape) + 1 >= kPatchShapes) continue;
      const PatchShape next = static_cast<PatchShape>(static_cast<int>(hole.shape) + 1);
      next_shape[hole.key] = next;
      if (note)
        note(hole_text(hole) + ": its " + shape_name(hole.shape) + " patch crosses the mesh; next, " +
             shape_name(next));
      reshaped = true;
    }
    if (reshaped) {
      undo();
      continue;
    }
    HoleFillingReport report = filling.report;
    if (crossing.empty()) {
      if (filling.rebuilt) mesh = std::move(*filling.rebuilt);
      return report;
    }
    // Every shape of these patches crosses: cut along the crossings, or refuse with the mesh as it was.
    Mesh copy = filled;
    undo();
    const std::string which = holes_list(patches, crossing);
    if (note)
      for (const size_t k : crossing)
        if (k != kOpenedLoop) note(hole_text(patches.holes[k]) + ": every patch shape crosses the mesh; cutting");
    try {
      mesh = cut_along_crossings(copy);
    } catch (const Error& e) {
      std::string why = e.what();
      if (why.rfind("-fixintersections: ", 0) == 0) why.erase(0, std::string("-fixintersections: ").size());
      throw PreconditionError("-fixholes: the patches of " + std::to_string(crossing.size()) +
                              " holes cross the mesh in every shape tried (" + which +
                              "), and cutting them along the crossings failed: " + why);
    }
    report.cut_holes = crossing.size();
    return report;
  }
}

}  // namespace meshpro::exact
