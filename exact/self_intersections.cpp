#include "exact/self_intersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "approx/mesh/grid_cells.h"
#include "exact/triangle_contact.h"

namespace meshpro::exact {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

struct SoupTriangle {
  std::array<Index, 3> v;  // welded point ids: faces that share a point share its id
  Index face;
};

bool triangles_intersect(const std::vector<Point>& points, const SoupTriangle& a, const SoupTriangle& b) {
  return triangles_meet<Kernel>(a.v, b.v, {&points[a.v[0]], &points[a.v[1]], &points[a.v[2]]},
                                {&points[b.v[0]], &points[b.v[1]], &points[b.v[2]]});
}

// Suspect faces far larger than most (a crop's cap, a hole's patch across a wide hole) that lie
// in a few planes: each plane holds a slab, as thick as its faces' distance from it, that any face
// meeting them must enter. The faces near the others are found by a grid as fine as those are.
struct SuspectSlab {
  Vec3 normal;  // unit, in doubles
  double offset = 0;
  double half_width = 0;  // the faces' farthest corner from the plane, with its rounding error
  CGAL::Bbox_3 box;       // of the faces
  // The plane's value at p, and a bound on that value's rounding error.
  double value(const Vec3& p, double& error) const {
    const double terms[4] = {normal.x * p.x, normal.y * p.y, normal.z * p.z, offset};
    error = 8 * std::numeric_limits<double>::epsilon() *
            (std::fabs(terms[0]) + std::fabs(terms[1]) + std::fabs(terms[2]) + std::fabs(terms[3]));
    return terms[0] + terms[1] + terms[2] + terms[3];
  }
};
constexpr size_t kMaxSlabs = 4;

std::vector<Index> every_face(const Mesh& mesh) {
  std::vector<Index> faces(mesh.num_faces());
  std::iota(faces.begin(), faces.end(), Index{0});
  return faces;
}

// The faces whose boxes may overlap a suspect face's box, in order; all of them when that cannot be
// narrowed. The suspects go into a grid of cells as large as the largest suspect box, and a face is
// kept when a cell its box covers holds one. Rounding or a hole's patch changes few faces, so the
// search then welds, tests and boxes the faces near them instead of every face of the mesh.
std::vector<Index> faces_near(const Mesh& mesh, const std::vector<Index>& suspects) {
  // Boxes are made as they are needed, not stored: on a million faces with a few suspects an array
  // of them costs more than the whole search.
  const auto box_of = [&](Index f) {
    CGAL::Bbox_3 box;
    mesh.for_each_face_halfedge(f, [&](Index h) {
      const Vec3& p = mesh.position(mesh.to_vertex(h));
      box += CGAL::Bbox_3(p.x, p.y, p.z, p.x, p.y, p.z);
    });
    return box;
  };
  const auto extent_of = [](const CGAL::Bbox_3& b) {
    return std::max({b.xmax() - b.xmin(), b.ymax() - b.ymin(), b.zmax() - b.zmin()});
  };
  std::vector<double> extents;
  for (const Index f : suspects) extents.push_back(extent_of(box_of(f)));
  // Faces over 8 times the median suspect's size go into plane slabs where they fit.
  std::vector<double> sorted = extents;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double large = 8 * sorted[sorted.size() / 2];
  std::vector<SuspectSlab> slabs;
  std::vector<char> in_slab(suspects.size(), 0);  // per suspect
  for (size_t i = 0; i < suspects.size() && large > 0; ++i) {
    if (!(extents[i] > large)) continue;
    const Index f = suspects[i];
    Vec3 newell{0, 0, 0};  // twice the area vector, exact for planar polygons up to rounding
    mesh.for_each_face_halfedge(f, [&](Index h) {
      const Vec3 &u = mesh.position(mesh.from_vertex(h)), &w = mesh.position(mesh.to_vertex(h));
      newell += Vec3{(u.y - w.y) * (u.z + w.z), (u.z - w.z) * (u.x + w.x), (u.x - w.x) * (u.y + w.y)};
    });
    const double length = std::sqrt(dot(newell, newell));
    if (!(length > 0) || !std::isfinite(length)) continue;
    const Vec3 normal = newell / length;
    const Vec3& first = mesh.position(mesh.to_vertex(mesh.face_halfedge(f)));
    SuspectSlab* slab = nullptr;
    for (SuspectSlab& s : slabs)
      if (std::fabs(dot(s.normal, normal)) > 1 - 1e-9) slab = &s;
    if (!slab) {
      if (slabs.size() == kMaxSlabs) continue;
      slab = &slabs.emplace_back();
      slab->normal = normal;
      slab->offset = -dot(normal, first);
    }
    // Its corners' distances from the slab's plane widen it; a face far from every slab's plane
    // stays with the grid.
    double farthest = 0;
    mesh.for_each_face_halfedge(f, [&](Index h) {
      double error;
      const double value = slab->value(mesh.position(mesh.to_vertex(h)), error);
      farthest = std::max(farthest, std::fabs(value) + error);
    });
    if (farthest > 1e-3 * extents[i]) continue;
    slab->half_width = std::max(slab->half_width, farthest);
    slab->box += box_of(f);
    in_slab[i] = 1;
  }
  CGAL::Bbox_3 suspects_box;  // empty
  double cell = 0;
  for (size_t i = 0; i < suspects.size(); ++i) {
    if (in_slab[i]) continue;
    suspects_box += box_of(suspects[i]);
    cell = std::max(cell, extents[i]);
  }
  const bool any_in_grid = std::find(in_slab.begin(), in_slab.end(), 0) != in_slab.end();
  // Point-sized suspects, a grid too fine to index, or deleted faces whose halfedges may still name
  // them: no narrowing.
  if ((any_in_grid && !(cell > 0)) || mesh.has_garbage()) return every_face(mesh);
  const Vec3 origin{suspects_box.xmin(), suspects_box.ymin(), suspects_box.zmin()}, spacing{cell, cell, cell};
  const GridCell last =
      any_in_grid ? grid_cell(Vec3{suspects_box.xmax(), suspects_box.ymax(), suspects_box.zmax()} - origin, spacing)
                  : GridCell{0, 0, 0};
  if (*std::max_element(last.begin(), last.end()) > int64_t(1e12)) return every_face(mesh);
  // Calls `visit` on each cell of `b`, clipped to the suspects' grid (floor is monotone, so boxes
  // that overlap share a cell on every axis); false if `b` covers more cells than `limit`, without
  // visiting.
  auto for_each_cell = [&](const CGAL::Bbox_3& b, int64_t limit, auto&& visit) {
    GridCell lo = grid_cell(Vec3{b.xmin(), b.ymin(), b.zmin()} - origin, spacing);
    GridCell hi = grid_cell(Vec3{b.xmax(), b.ymax(), b.zmax()} - origin, spacing);
    int64_t count = 1;
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis] = std::clamp(lo[axis], int64_t(0), last[axis]), hi[axis] = std::clamp(hi[axis], int64_t(0), last[axis]);
      count *= hi[axis] - lo[axis] + 1;
      if (count > limit) return false;
    }
    for (int64_t i = lo[0]; i <= hi[0]; ++i)
      for (int64_t j = lo[1]; j <= hi[1]; ++j)
        for (int64_t k = lo[2]; k <= hi[2]; ++k) visit(GridCell{i, j, k});
    return true;
  };
  std::unordered_set<GridCell, GridCellHash> occupied;
  // A suspect box is at most a cell wide: 2 cells per axis, 3 where the division rounds up.
  for (size_t i = 0; i < suspects.size(); ++i)
    if (!in_slab[i] && !for_each_cell(box_of(suspects[i]), 27, [&](const GridCell& c) { occupied.insert(c); }))
      return every_face(mesh);
  // Per vertex, a bit per side of the grid suspects' box it lies beyond, and a bit per slab side:
  // a face whose corners are all beyond one side misses everything there, decided from a few bits
  // per corner instead of its box.
  std::vector<uint8_t> beyond(mesh.num_vertices());
  std::vector<uint8_t> off_slab(slabs.empty() ? 0 : mesh.num_vertices());
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    const Vec3& p = mesh.position(v);
    beyond[v] = !any_in_grid ? uint8_t(1)
                             : uint8_t((p.x < suspects_box.xmin()) | (p.x > suspects_box.xmax()) << 1 |
                                       (p.y < suspects_box.ymin()) << 2 | (p.y > suspects_box.ymax()) << 3 |
                                       (p.z < suspects_box.zmin()) << 4 | (p.z > suspects_box.zmax()) << 5);
    for (size_t k = 0; k < slabs.size(); ++k) {
      double error;
      const double value = slabs[k].value(p, error);
      off_slab[v] |= uint8_t((value - error > slabs[k].half_width) << (2 * k) | (value + error < -slabs[k].half_width)
                                                                                    << (2 * k + 1));
    }
  }
  std::vector<Index> near;
  auto next_suspect = suspects.begin();  // the suspects are in order: the first not yet passed
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    if (next_suspect != suspects.end() && *next_suspect == f) {
      near.push_back(f);
      ++next_suspect;
      continue;
    }
    uint8_t all_beyond = 0x3f, all_off_slab = 0xff;
    mesh.for_each_face_halfedge(f, [&](Index h) {
      const Index v = mesh.to_vertex(h);
      all_beyond &= beyond[v];
      if (!slabs.empty()) all_off_slab &= off_slab[v];
    });
    const bool maybe_in_grid = !all_beyond;
    bool maybe_in_slab = false;
    for (size_t k = 0; k < slabs.size(); ++k) maybe_in_slab |= !(all_off_slab >> (2 * k) & 3);
    if (!maybe_in_grid && !maybe_in_slab) continue;
    const CGAL::Bbox_3 box = box_of(f);
    bool found = false;
    for (size_t k = 0; k < slabs.size() && maybe_in_slab && !found; ++k)
      found = !(all_off_slab >> (2 * k) & 3) && CGAL::do_overlap(box, slabs[k].box);
    // A face much larger than a cell is kept rather than visited cell by cell.
    if (!found && maybe_in_grid &&
        !for_each_cell(box, 512, [&](const GridCell& c) { found = found || occupied.count(c) > 0; }))
      found = true;
    if (found) near.push_back(f);
  }
  return near;
}

