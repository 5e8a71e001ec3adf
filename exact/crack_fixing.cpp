// Stitching cracks with exact decisions (exact/crack_fixing.h).
#include "exact/crack_fixing.h"

#include <CGAL/Mpzf.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "approx/analysis/components.h"
#include "approx/common/errors.h"
#include "approx/mesh/bounding_box.h"
#include "approx/mesh/disjoint_sets.h"
#include "approx/mesh/grid_cells.h"
#include "exact/self_intersections.h"

namespace meshpro::exact {

namespace {
using Exact = CGAL::Mpzf;  // products and sums of doubles, exact

Exact exact_dot(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {  // (a - b) . (c - d)
  Exact sum(0);
  for (int k = 0; k < 3; ++k) sum = sum + (Exact(a[k]) - Exact(b[k])) * (Exact(c[k]) - Exact(d[k]));
  return sum;
}

// Whether |p - q| <= tolerance, exactly. Doubles decide it when the squared distance is clear of
// tolerance^2 by far more than their rounding (a few ulps of each); exact arithmetic otherwise.
bool within(const Vec3& p, const Vec3& q, double tolerance) {
  const Vec3 d = p - q;
  const double d2 = dot(d, d), t2 = tolerance * tolerance;
  if (std::isfinite(d2) && t2 > 1e-280) {
    if (d2 > t2 * (1 + 1e-12)) return false;
    if (d2 < t2 * (1 - 1e-12)) return true;
  }
  return !(Exact(tolerance) * Exact(tolerance) < exact_dot(p, q, p, q));
}

// Whether p lies within `tolerance` of the inside of segment ab (its foot strictly between a and
// b), exactly: with d = b - a and w = p - a, 0 < w.d < d.d and |w|^2 d.d - (w.d)^2 <= tolerance^2 d.d.
// `t` is the foot's parameter in doubles, for ordering the insertions along the edge.
bool on_segment_inside(const Vec3& p, const Vec3& a, const Vec3& b, double tolerance, double& t) {
  const Vec3 d = b - a, w = p - a;
  const double dd = dot(d, d), wd = dot(w, d), ww = dot(w, w);
  t = dd > 0 ? wd / dd : 0;
  const double gap = ww * dd - wd * wd, bound = tolerance * tolerance * dd;
  // Far from the segment in doubles, by a margin beyond their rounding: no exact work.
  const double scale = ww * dd + bound;
  if (std::isfinite(scale) && scale > 1e-280 && (gap - bound > 1e-9 * scale || t < -1e-9 || t > 1 + 1e-9)) return false;
  const Exact edd = exact_dot(b, a, b, a), ewd = exact_dot(p, a, b, a);
  if (!(Exact(0) < ewd) || !(ewd < edd)) return false;
  const Exact tol(tolerance);
  return !(tol * tol * edd < exact_dot(p, a, p, a) * edd - ewd * ewd);
}

// The faces with a corner at one of `positions` (in order): all that stitching the boundary
// vertices there can change, so the only faces whose crossings can differ.
std::vector<Index> faces_at(const Mesh& mesh, const std::unordered_set<Vec3, Vec3Hash>& positions) {
  std::vector<Index> faces;
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    bool near = false;
    mesh.for_each_face_halfedge(f, [&](Index h) { near = near || positions.count(mesh.position(mesh.to_vertex(h))); });
    if (near) faces.push_back(f);
  }
  return faces;
}
}  // namespace

CrackReport fix_cracks(Mesh& mesh, double tolerance) {
  if (!(tolerance > 0) || !std::isfinite(tolerance)) throw std::invalid_argument("-fixcracks: eps must be positive");
  CrackReport report;
  report.boundary_loops_before = count_boundary_loops(mesh);
  if (report.boundary_loops_before == 0) {
    report.boundary_loops_after = 0;
    return report;
  }
  const BoundingBox box = bounding_box(mesh);
  const Vec3 spacing{tolerance, tolerance, tolerance};

  std::vector<Index> boundary;
  for (Index v = 0; v < mesh.num_vertices(); ++v)
    if (!mesh.is_isolated(v) && mesh.is_boundary_vertex(v)) boundary.push_back(v);

  // 1. Merge boundary vertices within the tolerance (transitively).
  DisjointSets sets(mesh.num_vertices());
  std::unordered_map<GridCell, std::vector<Index>, GridCellHash> cells;
  for (Index v : boundary) cells[grid_cell(mesh.position(v) - box.min, spacing)].push_back(v);
  for (Index v : boundary) {
    const GridCell c = grid_cell(mesh.position(v) - box.min, spacing);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (Index w : it->second)
            if (w > v && within(mesh.position(w), mesh.position(v), tolerance)) sets.unite(v, w);
        }
  }
  for (Index v : boundary) report.merged_vertices += sets.find(v) != v;

