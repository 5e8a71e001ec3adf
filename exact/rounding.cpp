// Rounding an exact result to doubles (exact/rounding.h): the nearest doubles, and snap rounding
// through the arrangement where they break the surface; rounding_check.cpp checks the solid.
#include "exact/rounding.h"

#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "approx/common/errors.h"
#include "approx/mesh/bounding_box.h"
#include "exact/exact_mesh_impl.h"
#include "exact/mesh_arrangement.h"
#include "exact/rounding_check.h"
#include "exact/self_intersections.h"
#include "exact/triangle_contact.h"

namespace meshpro::exact {

namespace {

// Passes through the arrangement before a rounding is refused: each pass cuts only where the last
// one's rounded faces met, a few ulps from the exact surface; real inputs settle in one or two.
constexpr size_t kMaxSnapPasses = 12;
// The most points the local search of choose_roundings tries (8 roundings each, a few faces around
// each): beyond that it would cost more than the operation.
constexpr size_t kMostPointsRerounded = 32;

// The same connectivity with rounded coordinates: rounding never welds or splits anything, so vertex
// copies made for a non-manifold result stay apart, and what rounding breaks geometrically is left
// for the checks to see. `mesh` has no garbage.
Rounding rounded_surface(const SurfaceMesh& mesh) {
  // What CGAL's repairs may leave that meshpro's mesh cannot hold (a vertex with two fans, an edge
  // with no face) goes through the repairing soup builder instead.
  bool representable = true;
  for (auto e : mesh.edges())
    representable &= !(mesh.is_border(mesh.halfedge(e, 0)) && mesh.is_border(mesh.halfedge(e, 1)));
  // A vertex with several fans has more incoming halfedges than its one recorded fan holds.
  std::vector<uint32_t> incoming(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
  for (auto h : mesh.halfedges()) ++incoming[mesh.target(h)];
  for (auto v : mesh.vertices()) {
    if (!representable) break;
    if (mesh.halfedge(v) == SurfaceMesh::null_halfedge()) continue;
    uint32_t fan = 0;
    for (auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) (void)h, ++fan;
    representable = fan == incoming[v];
  }
  auto rounded = [](const Point& p) -> Vec3 {
    return {round_coordinate(p.x()), round_coordinate(p.y()), round_coordinate(p.z())};
  };
  Rounding r;
  if (!representable) {
    PolygonSoup soup;
    std::vector<uint32_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
    for (auto v : mesh.vertices()) {
      index[v] = static_cast<uint32_t>(soup.points.size());
      soup.points.push_back(rounded(mesh.point(v)));
    }
    for (auto f : mesh.faces()) {
      for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) soup.face_vertices.push_back(index[v]);
      soup.close_face();
    }
    r.mesh = Mesh::from_soup(soup);
    r.corresponds = false;
    return r;
  }
  std::vector<Vec3> positions;
  positions.reserve(mesh.number_of_vertices());
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    positions.push_back(rounded(p));
    std::array<double, 3> unused;
    if (!known_doubles(p, unused)) r.exact_points.emplace_back(static_cast<Index>(v), p);
  }
  const size_t nh = mesh.number_of_halfedges();
  std::vector<Index> to_vertex(nh), next(nh), face(nh);
  for (auto h : mesh.halfedges()) {
    to_vertex[h] = static_cast<Index>(mesh.target(h));
    next[h] = static_cast<Index>(mesh.next(h));
    face[h] = mesh.is_border(h) ? kInvalid : static_cast<Index>(mesh.face(h));
  }
  r.mesh = Mesh::from_halfedges(std::move(positions), std::move(to_vertex), std::move(next), std::move(face),
                                mesh.number_of_faces());
  return r;
}

// The nearest rounding of an exact mesh. A double form is that already.
Rounding nearest_rounding(const ExactMesh& exact) {
  if (const auto& form = exact.impl().doubles) return {form->mesh, form->exact_points, true};
  const SurfaceMesh& surface = exact.impl().surface();
  if (!surface.has_garbage()) return rounded_surface(surface);
  SurfaceMesh compact = surface;
  compact.collect_garbage();
  return rounded_surface(compact);
}
Rounding nearest_rounding(ExactMesh&& exact) {
  if (auto& form = exact.impl().doubles) {
    Rounding r{std::move(form->mesh), std::move(form->exact_points), true};
    exact = ExactMesh();
    return r;
  }
  return nearest_rounding(static_cast<const ExactMesh&>(exact));
}

// What rounding broke: faces it made zero-area, and face pairs it made meet (their exact selves do
// not). Only faces with a moved corner can differ from their exact selves.
struct Defects {
  std::vector<Index> zero_area;
  std::vector<std::pair<Index, Index>> crossings;
  bool empty() const { return zero_area.empty() && crossings.empty(); }
};

Defects defects_of(const Rounding& r) {
  const Mesh& mesh = r.mesh;
  Defects d;
  if (!r.corresponds) {  // nothing known of the exact mesh: every defect counts
    for (Index f = 0; f < mesh.num_faces(); ++f) {
      bool flat = false;
      mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
        flat =
            flat || CGAL::collinear(point_of(mesh.position(a)), point_of(mesh.position(b)), point_of(mesh.position(c)));
      });
      if (flat) d.zero_area.push_back(f);
    }
    d.crossings = self_intersecting_face_pairs(mesh);
    return d;
  }
  if (r.exact_points.empty()) return d;
  const std::vector<const Point*> exact = exact_point_of_vertex(r);
  auto exact_point = [&](Index v) { return exact[v] ? *exact[v] : point_of(mesh.position(v)); };
  auto rounded_point = [&](Index v) { return point_of(mesh.position(v)); };
  const std::vector<Index> suspects = faces_around_moved(r);
  for (Index f : suspects) {
    bool flattened = false;
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      flattened = flattened || (CGAL::collinear(rounded_point(a), rounded_point(b), rounded_point(c)) &&
                                !CGAL::collinear(exact_point(a), exact_point(b), exact_point(c)));
    });
    if (flattened) d.zero_area.push_back(f);
  }
  // Pairs that meet after rounding are the input's own when their exact faces meet too.
  auto meet_exactly = [&](Index f, Index g) {
    bool meet = false;
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      const std::array<Point, 3> pf = {exact_point(a), exact_point(b), exact_point(c)};
      if (meet || CGAL::collinear(pf[0], pf[1], pf[2])) return;
      mesh.for_each_fan_triangle(g, [&](Index x, Index y, Index z) {
        const std::array<Point, 3> pg = {exact_point(x), exact_point(y), exact_point(z)};
        if (meet || CGAL::collinear(pg[0], pg[1], pg[2])) return;
        meet = triangles_meet<Kernel, Index>({a, b, c}, {x, y, z}, {&pf[0], &pf[1], &pf[2]}, {&pg[0], &pg[1], &pg[2]});
      });
    });
    return meet;
  };
  for (const auto& pair : self_intersecting_face_pairs(mesh, suspects))
    if (!meet_exactly(pair.first, pair.second)) d.crossings.push_back(pair);
  return d;
}

