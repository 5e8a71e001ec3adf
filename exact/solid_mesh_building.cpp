// Exact meshes from faces given as indices into exact points: the clean case directly, any soup by
// CGAL's orienting builder, and an arrangement's selected surface (exact/mesh_arrangement.h), which
// may touch itself along edges and at points.
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "approx/common/errors.h"
#include "approx/mesh/disjoint_sets.h"
#include "exact/mesh_arrangement.h"

namespace meshpro::exact {

namespace PMP = CGAL::Polygon_mesh_processing;

bool build_manifold_mesh(const std::vector<Point>& points, const std::vector<std::vector<size_t>>& faces,
                         SurfaceMesh& out) {
  constexpr uint32_t kNone = 0xFFFFFFFFu;
  const size_t n = points.size();
  // Halfedge h is corner h of the faces laid end to end; it runs from its corner to the next.
  std::vector<uint32_t> from, next, face_of;
  for (size_t f = 0; f < faces.size(); ++f) {
    const uint32_t first = static_cast<uint32_t>(from.size()), degree = static_cast<uint32_t>(faces[f].size());
    if (degree < 3) return false;
    for (uint32_t k = 0; k < degree; ++k) {
      from.push_back(static_cast<uint32_t>(faces[f][k]));
      next.push_back(first + (k + 1) % degree);
      face_of.push_back(static_cast<uint32_t>(f));
    }
  }
  const uint32_t halfedges = static_cast<uint32_t>(from.size());
  std::vector<uint32_t> previous(halfedges);
  for (uint32_t h = 0; h < halfedges; ++h) previous[next[h]] = h;
  auto to = [&](uint32_t h) { return from[next[h]]; };
  std::vector<uint32_t> offset(n + 1, 0);
  for (uint32_t h = 0; h < halfedges; ++h) ++offset[from[h] + 1];
  for (size_t v = 0; v < n; ++v) offset[v + 1] += offset[v];
  std::vector<uint32_t> leaving(halfedges), fill(offset.begin(), offset.end() - 1);
  for (uint32_t h = 0; h < halfedges; ++h) leaving[fill[from[h]]++] = h;
  // Each directed edge once; its reverse once (an inner edge) or never (a border edge).
  std::vector<uint32_t> opposite(halfedges, kNone);
  for (uint32_t h = 0; h < halfedges; ++h) {
    const uint32_t u = from[h], v = to(h);
    if (u == v) return false;
    int same = 0, reverse = 0;
    for (uint32_t k = offset[u]; k < offset[u + 1]; ++k) same += to(leaving[k]) == v;
    for (uint32_t k = offset[v]; k < offset[v + 1]; ++k)
      if (to(leaving[k]) == u) ++reverse, opposite[h] = leaving[k];
    if (same != 1 || reverse > 1) return false;
  }
  // One fan per point: turning about it (from an edge leaving it to the next, through a face and
  // across an inner edge) visits every face at it, starting after the border on a border point.
  std::vector<uint32_t> border_leaving(n, kNone), border_arriving(n, kNone);
  for (uint32_t h = 0; h < halfedges; ++h)
    if (opposite[h] == kNone) {
      if (border_leaving[from[h]] != kNone) return false;  // two border gaps at one point
      border_leaving[from[h]] = h;
      border_arriving[to(h)] = h;
    }
  for (size_t v = 0; v < n; ++v) {
    const uint32_t degree = offset[v + 1] - offset[v];
    if (degree == 0) continue;
    const uint32_t start = border_leaving[v] != kNone ? border_leaving[v] : leaving[offset[v]];
    uint32_t h = start, steps = 0;
    while (steps <= degree) {
      ++steps;
      const uint32_t across = opposite[previous[h]];
      if (across == kNone || across == start) break;
      h = across;
    }
    if (steps != degree) return false;
  }
  using HalfedgeIndex = SurfaceMesh::Halfedge_index;
  SurfaceMesh built;
  built.reserve(n, halfedges, faces.size());
  for (const Point& p : points) built.add_vertex(p);
  std::vector<HalfedgeIndex> mine(halfedges);
  for (uint32_t h = 0; h < halfedges; ++h)
    if (opposite[h] == kNone || h < opposite[h]) {
      mine[h] = built.add_edge();
      if (opposite[h] != kNone) mine[opposite[h]] = built.opposite(mine[h]);
    }
  auto vertex = [](uint32_t v) { return SurfaceMesh::Vertex_index(static_cast<SurfaceMesh::size_type>(v)); };
  for (size_t f = 0; f < faces.size(); ++f) built.add_face();
  for (uint32_t h = 0; h < halfedges; ++h) {
    const auto f = SurfaceMesh::Face_index(static_cast<SurfaceMesh::size_type>(face_of[h]));
    built.set_target(mine[h], vertex(to(h)));
    built.set_next(mine[h], mine[next[h]]);
    built.set_face(mine[h], f);
    built.set_halfedge(f, mine[h]);
    built.set_halfedge(vertex(to(h)), mine[h]);
  }
  // The border halfedges: each runs against a face's border edge, on to the next border gap; a
  // border point's halfedge is the border halfedge arriving at it.
  for (uint32_t h = 0; h < halfedges; ++h) {
    if (opposite[h] != kNone) continue;
    const HalfedgeIndex border = built.opposite(mine[h]);
    built.set_target(border, vertex(from[h]));
    built.set_face(border, SurfaceMesh::null_face());
    built.set_next(border, built.opposite(mine[border_arriving[from[h]]]));
    built.set_halfedge(vertex(from[h]), border);
  }
  out = std::move(built);
  return true;
}

bool build_from_soup(const std::vector<Point>& points, std::vector<std::vector<size_t>>& faces, SurfaceMesh& out) {
  std::vector<Point> oriented_points = points;
  // Duplicates points where edges are shared by more than two faces or vertices by several fans;
  // faces already consistent keep their orientation.
  const bool manifold = PMP::orient_polygon_soup(oriented_points, faces);
  out.clear();
  PMP::polygon_soup_to_polygon_mesh(oriented_points, faces, out);
  return !manifold;
}

namespace {
using Vector = Kernel::Vector_3;

// A closed, consistently oriented triangle soup whose surface touches itself along edges (four or
// more faces at an edge, as where a solid is pinched along a line) as a valid mesh: at each such
// edge the faces are paired radially, each face with its neighbour across the solid's inside,
// and every vertex gets one copy per fan of faces joined through edges. Returns false when the
// soup is not of that kind (an odd or unbalanced edge, faces at one angle), leaving `out` alone.
using Edge = std::pair<size_t, size_t>;  // its two points, the smaller first

bool build_pinched_solid(const std::vector<Point>& points, const std::vector<Index>& triangle_corners,
                         const std::set<Edge>& across_outside, std::set<Edge>& repeated, SurfaceMesh& out) {
  const size_t num_faces = triangle_corners.size() / 3;
  auto corner = [&](size_t f, int k) -> size_t { return triangle_corners[3 * f + k]; };
  // Each face's directed edges, grouped by undirected edge.
  std::map<std::pair<size_t, size_t>, std::vector<std::pair<size_t, int>>> edge_faces;  // -> (face, corner)
  for (size_t f = 0; f < num_faces; ++f) {
    for (int k = 0; k < 3; ++k) {
      const size_t u = corner(f, k), v = corner(f, (k + 1) % 3);
      edge_faces[{std::min(u, v), std::max(u, v)}].push_back({f, k});
    }
  }
  DisjointSets corners(3 * num_faces);  // corner 3f + k is vertex corner(f, k) in face f
  auto join = [&](size_t f, int k, size_t g, int l) {
    // Directed edges (k -> k+1) in f and (l -> l+1) in g run opposite ways: f's corner k meets
    // g's corner l + 1, and f's k + 1 meets g's l.
    corners.unite(static_cast<Index>(3 * f + k), static_cast<Index>(3 * g + (l + 1) % 3));
    corners.unite(static_cast<Index>(3 * f + (k + 1) % 3), static_cast<Index>(3 * g + l));
  };
  for (const auto& [edge, incident] : edge_faces) {
    const size_t u = edge.first, v = edge.second;  // not a structured binding: lambdas capture u
    auto runs_forward = [&](const std::pair<size_t, int>& c) { return corner(c.first, c.second) == u; };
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
      return points[corner(c.first, (c.second + 2) % 3)] - points[u];
    };
    const AboutAxis order{axis, third(incident[0])};
    std::vector<std::pair<size_t, int>> sorted = incident;
    std::sort(sorted.begin(), sorted.end(),
              [&](const auto& a, const auto& b) { return order.compare(third(a), third(b)) < 0; });
    for (size_t i = 0; i < sorted.size(); ++i) {
      const auto& next = sorted[(i + 1) % sorted.size()];
      if (order.compare(third(sorted[i]), third(next)) >= 0 && i + 1 < sorted.size())
        return false;  // two faces at one angle
      if (runs_forward(sorted[i]) == runs_forward(next)) return false;
      if (runs_forward(sorted[i]) == (across_outside.count(edge) > 0))
        join(sorted[i].first, sorted[i].second, next.first, next.second);
    }
  }
  // One point copy per fan.
  std::map<Index, size_t> copy_of_fan;
  std::vector<Point> copies;
  std::vector<std::vector<size_t>> manifold_faces(num_faces, std::vector<size_t>(3));
  for (size_t f = 0; f < num_faces; ++f)
    for (int k = 0; k < 3; ++k) {
      const auto [it, inserted] = copy_of_fan.emplace(corners.find(static_cast<Index>(3 * f + k)), copies.size());
      if (inserted) copies.push_back(points[corner(f, k)]);
      manifold_faces[f][k] = it->second;
    }
  // Where two faces' copies of an edge are the same pair of copies (the fans at both its ends join
  // through other edges), the pairing at that edge must change.
  std::map<Edge, size_t> directed;  // copies (from, to) -> its edge's uses so far
  repeated.clear();
  for (size_t f = 0; f < num_faces; ++f)
    for (int k = 0; k < 3; ++k)
      if (++directed[{manifold_faces[f][k], manifold_faces[f][(k + 1) % 3]}] == 2) {
        const size_t u = corner(f, k), v = corner(f, (k + 1) % 3);
        repeated.insert({std::min(u, v), std::max(u, v)});
      }
  if (!repeated.empty()) return false;
  SurfaceMesh built;
  if (!PMP::is_polygon_soup_a_polygon_mesh(manifold_faces)) return false;
  PMP::polygon_soup_to_polygon_mesh(copies, manifold_faces, built);
  out = std::move(built);
  return true;
}

// build_pinched_solid, first with every edge paired across the inside; each edge whose copies
// repeat is then paired across the outside instead (and back), a few times over.
bool build_pinched_solid_pairing_each_edge(const std::vector<Point>& points, const std::vector<Index>& corners,
                                           SurfaceMesh& out) {
  std::set<Edge> across_outside, repeated;
  for (int attempt = 0; attempt < 16; ++attempt) {
    if (build_pinched_solid(points, corners, across_outside, repeated, out)) return true;
    if (repeated.empty()) return false;  // not of that kind at all
    for (const Edge& e : repeated)
      if (!across_outside.erase(e)) across_outside.insert(e);
  }
  return false;
}

}  // namespace

