#include "exact/boolean.h"

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <future>
#include <map>

#include "approx/common/errors.h"
#include "approx/mesh/disjoint_sets.h"
#include "exact/exact_mesh_impl.h"
#include "exact/self_intersections.h"

namespace meshpro::exact {

namespace PMP = CGAL::Polygon_mesh_processing;

namespace {
using FaceIndex = SurfaceMesh::Face_index;
using EdgeIndex = SurfaceMesh::Edge_index;
using Vector = Kernel::Vector_3;

const char* op_name(BooleanOp op) {
  switch (op) {
    case BooleanOp::Union:
      return "-union";
    case BooleanOp::Intersection:
      return "-intersect";
    case BooleanOp::Difference:
      return "-subtract";
  }
  return "";
}

std::array<const Point*, 3> triangle(const SurfaceMesh& mesh, FaceIndex f) {
  const auto h = mesh.halfedge(f);
  return {&mesh.point(mesh.source(h)), &mesh.point(mesh.target(h)), &mesh.point(mesh.target(mesh.next(h)))};
}

Vector normal(const std::array<const Point*, 3>& t) { return CGAL::cross_product(*t[1] - *t[0], *t[2] - *t[0]); }

// Where the faces of one corefined mesh lie with respect to the other solid.
enum class Location { Inside, Outside, SameSide, OppositeSide };

// Classifies every face of `mesh` (corefined with `other`) patch by patch: patches are bounded by
// the intersection edges, so each lies entirely inside, outside, or on the other surface.
std::vector<Location> classify_faces(const SurfaceMesh& mesh, const SurfaceMesh& other,
                                     SurfaceMesh::Property_map<EdgeIndex, bool> constrained) {
  std::vector<size_t> patch(mesh.number_of_faces());
  auto patch_map = CGAL::make_property_map(patch);
  const size_t num_patches =
      PMP::connected_components(mesh, patch_map, PMP::parameters::edge_is_constrained_map(constrained));
  std::vector<FaceIndex> representative(num_patches, SurfaceMesh::null_face());
  for (auto f : mesh.faces())
    if (representative[patch[f]] == SurfaceMesh::null_face()) representative[patch[f]] = f;

  std::vector<Location> patch_location(num_patches, Location::Outside);
  std::vector<Point> probe(num_patches);
  std::vector<size_t> on_surface;  // patches whose probe lies on the other surface
  const CGAL::Side_of_triangle_mesh<SurfaceMesh, Kernel> side_of_other(other);
  for (size_t p = 0; p < num_patches; ++p) {
    const auto t = triangle(mesh, representative[p]);
    probe[p] = CGAL::centroid(*t[0], *t[1], *t[2]);
    switch (side_of_other(probe[p])) {
      case CGAL::ON_BOUNDED_SIDE:
        patch_location[p] = Location::Inside;
        break;
      case CGAL::ON_UNBOUNDED_SIDE:
        patch_location[p] = Location::Outside;
        break;
      case CGAL::ON_BOUNDARY:
        on_surface.push_back(p);
        break;
    }
  }
  // A patch on the other surface: compare its orientation with the other face containing its
  // probe (found through bounding boxes, then decided exactly).
  if (!on_surface.empty()) {
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, size_t>;
    std::vector<Box> probes, faces;
    for (size_t p : on_surface) probes.emplace_back(probe[p].bbox(), p);
    for (auto f : other.faces()) {
      const auto t = triangle(other, f);
      faces.emplace_back(t[0]->bbox() + t[1]->bbox() + t[2]->bbox(), size_t(f));
    }
    std::vector<bool> decided(num_patches, false);
    CGAL::box_intersection_d(
        probes.begin(), probes.end(), faces.begin(), faces.end(), [&](const Box& pb, const Box& fb) {
          const size_t p = pb.info();
          if (decided[p]) return;
          const auto t = triangle(other, FaceIndex(static_cast<SurfaceMesh::size_type>(fb.info())));
          if (!Kernel::Triangle_3(*t[0], *t[1], *t[2]).has_on(probe[p])) return;
          const bool same = CGAL::sign(normal(t) * normal(triangle(mesh, representative[p]))) == CGAL::POSITIVE;
          patch_location[p] = same ? Location::SameSide : Location::OppositeSide;
          decided[p] = true;
        });
  }
  std::vector<Location> location(mesh.number_of_faces());
  for (auto f : mesh.faces()) location[f] = patch_location[patch[f]];
  return location;
}

// The order of directions about `axis`, counter-clockwise seen from its tip, starting at `start`
// (0 for `start` itself); only the components perpendicular to the axis count.
struct AboutAxis {
  Vector axis, start;
  // 0: along start; 1: the half-turn counter-clockwise of it; 2: opposite start; 3: the rest.
  int half(const Vector& d) const {
    const CGAL::Sign turn = CGAL::sign(CGAL::determinant(start, d, axis));
    if (turn == CGAL::POSITIVE) return 1;
    if (turn == CGAL::NEGATIVE) return 3;
    // In the plane of start and the axis: same or opposite side, from the perpendicular parts.
    return CGAL::sign((start * d) * (axis * axis) - (start * axis) * (d * axis)) == CGAL::POSITIVE ? 0 : 2;
  }
  bool less(const Vector& a, const Vector& b) const {
    const int ha = half(a), hb = half(b);
    if (ha != hb) return ha < hb;
    return CGAL::sign(CGAL::determinant(a, b, axis)) == CGAL::POSITIVE;
  }
};

// A closed, consistently oriented triangle soup whose surface touches itself along edges (four or
// more faces at an edge, as where a solid is pinched along a line) as a valid mesh: at each such
// edge the faces are paired radially, each face with its neighbour across the solid's inside,
// and every vertex gets one copy per fan of faces joined through edges. Returns false when the
// soup is not of that kind (an odd or unbalanced edge, faces at one angle), leaving `out` alone.
bool build_pinched_solid(const std::vector<Point>& points, const std::vector<std::vector<size_t>>& faces,
                         SurfaceMesh& out) {
  // Each face's directed edges, grouped by undirected edge.
  std::map<std::pair<size_t, size_t>, std::vector<std::pair<size_t, int>>> edge_faces;  // -> (face, corner)
  for (size_t f = 0; f < faces.size(); ++f) {
    if (faces[f].size() != 3) return false;
    for (int k = 0; k < 3; ++k) {
      const size_t u = faces[f][k], v = faces[f][(k + 1) % 3];
      edge_faces[{std::min(u, v), std::max(u, v)}].push_back({f, k});
    }
  }
  DisjointSets corners(3 * faces.size());  // corner 3f + k is vertex faces[f][k] in face f
  auto join = [&](size_t f, int k, size_t g, int l) {
    // Directed edges (k -> k+1) in f and (l -> l+1) in g run opposite ways: f's corner k meets
    // g's corner l + 1, and f's k + 1 meets g's l.
    corners.unite(static_cast<Index>(3 * f + k), static_cast<Index>(3 * g + (l + 1) % 3));
    corners.unite(static_cast<Index>(3 * f + (k + 1) % 3), static_cast<Index>(3 * g + l));
  };
  for (const auto& [edge, incident] : edge_faces) {
    const size_t u = edge.first, v = edge.second;  // not a structured binding: lambdas capture u
    auto runs_forward = [&](const std::pair<size_t, int>& c) { return faces[c.first][c.second] == u; };
    size_t forward = 0;
    for (const auto& c : incident) forward += runs_forward(c);
    if (2 * forward != incident.size()) return false;
    if (incident.size() == 2) {
      join(incident[0].first, incident[0].second, incident[1].first, incident[1].second);
      continue;
    }
    // Around the axis u -> v: a face running v -> u has the inside counter-clockwise of it, up to
    // the next face, which must run u -> v.
    const Vector axis = points[v] - points[u];
    auto third = [&](const std::pair<size_t, int>& c) {
      return points[faces[c.first][(c.second + 2) % 3]] - points[u];
    };
    const AboutAxis order{axis, third(incident[0])};
    std::vector<std::pair<size_t, int>> sorted = incident;
    std::sort(sorted.begin(), sorted.end(),
              [&](const auto& a, const auto& b) { return order.less(third(a), third(b)); });
    for (size_t i = 0; i < sorted.size(); ++i) {
      const auto& next = sorted[(i + 1) % sorted.size()];
      if (!order.less(third(sorted[i]), third(next)) && i + 1 < sorted.size()) return false;  // two faces at one angle
      if (runs_forward(sorted[i]) == runs_forward(next)) return false;
      if (!runs_forward(sorted[i])) join(sorted[i].first, sorted[i].second, next.first, next.second);
    }
  }
  // One point copy per fan.
  std::map<Index, size_t> copy_of_fan;
  std::vector<Point> copies;
  std::vector<std::vector<size_t>> manifold_faces(faces.size(), std::vector<size_t>(3));
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto [it, inserted] = copy_of_fan.emplace(corners.find(static_cast<Index>(3 * f + k)), copies.size());
      if (inserted) copies.push_back(points[faces[f][k]]);
      manifold_faces[f][k] = it->second;
    }
  SurfaceMesh built;
  if (!PMP::is_polygon_soup_a_polygon_mesh(manifold_faces)) return false;
  PMP::polygon_soup_to_polygon_mesh(copies, manifold_faces, built);
  out = std::move(built);
  return true;
}

// The general path: corefine, classify, select, and build the result from a soup, duplicating
// the edges and vertices where the result touches itself.
bool general_boolean(const SurfaceMesh& a_in, const SurfaceMesh& b_in, BooleanOp op, SurfaceMesh& out) {
  SurfaceMesh a = a_in, b = b_in;
  auto constrained_a = a.add_property_map<EdgeIndex, bool>("e:meshpro_constrained", false).first;
  auto constrained_b = b.add_property_map<EdgeIndex, bool>("e:meshpro_constrained", false).first;
  PMP::corefine(a, b, PMP::parameters::edge_is_constrained_map(constrained_a),
                PMP::parameters::edge_is_constrained_map(constrained_b));
  a.collect_garbage();
  b.collect_garbage();
  const std::vector<Location> in_b = classify_faces(a, b, constrained_a);
  const std::vector<Location> in_a = classify_faces(b, a, constrained_b);

  // Which faces the result keeps. Where the surfaces coincide, a's copy stands for both.
  auto keep_from_a = [op](Location l) {
    switch (op) {
      case BooleanOp::Union:
        return l == Location::Outside || l == Location::SameSide;
      case BooleanOp::Intersection:
        return l == Location::Inside || l == Location::SameSide;
      case BooleanOp::Difference:
        return l == Location::Outside || l == Location::OppositeSide;
    }
    return false;
  };
  auto keep_from_b = [op](Location l) {
    return op == BooleanOp::Union ? l == Location::Outside : l == Location::Inside;
  };

  PointMap<size_t> index;  // the corefined meshes share intersection points
  std::vector<Point> points;
  auto point_index = [&](const Point& p) {
    const auto [it, inserted] = index.emplace(p, points.size());
    if (inserted) points.push_back(p);
    return it->second;
  };
  std::vector<std::vector<size_t>> faces;
  auto add = [&](const SurfaceMesh& mesh, FaceIndex f, bool reverse) {
    const auto t = triangle(mesh, f);
    std::vector<size_t> face{point_index(*t[0]), point_index(*t[1]), point_index(*t[2])};
    if (reverse) std::swap(face[1], face[2]);
    faces.push_back(std::move(face));
  };
  for (auto f : a.faces())
    if (keep_from_a(in_b[f])) add(a, f, false);
  for (auto f : b.faces())
    if (keep_from_b(in_a[f])) add(b, f, op == BooleanOp::Difference);
  const std::vector<std::vector<size_t>> selected = faces;  // build_from_soup reorders it
  const bool duplicated = build_from_soup(points, faces, out);
  bool closed = true;
  for (auto h : out.halfedges()) closed &= !out.is_border(h);
  // Orienting the soup pairs the faces at an edge of four arbitrarily and can leave it open;
  // pairing them radially keeps it closed.
  if (!closed && build_pinched_solid(points, selected, out)) return true;
  return duplicated;
}

// The sign of the enclosed volume: from doubles when their error bound (n eps times the sum of the
// terms' magnitudes, with a wide margin, plus what the intervals' widths can change) cannot change
// it, exactly otherwise. The doubles are the midpoints of the points' interval approximations:
// reading those makes no lazy numbers, and for points that are doubles they are exact.
int volume_sign(const SurfaceMesh& mesh) {
  double sum = 0, magnitude = 0, width_error = 0;
  for (auto f : mesh.faces()) {
    const auto t = triangle(mesh, f);
    double c[9], width = 0, largest = 0;
    for (int k = 0; k < 3; ++k) {
      const auto& a = t[k]->approx();
      const CGAL::Interval_nt<false> xyz[3] = {a.x(), a.y(), a.z()};
      for (int i = 0; i < 3; ++i) {
        c[3 * k + i] = 0.5 * (xyz[i].inf() + xyz[i].sup());
        width = std::max(width, xyz[i].sup() - xyz[i].inf());
        largest = std::max({largest, std::fabs(xyz[i].inf()), std::fabs(xyz[i].sup())});
      }
    }
    // Each of the term's six products moves by at most width x largest per factor.
    width_error += 6 * width * (2 * largest + width) * (largest + width);
    const double ax = c[0], ay = c[1], az = c[2], bx = c[3], by = c[4], bz = c[5], cx = c[6], cy = c[7], cz = c[8];
    const double term = ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
    sum += term;
    magnitude += std::fabs(ax) * (std::fabs(by * cz) + std::fabs(bz * cy)) +
                 std::fabs(ay) * (std::fabs(bz * cx) + std::fabs(bx * cz)) +
                 std::fabs(az) * (std::fabs(bx * cy) + std::fabs(by * cx));
  }
  const double bound = 1e-6 * magnitude + 2 * width_error + 1e-300;  // far above n eps for any mesh that fits in memory
  if (sum > bound) return 1;
  if (sum < -bound) return -1;
  ExactMesh copy;
  copy.impl().mesh = mesh;
  return exact_volume(copy).sign();
}

size_t count_vertex_copies(const SurfaceMesh& mesh) {
  PointMap<int> seen;
  size_t copies = 0;
  for (auto v : mesh.vertices())
    if (seen[mesh.point(v)]++ > 0) ++copies;
  return copies;
}
}  // namespace