// `suspects` null: every pair is searched. Otherwise (sorted, none twice, not empty) only the faces
// that may meet a suspect one.
std::vector<std::pair<Index, Index>> face_pairs_meeting(const Mesh& mesh, const std::vector<Index>* suspects) {
  const std::vector<Index> searched = suspects ? faces_near(mesh, *suspects) : every_face(mesh);
  // Weld exactly equal positions, so that faces meeting at a split non-manifold vertex count as
  // sharing it, as they did in the file.
  std::vector<Point> points;
  std::vector<Index> id(mesh.num_vertices(), kInvalid);
  {
    std::unordered_map<Vec3, Index, Vec3Hash> first;
    first.reserve(std::min<size_t>(mesh.num_vertices(), searched.size() * 3));
    auto weld = [&](Index v) {
      if (id[v] != kInvalid) return;
      const Vec3& p = mesh.position(v);
      const auto [it, inserted] = first.emplace(p, static_cast<Index>(points.size()));
      if (inserted) points.emplace_back(p.x, p.y, p.z);
      id[v] = it->second;
    };
    if (!suspects) {
      for (Index v = 0; v < mesh.num_vertices(); ++v) weld(v);
    } else {
      for (const Index f : searched) mesh.for_each_face_halfedge(f, [&](Index h) { weld(mesh.to_vertex(h)); });
    }
  }
  std::vector<SoupTriangle> triangles;
  triangles.reserve(searched.size() * 2);
  std::vector<char> from_suspect;  // per triangle, with suspects
  auto next_suspect = suspects ? suspects->begin() : std::vector<Index>::const_iterator{};
  for (const Index f : searched) {
    // Every suspect face is searched, and both lists are in order.
    const bool is_suspect = suspects && next_suspect != suspects->end() && *next_suspect == f;
    next_suspect += is_suspect;
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      const SoupTriangle t{{id[a], id[b], id[c]}, f};
      // Zero-area triangles have no interior to cross (and CGAL's tests reject them).
      if (CGAL::collinear(points[t.v[0]], points[t.v[1]], points[t.v[2]])) return;
      triangles.push_back(t);
      if (suspects) from_suspect.push_back(is_suspect);
    });
  }
  std::vector<std::pair<Index, Index>> face_pairs;
  // With suspects, only pairs that hold one: the others are among faces that did not change.
  auto record_if_meeting = [&](size_t i, size_t j, std::vector<std::pair<Index, Index>>& out) {
    const SoupTriangle& a = triangles[i];
    const SoupTriangle& b = triangles[j];
    if (a.face == b.face) return;  // the fan of one polygon
    if (suspects && !from_suspect[i] && !from_suspect[j]) return;
    if (triangles_intersect(points, a, b)) out.emplace_back(std::min(a.face, b.face), std::max(a.face, b.face));
  };
  if (triangles.empty()) return face_pairs;
  const Vec3 origin{points[0].x(), points[0].y(), points[0].z()};
  auto float_box_of_triangle = [&](size_t i) {
    const SoupTriangle& t = triangles[i];
    return float_box_of(points[t.v[0]].bbox() + points[t.v[1]].bbox() + points[t.v[2]].bbox(), origin);
  };
  std::vector<std::vector<std::pair<Index, Index>>> found;
  found.reserve(2);  // one per thread; the references handed out must stay valid
  for_each_overlapping_box_pair(triangles.size(), float_box_of_triangle, [&] {
    auto* out = &found.emplace_back();
    return [&, out](size_t i, size_t j) { record_if_meeting(i, j, *out); };
  });
  for (const auto& pairs : found) face_pairs.insert(face_pairs.end(), pairs.begin(), pairs.end());
  std::sort(face_pairs.begin(), face_pairs.end());
  face_pairs.erase(std::unique(face_pairs.begin(), face_pairs.end()), face_pairs.end());
  return face_pairs;
}
}  // namespace