std::vector<Point> ArrangementSolid::points() const {
  std::vector<Point> all;
  all.reserve(positions.size());
  for_each_vertex_point(positions.size(), exact_points, [&](Index v, const Point* exact) {
    const Vec3& p = positions[v];
    all.push_back(exact ? *exact : Point(p.x, p.y, p.z));
  });
  return all;
}

std::optional<DoubleForm> closed_double_form(ArrangementSolid& solid) {
  std::optional<Mesh> mesh =
      Mesh::build_oriented_manifold(solid.positions, {}, std::move(solid.corners), /*closed=*/true);
  if (!mesh) return std::nullopt;
  return DoubleForm{std::move(*mesh), std::move(solid.exact_points)};
}

size_t build_solid_mesh(const ArrangementSolid& solid, SurfaceMesh& out) {
  const std::vector<Point> points = solid.points();
  std::vector<std::vector<size_t>> faces;
  faces.reserve(solid.corners.size() / 3);
  for (size_t c = 0; c < solid.corners.size(); c += 3)
    faces.push_back({solid.corners[c], solid.corners[c + 1], solid.corners[c + 2]});
  SurfaceMesh direct;
  if (build_manifold_mesh(points, faces, direct)) {
    bool closed = true;
    for (auto h : direct.halfedges()) closed &= !direct.is_border(h);
    if (closed) {
      out = std::move(direct);
      return 0;
    }
  }
  // Where the result touches itself, the orienting builder makes the vertex copies.
  build_from_soup(points, faces, out);
  bool closed = true;
  for (auto h : out.halfedges()) closed &= !out.is_border(h);
  // Orienting the soup pairs the faces at an edge of four arbitrarily and can leave it open;
  // pairing them radially keeps it closed.
  if (!closed && !build_pinched_solid_pairing_each_edge(points, solid.corners, out))
    throw PreconditionError(
        "the result is non-manifold along edges where more than two of its faces meet, and cannot be written as a "
        "closed mesh");
  // Where the result touches itself, a point has one copy per fan of faces.
  return out.number_of_vertices() - points.size();
}

size_t set_selected_surface(ExactMesh& out, ArrangementSolid& solid) {
  size_t copies = 0;
  if (std::optional<DoubleForm> form = closed_double_form(solid)) {
    out.impl().set_doubles(std::move(*form));
  } else {
    SurfaceMesh result;
    copies = build_solid_mesh(solid, result);
    out.impl().set_surface(std::move(result));
  }
  out.free_of_self_intersections = true;
  return copies;
}

}  // namespace meshpro::exact