namespace {
std::string self_intersection_message(const std::string& what) {
  return what + " intersects itself; remove the intersections with -fixintersections first";
}

// On the double coordinates when the mesh is them: the same exact predicates, without the exact
// kernel's lazy numbers.
bool self_intersects(const ExactMesh& exact_mesh, const Mesh* doubles) {
  return doubles ? count_self_intersections(*doubles) > 0 : PMP::does_self_intersect(exact_mesh.impl().mesh);
}

// Refuses a mesh that intersects itself; one that passes is marked free of self-intersections.
void search_for_self_intersections(ExactMesh& exact_mesh, const std::string& what, const Mesh* doubles) {
  if (self_intersects(exact_mesh, doubles)) throw PreconditionError(self_intersection_message(what));
  exact_mesh.free_of_self_intersections = true;
}

// prepare_solid without the search for self-intersections: fanned, closed, bounding a volume and
// facing out. A mesh that cannot be oriented is searched first, so that one which intersects
// itself is refused for that, the cause.
void prepare_closed_and_oriented(ExactMesh& exact_mesh, const std::string& what, bool* reoriented,
                                 const Mesh* doubles) {
  SurfaceMesh& mesh = exact_mesh.impl().mesh;
  fan_triangulate(mesh);
  if (reoriented) *reoriented = false;
  if (mesh.is_empty()) return;
  if (!exact_mesh.is_closed())
    throw PreconditionError(what +
                            " is not closed (it has boundary edges), so it bounds no volume; close it with "
                            "-fixcracks or -fixholes first");
  if (!PMP::does_bound_a_volume(mesh)) {
    if (!exact_mesh.free_of_self_intersections && self_intersects(exact_mesh, doubles))
      throw PreconditionError(self_intersection_message(what));
    PMP::orient_to_bound_a_volume(mesh);
    if (!PMP::does_bound_a_volume(mesh))
      throw PreconditionError(what + " does not bound a volume (its shells cannot be oriented consistently)");
    if (reoriented) *reoriented = true;
  }
  // CGAL accepts a single inside-out shell as bounding (the outside); meshpro's solids face out.
  if (volume_sign(mesh) < 0) {
    PMP::reverse_face_orientations(mesh);
    if (reoriented) *reoriented = true;
  }
}

void boolean_then_commit(ExactMesh& a, SurfaceMesh& second, BooleanOp op, BooleanReport* report,
                         bool force_general_path, bool checks_pending, const std::function<void()>& await_checks);
}  // namespace

