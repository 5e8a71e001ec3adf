#pragma once
// Two questions every exact search over a triangle soup asks, for the translation units of exact/
// only: which triangles' boxes overlap (on two threads when there are many), and whether two
// triangles meet other than through the points they share. The contact test is written once for
// any CGAL kernel: the filtered doubles of Epick on input coordinates, the exact kernel on
// constructed ones.
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <thread>
#include <vector>

namespace meshpro::exact {

using ContactBox = CGAL::Box_intersection_d::Box_with_info_d<double, 3, size_t>;

// Below this many boxes CGAL's segment tree stops splitting and scans. Mesh faces are small boxes
// that meet few others, so scanning much sooner than CGAL's default of 10 pays.
constexpr std::ptrdiff_t kBoxScanCutoff = 1000;
// From this many boxes the search runs on two threads (below it, starting a thread costs more
// than it saves).
constexpr size_t kSplitSearchBoxes = 50000;

// Calls on_overlap(a, b) for each pair of overlapping boxes, at least once (pairs straddling the
// split of a two-thread search are met twice: callers collect and deduplicate). `make_callback()`
// makes one callback per thread, so that each thread collects into its own storage. `boxes` is
// consumed (reordered, or emptied).
template <class MakeCallback>
void for_each_overlapping_box_pair(std::vector<ContactBox>& boxes, MakeCallback make_callback) {
  using Traits = CGAL::Box_intersection_d::Box_traits_d<ContactBox>;
  if (boxes.size() < kSplitSearchBoxes || std::thread::hardware_concurrency() < 2) {
    CGAL::box_self_intersection_d<CGAL::Sequential_tag>(boxes.begin(), boxes.end(), make_callback(), Traits(),
                                                        kBoxScanCutoff);
    return;
  }
  // Two halves on two threads, split at the median x: boxes starting at or left of it, and boxes
  // ending right of it. Two overlapping boxes overlap on an interval that starts left of the split
  // (then both start there) or right of it (then both end there), so every pair is met in one
  // half. (CGAL's own parallel search was slower than its sequential one on two cores.)
  std::vector<double> starts(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i) starts[i] = boxes[i].min_coord(0);
  std::nth_element(starts.begin(), starts.begin() + starts.size() / 2, starts.end());
  const double split = starts[starts.size() / 2];
  std::vector<ContactBox> left, right;
  for (const ContactBox& box : boxes) {
    if (box.min_coord(0) <= split) left.push_back(box);
    if (box.max_coord(0) > split) right.push_back(box);
  }
  std::vector<ContactBox>().swap(boxes);  // the halves hold them now
  auto left_callback = make_callback();
  auto right_callback = make_callback();
  std::thread other([&] {
    CGAL::box_self_intersection_d<CGAL::Sequential_tag>(right.begin(), right.end(), right_callback, Traits(),
                                                        kBoxScanCutoff);
  });
  CGAL::box_self_intersection_d<CGAL::Sequential_tag>(left.begin(), left.end(), left_callback, Traits(),
                                                      kBoxScanCutoff);
  other.join();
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
