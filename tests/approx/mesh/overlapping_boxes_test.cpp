// The search for overlapping boxes: every pair that overlaps or touches, each once, on one thread
// and on two; float rounding only ever adds pairs.
#include "approx/mesh/overlapping_boxes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

namespace meshpro {
namespace {

using Pairs = std::vector<std::pair<size_t, size_t>>;

struct DoubleBox {
  Vec3 lo, hi;
};

bool overlap(const DoubleBox& a, const DoubleBox& b) {
  return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y && a.lo.z <= b.hi.z &&
         b.lo.z <= a.hi.z;
}

// Every pair, by a sweep along x: slow but plainly right.
Pairs overlapping_by_sweep(const std::vector<DoubleBox>& boxes) {
  std::vector<size_t> order(boxes.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return boxes[a].lo.x < boxes[b].lo.x; });
  Pairs pairs;
  for (size_t k = 0; k < order.size(); ++k)
    for (size_t l = k + 1; l < order.size() && boxes[order[l]].lo.x <= boxes[order[k]].hi.x; ++l)
      if (overlap(boxes[order[k]], boxes[order[l]]))
        pairs.push_back({std::min(order[k], order[l]), std::max(order[k], order[l])});
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

// The pairs the search reports, each as (smaller, larger), sorted; fails on a pair reported twice.
Pairs overlapping_by_search(const std::vector<DoubleBox>& boxes, const Vec3& origin) {
  auto box_of = [&](size_t i) { return float_box(boxes[i].lo, boxes[i].hi, origin); };
  std::vector<Pairs> found;
  found.reserve(2);
  for_each_overlapping_box_pair(boxes.size(), box_of, [&] {
    Pairs* out = &found.emplace_back();
    return [out](size_t i, size_t j) { out->push_back({std::min(i, j), std::max(i, j)}); };
  });
  EXPECT_LE(found.size(), 2u);
  Pairs pairs;
  for (const Pairs& p : found) pairs.insert(pairs.end(), p.begin(), p.end());
  std::sort(pairs.begin(), pairs.end());
  EXPECT_EQ(std::adjacent_find(pairs.begin(), pairs.end()), pairs.end()) << "a pair reported twice";
  for (const auto& [i, j] : pairs) EXPECT_NE(i, j);
  return pairs;
}

// Boxes with integer corners (exact as floats, so the search must find exactly the pairs of the
// doubles): touching faces, edges and corners, points, and duplicates.
std::vector<DoubleBox> integer_boxes(size_t n, int extent, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> at(0, extent), size(0, 3);
  std::vector<DoubleBox> boxes;
  for (size_t i = 0; i < n; ++i) {
    const Vec3 lo{double(at(random)), double(at(random)), double(at(random))};
    boxes.push_back({lo, lo + Vec3{double(size(random)), double(size(random)), double(size(random))}});
    if (i % 97 == 0) boxes.push_back(boxes.back());  // a duplicate
  }
  return boxes;
}

TEST(OverlappingBoxes, FindsExactlyThePairsThatOverlapOrTouchOnOneThread) {
  const std::vector<DoubleBox> boxes = integer_boxes(3000, 40, 1);
  const Pairs expected = overlapping_by_sweep(boxes);
  ASSERT_GT(expected.size(), 3000u);
  EXPECT_EQ(overlapping_by_search(boxes, {0, 0, 0}), expected);
}

TEST(OverlappingBoxes, FindsExactlyThePairsThatOverlapOrTouchOnTwoThreads) {
  const std::vector<DoubleBox> boxes = integer_boxes(2 * kTwoThreadBoxes, 130, 2);
  const Pairs expected = overlapping_by_sweep(boxes);
  ASSERT_GT(expected.size(), boxes.size());
  EXPECT_EQ(overlapping_by_search(boxes, {0, 0, 0}), expected);
}

TEST(OverlappingBoxes, BoxesThatTouchFarFromTheOriginStillMeet) {
  // Boxes a millionth wide a million away, each touching the next exactly (in doubles far finer
  // than a float's step there), in a row and in a column.
  std::vector<DoubleBox> boxes;
  const double step = std::ldexp(1.0, -20), base = 1e6 + 0.1;
  for (int i = 0; i < 200; ++i) {
    boxes.push_back({{base + i * step, base, base}, {base + (i + 1) * step, base + step, base + step}});
    boxes.push_back({{base, base + (i + 2) * step, base}, {base + step, base + (i + 3) * step, base + step}});
  }
  const Pairs found_near = overlapping_by_search(boxes, boxes.front().lo);
  const Pairs found_far = overlapping_by_search(boxes, {0, 0, 0});
  for (const auto& pair : overlapping_by_sweep(boxes)) {
    EXPECT_TRUE(std::binary_search(found_near.begin(), found_near.end(), pair));
    EXPECT_TRUE(std::binary_search(found_far.begin(), found_far.end(), pair));
  }
  // About an origin among them, floats tell these boxes apart: few pairs beyond the true ones.
  EXPECT_LT(found_near.size(), overlapping_by_sweep(boxes).size() + boxes.size());
}

TEST(OverlappingBoxes, BoxesOfAnyDoublesThatShareACoordinateAreAllFound) {
  // Small boxes of arbitrary doubles, every other one touching the one before exactly (its lo is
  // the other's hi on one axis): the tree keeps each box within its leaf's box rounded outward,
  // so no pair is lost, and few that do not touch are added.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> at(-1, 1), size(1e-4, 3e-3);
  std::vector<DoubleBox> boxes;
  for (size_t i = 0; i < 2 * kTwoThreadBoxes; ++i) {
    DoubleBox box;
    box.lo = {at(random), at(random), at(random)};
    if (i % 2 == 1) {
      const DoubleBox& before = boxes.back();
      const int axis = static_cast<int>(i / 2 % 3);
      box.lo = before.lo;
      box.lo[axis] = before.hi[axis];
    }
    box.hi = box.lo + Vec3{size(random), size(random), size(random)};
    boxes.push_back(box);
  }
  const Pairs expected = overlapping_by_sweep(boxes);
  ASSERT_GE(expected.size(), kTwoThreadBoxes);
  const Pairs found = overlapping_by_search(boxes, {0.3, -0.2, 0.1});
  for (const auto& pair : expected) ASSERT_TRUE(std::binary_search(found.begin(), found.end(), pair));
  EXPECT_LT(found.size(), expected.size() + expected.size() / 20);
}

TEST(OverlappingBoxes, FewBoxes) {
  EXPECT_TRUE(overlapping_by_search({}, {0, 0, 0}).empty());
  EXPECT_TRUE(overlapping_by_search({{{0, 0, 0}, {1, 1, 1}}}, {0, 0, 0}).empty());
  const Pairs two = overlapping_by_search({{{0, 0, 0}, {1, 1, 1}}, {{1, 1, 1}, {2, 2, 2}}}, {0, 0, 0});
  EXPECT_EQ(two, (Pairs{{0, 1}}));
  EXPECT_TRUE(overlapping_by_search({{{0, 0, 0}, {1, 1, 1}}, {{1, 1, 1.5}, {2, 2, 2}}}, {0, 0, 0}).empty());
}

TEST(OverlappingBoxes, IdenticalBoxesAndBoxesBeyondAFloatsRange) {
  // One cell of the tree's grid, split in the middle: every pair.
  const std::vector<DoubleBox> same(40, DoubleBox{{1, 2, 3}, {1.5, 2.5, 3.5}});
  EXPECT_EQ(overlapping_by_search(same, {0, 0, 0}).size(), 40u * 39u / 2u);
  // Clamped to the largest floats, in order: far points stay apart, a box across them meets both.
  const std::vector<DoubleBox> huge = {{{1e300, 1e300, 1e300}, {1e300, 1e300, 1e300}},
                                       {{-1e300, -1e300, -1e300}, {-1e300, -1e300, -1e300}},
                                       {{-1e300, -1e300, -1e300}, {1e300, 1e300, 1e300}}};
  EXPECT_EQ(overlapping_by_search(huge, {0, 0, 0}), (Pairs{{0, 2}, {1, 2}}));
}

}  // namespace
}  // namespace meshpro