void prepare_solid(ExactMesh& exact_mesh, const std::string& op, const std::string& operand, bool* reoriented,
                   const Mesh* doubles) {
  const std::string what = op + ": " + operand;
  prepare_closed_and_oriented(exact_mesh, what, reoriented, doubles);
  if (exact_mesh.impl().mesh.is_empty() || exact_mesh.free_of_self_intersections) return;
  search_for_self_intersections(exact_mesh, what, doubles);
}

void checked_boolean(SolidOperand& first, SolidOperand& second, BooleanOp op, BooleanReport* report) {
  const std::string name = op_name(op);
  SolidOperand* operands[2] = {&first, &second};
  // The searches for self-intersections are most of the checks' time. Those on double meshes run on
  // another thread while the boolean runs, and the result is kept only if they find nothing; one
  // on an exact mesh runs first, as the boolean changes that mesh (and its lazy numbers) meanwhile.
  std::vector<SolidOperand*> search_beside;
  for (SolidOperand* operand : operands) {
    const std::string what = name + ": " + operand->name;
    prepare_closed_and_oriented(*operand->mesh, what, &operand->reoriented, operand->doubles);
    if (operand->mesh->impl().mesh.is_empty() || operand->mesh->free_of_self_intersections) continue;
    if (operand->doubles)
      search_beside.push_back(operand);
    else
      search_for_self_intersections(*operand->mesh, what, nullptr);
  }
  // The worker returns the first operand found to intersect itself, or none. The future's
  // destructor waits for it on every path out, exceptions included.
  std::future<SolidOperand*> crossing = std::async(std::launch::async, [search_beside]() -> SolidOperand* {
    for (SolidOperand* operand : search_beside)
      if (count_self_intersections(*operand->doubles) > 0)
        return operand;  // doubles only: the boolean changes the exact meshes
    return nullptr;
  });
  bool awaited = false;
  auto await_checks = [&] {
    if (awaited) return;
    awaited = true;
    if (SolidOperand* operand = crossing.get())
      throw PreconditionError(self_intersection_message(name + ": " + operand->name));
    for (SolidOperand* operand : search_beside) operand->mesh->free_of_self_intersections = true;
  };
  try {
    boolean_then_commit(*first.mesh, second.mesh->impl().mesh, op, report, false, !search_beside.empty(), await_checks);
  } catch (const PreconditionError&) {
    throw;
  } catch (...) {
    await_checks();  // an operand that intersects itself explains whatever the boolean made of it
    throw;
  }
}