// The doubles just below and just above an exact coordinate (equal when it is a double).
std::array<double, 2> bracketing_doubles(const Kernel::FT& x) {
  const double nearest = round_coordinate(x);
  const Rational& e = CGAL::exact(x);
  const Rational n(nearest);
  if (e == n) return {nearest, nearest};
  if (e < n) return {std::nextafter(nearest, -std::numeric_limits<double>::infinity()), nearest};
  return {nearest, std::nextafter(nearest, std::numeric_limits<double>::infinity())};
}

BoundingBox grown(BoundingBox box, double ulps) {
  const double grow = ulps * std::numeric_limits<double>::epsilon() *
                      std::max({std::fabs(box.min.x), std::fabs(box.min.y), std::fabs(box.min.z), std::fabs(box.max.x),
                                std::fabs(box.max.y), std::fabs(box.max.z), 1e-300});
  box.min = box.min - Vec3{grow, grow, grow};
  box.max = box.max + Vec3{grow, grow, grow};
  return box;
}

// For results that are not solids (open, or crossing themselves as their input did), which the
// arrangement cannot cut again: the vertices of broken faces may round each coordinate to either
// double bracketing it, and of the 8 choices per vertex the one leaving the fewest defects nearby
// wins. The connectivity is unchanged and every point stays within one ulp of its exact self.
size_t choose_roundings(Rounding& r, const Defects& defects, size_t most_vertices) {
  Mesh& mesh = r.mesh;
  const std::vector<const Point*> exact = exact_point_of_vertex(r);
  std::vector<Index> bad_faces = defects.zero_area;
  for (const auto& [f, g] : defects.crossings) bad_faces.push_back(f), bad_faces.push_back(g);
  std::vector<Index> vertices;
  for (Index f : bad_faces)
    mesh.for_each_face_halfedge(f, [&](Index h) {
      if (exact[mesh.to_vertex(h)]) vertices.push_back(mesh.to_vertex(h));
    });
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  if (vertices.empty() || vertices.size() > most_vertices) return 0;
  std::vector<BoundingBox> face_box(mesh.num_faces());
  for (Index f = 0; f < mesh.num_faces(); ++f)
    mesh.for_each_face_halfedge(f, [&](Index h) { face_box[f].add(mesh.position(mesh.to_vertex(h))); });
  // The box of v's faces, grown by the few ulps a re-rounding moves it.
  auto ring_of = [&](Index v) {
    BoundingBox ring;
    mesh.for_each_outgoing(v, [&](Index h) {
      if (!mesh.is_boundary_halfedge(h))
        mesh.for_each_face_halfedge(mesh.face(h), [&](Index g) { ring.add(mesh.position(mesh.to_vertex(g))); });
    });
    return grown(ring, 4);
  };
  // The faces each candidate's ring can meet during the search, found once: every vertex stays
  // within one ulp of where it starts, so boxes grown by a few more ulps hold all of them.
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, size_t>;
  auto as_box = [](const BoundingBox& b, size_t info) {
    return Box(CGAL::Bbox_3(b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z), info);
  };
  std::vector<Box> ring_boxes, face_boxes;
  for (size_t i = 0; i < vertices.size(); ++i) ring_boxes.push_back(as_box(grown(ring_of(vertices[i]), 8), i));
  for (Index f = 0; f < mesh.num_faces(); ++f) face_boxes.push_back(as_box(grown(face_box[f], 4), f));
  std::vector<std::vector<Index>> nearby_faces(vertices.size());
  CGAL::box_intersection_d(
      ring_boxes.begin(), ring_boxes.end(), face_boxes.begin(), face_boxes.end(),
      [&](const Box& ring, const Box& face) { nearby_faces[ring.info()].push_back(static_cast<Index>(face.info())); });
  for (auto& faces : nearby_faces) std::sort(faces.begin(), faces.end());
  // Defects among the faces near the candidate, as a small mesh of their own.
  auto local_defects = [&](size_t candidate) {
    const BoundingBox ring = ring_of(vertices[candidate]);
    PolygonSoup soup;
    std::unordered_map<Index, uint32_t> index;
    for (Index f : nearby_faces[candidate]) {
      if (!face_box[f].intersects(ring)) continue;
      mesh.for_each_face_halfedge(f, [&](Index h) {
        const Index w = mesh.to_vertex(h);
        const auto [it, inserted] = index.emplace(w, static_cast<uint32_t>(soup.points.size()));
        if (inserted) soup.points.push_back(mesh.position(w));
        soup.face_vertices.push_back(it->second);
      });
      soup.close_face();
    }
    const Mesh local = Mesh::from_soup(soup);
    return count_self_intersections(local) + count_zero_area_faces(local);
  };
  auto move = [&](Index v, const Vec3& p) {
    mesh.set_position(v, p);
    mesh.for_each_outgoing(v, [&](Index h) {
      if (mesh.is_boundary_halfedge(h)) return;
      const Index f = mesh.face(h);
      face_box[f] = BoundingBox();
      mesh.for_each_face_halfedge(f, [&](Index g) { face_box[f].add(mesh.position(mesh.to_vertex(g))); });
    });
  };
  size_t moved = 0;
  for (int round = 0; round < 3; ++round) {
    bool improved = false;
    for (size_t candidate = 0; candidate < vertices.size(); ++candidate) {
      const Index v = vertices[candidate];
      const Point& p = *exact[v];
      const auto xs = bracketing_doubles(p.x()), ys = bracketing_doubles(p.y()), zs = bracketing_doubles(p.z());
      const Vec3 original = mesh.position(v);
      size_t best_total = local_defects(candidate);
      if (best_total == 0) continue;
      Vec3 best = original;
      for (double x : xs)
        for (double y : ys)
          for (double z : zs) {
            const Vec3 trial{x, y, z};
            if (trial == original) continue;
            move(v, trial);
            const size_t total = local_defects(candidate);
            if (total < best_total) best_total = total, best = trial;
          }
      move(v, best);
      if (!(best == original)) ++moved, improved = true;
    }
    if (!improved) break;
  }
  return moved;
}

}  // namespace

