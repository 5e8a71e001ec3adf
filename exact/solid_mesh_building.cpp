// Building the mesh of an arrangement's selected surface (exact/mesh_arrangement.h), where it
// may touch itself along edges and at points.
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <map>
#include <vector>

#include "approx/common/errors.h"
#include "approx/mesh/disjoint_sets.h"
#include "exact/mesh_arrangement.h"

namespace meshpro::exact {

namespace PMP = CGAL::Polygon_mesh_processing;

namespace {
using Vector = Kernel::Vector_3;

// A closed, consistently oriented triangle soup whose surface touches itself along edges (four or
// more faces at an edge, as where a solid is pinched along a line) as a valid mesh: at each such
// edge the faces are paired radially, each face with its neighbour across the solid's inside,
// and every vertex gets one copy per fan of faces joined through edges. Returns false when the
// soup is not of that kind (an odd or unbalanced edge, faces at one angle), leaving `out` alone.
bool build_pinched_solid(const std::vector<Point>& points, const std::vector<std::array<size_t, 3>>& faces,
                         SurfaceMesh& out) {
  // Each face's directed edges, grouped by undirected edge.
  std::map<std::pair<size_t, size_t>, std::vector<std::pair<size_t, int>>> edge_faces;  // -> (face, corner)
  for (size_t f = 0; f < faces.size(); ++f) {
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
              [&](const auto& a, const auto& b) { return order.compare(third(a), third(b)) < 0; });
    for (size_t i = 0; i < sorted.size(); ++i) {
      const auto& next = sorted[(i + 1) % sorted.size()];
      if (order.compare(third(sorted[i]), third(next)) >= 0 && i + 1 < sorted.size())
        return false;  // two faces at one angle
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

// Builds `out` directly, halfedge by halfedge, when the triangles form a closed surface in which
// every directed edge is used once, its reverse once, and every point has one fan of triangles:
// the arrangement's usual result. Returns false otherwise, leaving `out` alone.
bool build_closed_manifold(const std::vector<Point>& points, const std::vector<std::array<size_t, 3>>& triangles,
                           SurfaceMesh& out) {
  constexpr uint32_t kNone = 0xFFFFFFFFu;
  const size_t n = points.size(), m = triangles.size();
  // Halfedge 3t + k runs from corner k of triangle t to corner k + 1; grouped by where they start.
  auto from = [&](uint32_t h) { return triangles[h / 3][h % 3]; };
  auto to = [&](uint32_t h) { return triangles[h / 3][(h % 3 + 1) % 3]; };
  auto previous = [](uint32_t h) { return h - h % 3 + (h % 3 + 2) % 3; };
  std::vector<uint32_t> offset(n + 1, 0);
  for (uint32_t h = 0; h < 3 * m; ++h) ++offset[from(h) + 1];
  for (size_t v = 0; v < n; ++v) offset[v + 1] += offset[v];
  std::vector<uint32_t> leaving(3 * m), fill(offset.begin(), offset.end() - 1);
  for (uint32_t h = 0; h < 3 * m; ++h) leaving[fill[from(h)]++] = h;
  std::vector<uint32_t> opposite(3 * m, kNone);
  for (uint32_t h = 0; h < 3 * m; ++h) {
    const size_t u = from(h), v = to(h);
    int same = 0, reverse = 0;
    for (uint32_t k = offset[u]; k < offset[u + 1]; ++k) same += to(leaving[k]) == v;
    for (uint32_t k = offset[v]; k < offset[v + 1]; ++k)
      if (to(leaving[k]) == u) ++reverse, opposite[h] = leaving[k];
    if (same != 1 || reverse != 1) return false;
  }
  // One fan: turning about each point through all of its triangles comes back after all of them.
  for (size_t v = 0; v < n; ++v) {
    if (offset[v] == offset[v + 1]) return false;  // unused
    const uint32_t start = leaving[offset[v]];
    uint32_t h = start, steps = 0;
    do {
      h = opposite[previous(h)];
      ++steps;
    } while (h != start && steps <= offset[v + 1] - offset[v]);
    if (steps != offset[v + 1] - offset[v]) return false;
  }
  using HalfedgeIndex = SurfaceMesh::Halfedge_index;
  SurfaceMesh built;
  built.reserve(n, 3 * m / 2, m);
  for (const Point& p : points) built.add_vertex(p);
  std::vector<HalfedgeIndex> mine(3 * m);
  for (uint32_t h = 0; h < 3 * m; ++h)
    if (h < opposite[h]) {
      const HalfedgeIndex g = built.add_edge();
      mine[h] = g;
      mine[opposite[h]] = built.opposite(g);
    }
  for (size_t t = 0; t < m; ++t) {
    const auto f = built.add_face();
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t h = static_cast<uint32_t>(3 * t + k);
      built.set_target(mine[h], SurfaceMesh::Vertex_index(static_cast<SurfaceMesh::size_type>(to(h))));
      built.set_next(mine[h], mine[3 * t + (k + 1) % 3]);
      built.set_face(mine[h], f);
      built.set_halfedge(SurfaceMesh::Vertex_index(static_cast<SurfaceMesh::size_type>(to(h))), mine[h]);
    }
    built.set_halfedge(f, mine[3 * t]);
  }
  out = std::move(built);
  return true;
}
}  // namespace

size_t build_solid_mesh(const ArrangementSolid& solid, SurfaceMesh& out) {
  if (build_closed_manifold(solid.points, solid.triangles, out)) return 0;
  std::vector<std::vector<size_t>> faces;
  faces.reserve(solid.triangles.size());
  for (const auto& t : solid.triangles) faces.push_back({t[0], t[1], t[2]});
  // Where the result touches itself, the orienting builder makes the vertex copies.
  build_from_soup(solid.points, faces, out);
  bool closed = true;
  for (auto h : out.halfedges()) closed &= !out.is_border(h);
  // Orienting the soup pairs the faces at an edge of four arbitrarily and can leave it open;
  // pairing them radially keeps it closed.
  if (!closed && !build_pinched_solid(solid.points, solid.triangles, out))
    throw PreconditionError(
        "the result is non-manifold along edges where more than two of its faces meet, and cannot be written as a "
        "closed mesh");
  // Where the result touches itself, a point has one copy per fan of faces.
  return out.number_of_vertices() - solid.points.size();
}

}  // namespace meshpro::exact