void boolean(ExactMesh& a, const ExactMesh& b, BooleanOp op, BooleanReport* report, bool force_general_path) {
  SurfaceMesh second = b.impl().mesh;
  boolean_then_commit(a, second, op, report, force_general_path, false, [] {});
}

namespace {
// boolean(), calling `await_checks` before it runs the general path and before it replaces `a`:
// checks running beside it may still refuse the operands. Both meshes are corefined in place
// (CGAL's fastest use, without copies): `second` is consumed, and `a`, when refused, holds the
// same solid with the intersection edges inserted.
void boolean_then_commit(ExactMesh& a, SurfaceMesh& second, BooleanOp op, BooleanReport* report,
                         bool force_general_path, bool checks_pending, const std::function<void()>& await_checks) {
  BooleanReport r;
  SurfaceMesh& first = a.impl().mesh;
  if (first.is_empty() || second.is_empty()) {
    await_checks();
    // An empty solid: the union is the other one, the intersection empty, a - {} = a, {} - b = {}.
    if (op == BooleanOp::Union && first.is_empty())
      first = second;
    else if (op == BooleanOp::Intersection)
      first.clear();
    if (report) *report = r;
    return;
  }
  SurfaceMesh result;
  bool manifold = false;
  if (!force_general_path) {
    // While an operand's search is pending, CGAL checks the faces it cuts, so that one which
    // intersects itself there is refused instead of corefined.
    const auto guard = PMP::parameters::throw_on_self_intersection(checks_pending);
    switch (op) {
      case BooleanOp::Union:
        manifold = PMP::corefine_and_compute_union(first, second, result, guard);
        break;
      case BooleanOp::Intersection:
        manifold = PMP::corefine_and_compute_intersection(first, second, result, guard);
        break;
      case BooleanOp::Difference:
        manifold = PMP::corefine_and_compute_difference(first, second, result, guard);
        break;
    }
  }
  await_checks();
  if (manifold) {
    // CGAL's builder leaves a vertex where the result touches itself at a point with two fans.
    r.split_elements = PMP::duplicate_non_manifold_vertices(result);
    r.non_manifold_result = r.split_elements > 0;
  } else {
    result.clear();
    r.non_manifold_result = general_boolean(first, second, op, result);
    if (r.non_manifold_result) r.split_elements = count_vertex_copies(result);
    bool closed = true;
    for (auto h : result.halfedges()) closed &= !result.is_border(h);
    if (!closed)
      throw PreconditionError(std::string(op_name(op)) +
                              ": the result is non-manifold along edges where more than two of its faces meet, and "
                              "cannot be written as a closed mesh (the operands touch along an edge)");
  }
  result.collect_garbage();
  first = std::move(result);
  a.free_of_self_intersections = true;
  if (report) *report = r;
}
}  // namespace

}  // namespace meshpro::exact
