#include "approx/mesh/overlapping_boxes.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

namespace meshpro {

namespace {

// At most this many boxes in a leaf: the pairs in and between leaves are tested one by one, which
// is cheaper than more levels of nodes for a few boxes (and leaves of 4 to 8 hold the tree to
// about one node per three boxes).
constexpr uint32_t kLeafBoxes = 8;

// The nearest float, clamped to a float's range so that the cast stays defined. Both rounding and
// clamping keep order (x <= y gives float_of(x) <= float_of(y)), so boxes that overlap or touch as
// doubles still do as floats, and no rounding outward is needed.
float float_of(double x) { return static_cast<float>(std::clamp(x, double(-FLT_MAX), double(FLT_MAX))); }

// The bits of x < 1024 spread to every third bit of the result, for Morton codes.
uint32_t spread_bits(uint32_t x) {
  x = (x | x << 16) & 0x30000ffu;
  x = (x | x << 8) & 0x300f00fu;
  x = (x | x << 4) & 0x30c30c3u;
  return (x | x << 2) & 0x9249249u;
}

FloatBox merged(const FloatBox& a, const FloatBox& b) {
  FloatBox m;
  for (int k = 0; k < 3; ++k) m.lo[k] = std::min(a.lo[k], b.lo[k]), m.hi[k] = std::max(a.hi[k], b.hi[k]);
  return m;
}

}  // namespace

FloatBox float_box(const Vec3& lo, const Vec3& hi, const Vec3& origin) {
  return {{float_of(lo.x - origin.x), float_of(lo.y - origin.y), float_of(lo.z - origin.z)},
          {float_of(hi.x - origin.x), float_of(hi.y - origin.y), float_of(hi.z - origin.z)}};
}

void BoxTree::build_tree() {
  const uint32_t n = static_cast<uint32_t>(boxes_.size());
  if (n == 0) return;
  // The boxes in the order of their centres' Morton codes (a grid of 1024 cells a side over the
  // centres), sorted by two radix passes: boxes near in that order are near in space.
  // Centres (doubled) in doubles, which neither overflow nor lose order.
  auto centre = [&](uint32_t i, int a) { return double(boxes_[i].lo[a]) + double(boxes_[i].hi[a]); };
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (uint32_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], centre(i, a)), hi[a] = std::max(hi[a], centre(i, a));
  double scale[3];
  for (int a = 0; a < 3; ++a) scale[a] = hi[a] > lo[a] ? 1023.0 / (hi[a] - lo[a]) : 0.0;
  std::vector<uint64_t>& keys = keys_;
  keys.resize(n);
  std::vector<uint64_t> sorted_keys(n);
  for (uint32_t i = 0; i < n; ++i) {
    uint32_t code = 0;
    for (int a = 0; a < 3; ++a) {
      const double cell = (centre(i, a) - lo[a]) * scale[a];  // not > 0 when NaN
      code |= spread_bits(cell > 0 ? std::min(static_cast<uint32_t>(cell), 1023u) : 0u) << a;
    }
    keys[i] = uint64_t(code) << 32 | i;
  }
  constexpr int kDigitBits = 15;
  for (int shift = 32; shift < 62; shift += kDigitBits) {
    std::vector<uint32_t> start(1 + (1u << kDigitBits), 0);
    auto digit = [shift](uint64_t key) { return (key >> shift) & ((1u << kDigitBits) - 1); };
    for (uint64_t key : keys) ++start[digit(key) + 1];
    for (size_t d = 1; d < start.size(); ++d) start[d] += start[d - 1];
    for (uint64_t key : keys) sorted_keys[start[digit(key)]++] = key;
    keys.swap(sorted_keys);
  }
  std::vector<uint64_t>().swap(sorted_keys);
  // The boxes moved into that order in place, cycle by cycle: position k takes the box ids_[k].
  ids_.resize(n);
  for (uint32_t k = 0; k < n; ++k) ids_[k] = static_cast<uint32_t>(keys[k]);
  std::vector<bool> placed(n, false);
  for (uint32_t start = 0; start < n; ++start) {
    if (placed[start]) continue;
    const FloatBox first = boxes_[start];
    for (uint32_t k = start;;) {
      placed[k] = true;
      const uint32_t from = ids_[k];
      if (from == start) {
        boxes_[k] = first;
        break;
      }
      boxes_[k] = boxes_[from];
      k = from;
    }
  }
  nodes_.reserve(n / 3 + 1);
  build(0, n);
  std::vector<uint64_t>().swap(keys_);
}

uint32_t BoxTree::build(uint32_t first, uint32_t count) {
  const uint32_t node = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back({});
  if (count <= kLeafBoxes) {
    FloatBox box = boxes_[first];
    for (uint32_t k = first + 1; k < first + count; ++k) box = merged(box, boxes_[k]);
    nodes_[node] = {box, first, count};
    return node;
  }
  // Split where the highest bit in which the range's codes differ turns on: a plane of the grid,
  // so that the two halves' boxes overlap little. Boxes of one cell split in the middle.
  uint32_t half = first + count / 2;
  const uint32_t low = keys_[first] >> 32, high = keys_[first + count - 1] >> 32;
  if (low != high) {
    const uint64_t bit = uint64_t(1) << (32 + 31 - __builtin_clz(low ^ high));
    half = static_cast<uint32_t>(std::partition_point(keys_.begin() + first, keys_.begin() + first + count,
                                                      [bit](uint64_t key) { return (key & bit) == 0; }) -
                                 keys_.begin());
  }
  build(first, half - first);  // node + 1
  const uint32_t second = build(half, first + count - half);
  nodes_[node] = {merged(nodes_[node + 1].box, nodes_[second].box), second, 0};
  return node;
}

namespace overlapping_boxes_detail {

std::vector<Task> tasks(const BoxTree& tree, int depth) {
  std::vector<Task> out;
  auto add = [&](auto& self, uint32_t node, int level) -> void {
    const BoxTree::Node& n = tree.nodes()[node];
    if (n.count > 0 || level == depth) {
      out.push_back({node, node});
      return;
    }
    out.push_back({node + 1, n.first});
    self(self, node + 1, level + 1);
    self(self, n.first, level + 1);
  };
  add(add, 0, 0);
  return out;
}

}  // namespace overlapping_boxes_detail

}  // namespace meshpro
