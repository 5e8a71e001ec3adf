#pragma once
// What every exact search over a triangle soup asks of a pair of triangles whose boxes overlap
// (approx/mesh/overlapping_boxes.h finds those), for the translation units of exact/ only: whether
// they meet other than through the points they share. The contact test is written once for
// any CGAL kernel: the filtered doubles of Epick on input coordinates, the exact kernel on
// constructed ones.
#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <vector>

#include "approx/mesh/overlapping_boxes.h"

namespace meshpro::exact {

// A CGAL box as a float box about `origin`, for the search of approx/mesh/overlapping_boxes.
inline FloatBox float_box_of(const CGAL::Bbox_3& b, const Vec3& origin) {
  return float_box({b.xmin(), b.ymin(), b.zmin()}, {b.xmax(), b.ymax(), b.zmax()}, origin);
}

// How many corners two triangles share (by point id), and where: a[i] == b[j] for the last pair.
struct SharedCorners {
  int count = 0;
  int in_a = -1, in_b = -1;
};
template <class Id>
SharedCorners shared_corners(const std::array<Id, 3>& a, const std::array<Id, 3>& b) {
  SharedCorners s;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) ++s.count, s.in_a = i, s.in_b = j;
  return s;
}

// A filtered 2D orientation of doubles on coordinates (i, j): the sign of det(q - p, r - p) where
// floating point proves it (Shewchuk's error bound for this formula, "ccwerrboundA"), else 0.
inline int certain_orientation_2(const double* p, const double* q, const double* r, int i, int j) {
  const double left = (q[i] - p[i]) * (r[j] - p[j]), right = (q[j] - p[j]) * (r[i] - p[i]);
  const double det = left - right;
  const double epsilon = 0x1p-53;
  const double bound = (3 + 16 * epsilon) * epsilon * (std::abs(left) + std::abs(right));
  return det > bound ? 1 : det < -bound ? -1 : 0;
}

// Whether the shadows of two triangles of doubles on the coordinate plane most nearly parallel to
// `a` are provably apart: one triangle's edge has the other wholly and strictly beyond it (for two
// convex shapes some edge's line separates them when they are apart). Triangles whose shadows are
// apart are apart. Cheap and never wrong, so it goes first: nearly coplanar faces whose boxes
// overlap (a flat part of a rotated model, the pieces of one cut face after rounding) are
// the usual pairs, and settling them by their planes takes exact arithmetic.
using DoubleTriangle = std::array<std::array<double, 3>, 3>;
inline bool shadows_apart(const DoubleTriangle& a, const DoubleTriangle& b) {
  auto normal_component = [&](int i, int j) {
    return (a[1][i] - a[0][i]) * (a[2][j] - a[0][j]) - (a[1][j] - a[0][j]) * (a[2][i] - a[0][i]);
  };
  const double n[3] = {std::abs(normal_component(1, 2)), std::abs(normal_component(2, 0)),
                       std::abs(normal_component(0, 1))};
  const int dropped = n[0] >= n[1] && n[0] >= n[2] ? 0 : n[1] >= n[2] ? 1 : 2;
  const int i = (dropped + 1) % 3, j = (dropped + 2) % 3;
  auto edge_separates = [&](const DoubleTriangle& t, const DoubleTriangle& other) {
    const int inside = certain_orientation_2(t[0].data(), t[1].data(), t[2].data(), i, j);
    if (inside == 0) return false;  // seen edge-on in this shadow, or too thin to tell
    for (int e = 0; e < 3; ++e) {
      const double *p = t[e].data(), *q = t[(e + 1) % 3].data();
      bool beyond = true;
      for (int k = 0; k < 3 && beyond; ++k) beyond = certain_orientation_2(p, q, other[k].data(), i, j) == -inside;
      if (beyond) return true;
    }
    return false;
  };
  return edge_separates(a, b) || edge_separates(b, a);
}

// A filtered 3D orientation of doubles: the sign of det(a - d, b - d, c - d) where floating point
// proves it (Shewchuk's error bound for this formula, "o3derrboundA"), else 0.
inline int certain_orientation_3(const std::array<double, 3>& a, const std::array<double, 3>& b,
                                 const std::array<double, 3>& c, const std::array<double, 3>& d) {
  const double adx = a[0] - d[0], ady = a[1] - d[1], adz = a[2] - d[2];
  const double bdx = b[0] - d[0], bdy = b[1] - d[1], bdz = b[2] - d[2];
  const double cdx = c[0] - d[0], cdy = c[1] - d[1], cdz = c[2] - d[2];
  const double bc = bdy * cdz, cb = bdz * cdy, ca = cdy * adz, ac = cdz * ady, ab = ady * bdz, ba = adz * bdy;
  const double det = adx * (bc - cb) + bdx * (ca - ac) + cdx * (ab - ba);
  const double permanent = std::abs(adx) * (std::abs(bc) + std::abs(cb)) +
                           std::abs(bdx) * (std::abs(ca) + std::abs(ac)) +
                           std::abs(cdx) * (std::abs(ab) + std::abs(ba));
  const double epsilon = 0x1p-53;
  const double bound = (7 + 56 * epsilon) * epsilon * permanent;
  return det > bound ? 1 : det < -bound ? -1 : 0;
}