std::string RoundingReport::summary() const {
  std::ostringstream s;
  const char* separator = "";
  if (rounded_points) s << separator << rounded_points << " constructed points rounded", separator = ", ";
  if (zero_area_faces || crossing_pairs) {
    s << separator << "snap rounding: " << passes - 1 << (passes == 2 ? " pass" : " passes")
      << " through the arrangement for " << zero_area_faces << " zero-area faces and " << crossing_pairs
      << " crossing face pairs";
    separator = ", ";
  }
  if (rerounded_vertices) s << separator << rerounded_vertices << " vertices rounded the other way", separator = ", ";
  if (volume_checked)
    s << separator << shells << (shells == 1 ? " shell" : " shells") << " matched, volume moved "
      << volume_text(std::fabs(volume_change)) << " of at most " << volume_text(volume_bound);
  return s.str();
}

namespace {

std::string defects_text(const Defects& d) {
  std::ostringstream s;
  if (!d.zero_area.empty()) s << d.zero_area.size() << " zero-area faces";
  if (!d.zero_area.empty() && !d.crossings.empty()) s << " and ";
  if (!d.crossings.empty()) s << d.crossings.size() << " crossing face pairs";
  return s.str();
}

// Whether the exact mesh is a solid the arrangement can cut again: closed triangles, free of
// crossings (known, or checked now that rounding made some).
bool is_crossing_free_solid(const ExactMesh& exact, const Rounding& r, const Defects& defects) {
  if (!r.mesh.is_closed() || !exact.is_triangle_mesh()) return false;
  if (exact.free_of_self_intersections) return true;
  return !defects.crossings.empty() && !self_intersects(exact.impl().surface());
}

// `exact` is the mesh `r` rounds, or null when it was moved into `r` (a double form, whose
// `free_of_self_intersections` is given).
Mesh round(Rounding r, const ExactMesh* exact, bool free_of_self_intersections, const std::string& op,
           RoundingReport* report) {
  RoundingReport out;
  out.passes = 1;
  out.rounded_points = r.exact_points.size();
  Defects defects = defects_of(r);
  const bool closed = r.mesh.is_closed() && r.corresponds;
  if (defects.empty()) {
    if (closed) check_shells_locally(r, op, out);
    if (report) *report = out;
    return std::move(r.mesh);
  }
  // Until now `r` is the exact mesh's nearest rounding, from which a mesh moved out is made again.
  ExactMesh kept;
  if (!exact) {
    kept.impl().set_doubles(DoubleForm{r.mesh, r.exact_points});
    kept.free_of_self_intersections = free_of_self_intersections;
    exact = &kept;
  }
  if (!is_crossing_free_solid(*exact, r, defects)) {
    out.rerounded_vertices = choose_roundings(r, defects, kMostPointsRerounded);
    defects = defects_of(r);
    if (!defects.empty())
      throw PreconditionError("-" + op + ": rounding the exact result to double precision leaves " +
                              defects_text(defects) + " that could not be repaired");
    if (report) *report = out;
    return std::move(r.mesh);
  }
  // Snap rounding: the rounded mesh's self-union through the arrangement cuts it exactly where its
  // faces now meet (a zero-area face only adds its corners to its neighbours' edges), and the
  // points that makes are rounded in turn.
  double bound = 0;
  size_t fewest = defects.zero_area.size() + defects.crossings.size(), stalled = 0;
  while (!defects.empty()) {
    // Where cutting and rounding come back to no fewer defects, the few points that make them may
    // round a coordinate the other way (within one ulp, which the bound counts); past that, or
    // with more points than a local search can try, snap rounding does not converge here.
    if (stalled >= 2) {
      const size_t rerounded = stalled > 3 ? 0 : choose_roundings(r, defects, kMostPointsRerounded);
      if (rerounded == 0) break;
      out.rerounded_vertices += rerounded;
      defects = defects_of(r);
      if (defects.empty()) break;
    }
    if (out.passes > kMaxSnapPasses) break;
    out.zero_area_faces += defects.zero_area.size();
    out.crossing_pairs += defects.crossings.size();
    bound += pass_volume_bound(r);
    ArrangementSolid solid = select_cells({&r.mesh}, CellSelection::Inside);
    ExactMesh cut;
    try {
      set_selected_surface(cut, solid);
    } catch (const PreconditionError& e) {
      throw PreconditionError("-" + op + ": snap rounding: " + e.what());
    }
    r = nearest_rounding(std::move(cut));
    out.rounded_points += r.exact_points.size();
    ++out.passes;
    defects = defects_of(r);
    const size_t count = defects.zero_area.size() + defects.crossings.size();
    stalled = count < fewest ? 0 : stalled + 1;
    fewest = std::min(fewest, count);
    if (count > 4 * fewest + 64) break;  // diverging: each pass makes more than it mends
  }
  if (!defects.empty())
    throw PreconditionError("-" + op + ": rounding the exact result to double precision leaves " +
                            defects_text(defects) + " that " + std::to_string(out.passes - 1) +
                            " passes of snap rounding could not remove");
  bound += pass_volume_bound(r);
  bound *= kBoundSlack;
  const SolidComparison same = check_same_solid(*exact, r.mesh, bound, op);
  out.shells = same.rounded_shells;
  out.volume_checked = true;
  out.volume_bound = bound;
  out.volume_change = same.volume_change;
  out.vanished_shells = same.vanished_shells;
  if (report) *report = out;
  return std::move(r.mesh);
}

}  // namespace

Mesh round_to_mesh(const ExactMesh& exact_mesh, const std::string& op, RoundingReport* report) {
  return round(nearest_rounding(exact_mesh), &exact_mesh, exact_mesh.free_of_self_intersections, op, report);
}

Mesh round_to_mesh(ExactMesh&& exact_mesh, const std::string& op, RoundingReport* report) {
  // A double form is moved out, not copied: it is made again only where rounding broke it.
  const bool free = exact_mesh.free_of_self_intersections;
  if (exact_mesh.impl().doubles) return round(nearest_rounding(std::move(exact_mesh)), nullptr, free, op, report);
  return round_to_mesh(static_cast<const ExactMesh&>(exact_mesh), op, report);
}

}  // namespace meshpro::exact