size_t count_self_intersections(const Mesh& mesh) { return face_pairs_meeting(mesh, nullptr).size(); }

std::vector<std::pair<Index, Index>> self_intersecting_face_pairs(const Mesh& mesh) {
  return face_pairs_meeting(mesh, nullptr);
}

std::vector<std::pair<Index, Index>> self_intersecting_face_pairs(const Mesh& mesh, const std::vector<char>& suspect) {
  std::vector<Index> suspect_faces;
  for (Index f = 0; f < suspect.size(); ++f)
    if (suspect[f]) suspect_faces.push_back(f);
  return self_intersecting_face_pairs(mesh, suspect_faces);
}

std::vector<std::pair<Index, Index>> self_intersecting_face_pairs(const Mesh& mesh,
                                                                  const std::vector<Index>& suspect_faces) {
  if (suspect_faces.empty()) return {};
  return face_pairs_meeting(mesh, &suspect_faces);
}

size_t count_zero_area_faces(const Mesh& mesh) {
  size_t flat_faces = 0;
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    bool flat = true;
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      const Vec3 &p = mesh.position(a), &q = mesh.position(b), &r = mesh.position(c);
      flat = flat && CGAL::collinear(Point(p.x, p.y, p.z), Point(q.x, q.y, q.z), Point(r.x, r.y, r.z));
    });
    flat_faces += flat;
  }
  return flat_faces;
}

std::string zero_area_or_crossing_defect(const Mesh& mesh) {
  if (const size_t flat = count_zero_area_faces(mesh)) return std::to_string(flat) + " zero-area faces";
  if (const size_t crossings = count_self_intersections(mesh))
    return std::to_string(crossings) + " crossing face pairs";
  return "";
}

}  // namespace meshpro::exact
