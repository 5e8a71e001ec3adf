#pragma once
// What every exact search over a triangle soup asks of a pair of triangles whose boxes overlap
// (approx/mesh/overlapping_boxes.h finds those), for the translation units of exact/ only: whether
// they meet other than through the points they share. The contact test is written once for
// any CGAL kernel: the filtered doubles of Epick on input coordinates, the exact kernel on
// constructed ones.
#include <CGAL/Bbox_3.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cstddef>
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