// Whether one triangle of doubles lies provably and strictly on one side of the other's plane:
// then they are apart. Three filtered orientations, which settle most pairs whose boxes overlap
// without constructing a triangle; the pairs they leave (nearly coplanar, or crossing) go on.
inline bool planes_apart(const DoubleTriangle& a, const DoubleTriangle& b) {
  auto beyond_plane = [](const DoubleTriangle& t, const DoubleTriangle& other) {
    const int first = certain_orientation_3(t[0], t[1], t[2], other[0]);
    return first != 0 && certain_orientation_3(t[0], t[1], t[2], other[1]) == first &&
           certain_orientation_3(t[0], t[1], t[2], other[2]) == first;
  };
  return beyond_plane(a, b) || beyond_plane(b, a);
}

// Whether two proper triangles meet other than through the corners they share (ids `a`, `b`,
// points `pa`, `pb`). CGAL's self_intersections rules: no shared corner, any contact; one shared
// corner, the edge opposite it in either triangle meets the other triangle; a shared edge, the
// triangles are coplanar and fold onto the same side of it; three, a duplicate, which overlaps.
template <class Kernel, class Id>
bool triangles_meet(const std::array<Id, 3>& a, const std::array<Id, 3>& b,
                    const std::array<const typename Kernel::Point_3*, 3>& pa,
                    const std::array<const typename Kernel::Point_3*, 3>& pb) {
  using Triangle = typename Kernel::Triangle_3;
  using Segment = typename Kernel::Segment_3;
  const SharedCorners s = shared_corners(a, b);
  if constexpr (std::is_same_v<typename Kernel::Point_3, CGAL::Epick::Point_3>) {
    if (s.count == 0) {
      auto coordinates = [](const auto& p) {
        DoubleTriangle t;
        for (int k = 0; k < 3; ++k) t[k] = {p[k]->x(), p[k]->y(), p[k]->z()};
        return t;
      };
      const DoubleTriangle ta = coordinates(pa), tb = coordinates(pb);
      if (planes_apart(ta, tb) || shadows_apart(ta, tb)) return false;
    }
  }
  if (s.count == 0) return CGAL::do_intersect(Triangle(*pa[0], *pa[1], *pa[2]), Triangle(*pb[0], *pb[1], *pb[2]));
  if (s.count == 1) {
    // When b's other corners lie strictly on one side of a's plane, b meets that plane (and a)
    // only at the shared corner: two orientation tests settle what is usual on a smooth surface.
    const CGAL::Orientation first = CGAL::orientation(*pa[0], *pa[1], *pa[2], *pb[(s.in_b + 1) % 3]);
    if (first != CGAL::COPLANAR && first == CGAL::orientation(*pa[0], *pa[1], *pa[2], *pb[(s.in_b + 2) % 3]))
      return false;
    const Segment opposite_a(*pa[(s.in_a + 1) % 3], *pa[(s.in_a + 2) % 3]);
    const Segment opposite_b(*pb[(s.in_b + 1) % 3], *pb[(s.in_b + 2) % 3]);
    return CGAL::do_intersect(opposite_a, Triangle(*pb[0], *pb[1], *pb[2])) ||
           CGAL::do_intersect(opposite_b, Triangle(*pa[0], *pa[1], *pa[2]));
  }
  if (s.count == 2) {
    int ra = 0, rb = 0;  // the unshared corners
    for (int i = 0; i < 3; ++i) {
      if (a[i] != b[0] && a[i] != b[1] && a[i] != b[2]) ra = i;
      if (b[i] != a[0] && b[i] != a[1] && b[i] != a[2]) rb = i;
    }
    const auto& p = *pa[(ra + 1) % 3];
    const auto& q = *pa[(ra + 2) % 3];
    return CGAL::coplanar(p, q, *pa[ra], *pb[rb]) &&
           CGAL::coplanar_orientation(p, q, *pa[ra], *pb[rb]) == CGAL::POSITIVE;
  }
  return true;
}

}  // namespace meshpro::exact