  // 2. T-junctions: a boundary vertex on a boundary edge (within the tolerance, away from its
  //    ends) is inserted into the face along that edge.
  std::vector<Index> representatives;
  for (Index v : boundary)
    if (sets.find(v) == v) representatives.push_back(v);
  // Cells about a boundary edge long: an edge then spans a few cells, whatever the tolerance.
  double edge_length_sum = 0;
  size_t edge_count = 0;
  for (Index h = 0; h < mesh.num_halfedges(); ++h)
    if (mesh.is_boundary_halfedge(h))
      edge_length_sum += distance(mesh.position(mesh.from_vertex(h)), mesh.position(mesh.to_vertex(h))), ++edge_count;
  const double edge_cell = std::max(tolerance, edge_length_sum / std::max<size_t>(edge_count, 1));
  const Vec3 edge_spacing{edge_cell, edge_cell, edge_cell};
  std::unordered_map<GridCell, std::vector<Index>, GridCellHash> rep_cells;
  for (Index v : representatives) rep_cells[grid_cell(mesh.position(v) - box.min, edge_spacing)].push_back(v);
  // Insertions per interior halfedge g (the face side of a boundary edge): (parameter from g's
  // start, vertex).
  std::unordered_map<Index, std::vector<std::pair<double, Index>>> insertions;
  constexpr int64_t kMaxCellsPerEdge = 4096;  // longer edges than that are not searched for T-junctions
  for (Index h = 0; h < mesh.num_halfedges(); ++h) {
    if (!mesh.is_boundary_halfedge(h)) continue;
    const Index g = Mesh::opposite(h);
    const Index a = sets.find(mesh.from_vertex(g)), b = sets.find(mesh.to_vertex(g));
    if (a == b) continue;
    const Vec3 &pa = mesh.position(a), &pb = mesh.position(b);
    const GridCell lo =
        grid_cell(Vec3{std::min(pa.x, pb.x), std::min(pa.y, pb.y), std::min(pa.z, pb.z)} - box.min, edge_spacing);
    const GridCell hi =
        grid_cell(Vec3{std::max(pa.x, pb.x), std::max(pa.y, pb.y), std::max(pa.z, pb.z)} - box.min, edge_spacing);
    if ((hi[0] - lo[0] + 3) * (hi[1] - lo[1] + 3) * (hi[2] - lo[2] + 3) > kMaxCellsPerEdge) continue;
    for (int64_t x = lo[0] - 1; x <= hi[0] + 1; ++x)
      for (int64_t y = lo[1] - 1; y <= hi[1] + 1; ++y)
        for (int64_t z = lo[2] - 1; z <= hi[2] + 1; ++z) {
          const auto it = rep_cells.find({x, y, z});
          if (it == rep_cells.end()) continue;
          for (Index v : it->second) {
            if (v == a || v == b) continue;
            const Vec3& p = mesh.position(v);
            double t = 0;
            if (!on_segment_inside(p, pa, pb, tolerance, t)) continue;
            if (within(p, pa, tolerance) || within(p, pb, tolerance)) continue;
            insertions[g].emplace_back(t, v);
          }
        }
  }

  // 3. Rebuild from a soup of the merged vertices.
  PolygonSoup soup;
  std::vector<uint32_t> index(mesh.num_vertices(), UINT32_MAX);
  auto point = [&](Index v) {
    v = sets.find(v);
    if (index[v] == UINT32_MAX)
      index[v] = static_cast<uint32_t>(soup.points.size()), soup.points.push_back(mesh.position(v));
    return index[v];
  };
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    mesh.for_each_face_halfedge(f, [&](Index g) {
      const auto it = insertions.find(g);
      if (it != insertions.end()) {
        std::sort(it->second.begin(), it->second.end());
        for (const auto& [t, v] : it->second) soup.face_vertices.push_back(point(v)), ++report.t_junctions;
      }
      soup.face_vertices.push_back(point(mesh.to_vertex(g)));
    });
    soup.close_face();
  }
  BuildReport rebuild;
  Mesh stitched = Mesh::from_soup(soup, &rebuild);
  // Merging the corners of a sliver that spans the crack flattens it: checked exactly.
  const size_t flat_before = count_zero_area_faces(mesh), flat_after = count_zero_area_faces(stitched);
  if (flat_after > flat_before)
    throw PreconditionError("-fixcracks: stitching within eps would leave " + std::to_string(flat_after - flat_before) +
                            " more faces of zero area (a sliver's corners merged across the crack); a smaller eps "
                            "stitches around them");
  // A merged vertex moves its faces across the crack, which can carry them through a face there:
  // the crossings at the stitched rims, counted exactly, are no more than the input's own there.
  std::unordered_set<Vec3, Vec3Hash> rims;
  for (Index v : boundary) rims.insert(mesh.position(v));
  const size_t crossing_before = self_intersecting_face_pairs(mesh, faces_at(mesh, rims)).size();
  const size_t crossing_after = self_intersecting_face_pairs(stitched, faces_at(stitched, rims)).size();
  if (crossing_after > crossing_before)
    throw PreconditionError("-fixcracks: stitching within eps would make " +
                            std::to_string(crossing_after - crossing_before) +
                            " more face pairs cross (a merged vertex carries its faces through a face in the crack); "
                            "a smaller eps stitches around them");
  mesh = std::move(stitched);
  report.rebuild = rebuild;
  report.boundary_loops_after = count_boundary_loops(mesh);
  return report;
}

}  // namespace meshpro::exact
