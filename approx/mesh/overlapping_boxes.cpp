#include "approx/mesh/overlapping_boxes.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

namespace meshpro {

namespace {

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

// A box's centre on axis a, doubled: the sum of two floats, exact in doubles.
double doubled_centre(const FloatBox& box, int a) { return double(box.lo[a]) + double(box.hi[a]); }

// Where the range [first, first + count) of the sorted keys splits: where the highest bit in which
// its codes differ turns on (a plane of the grid, so that the two halves' boxes overlap little), or
// in the middle when they share one cell.
uint32_t split_of(const std::vector<uint64_t>& keys, uint32_t first, uint32_t count) {
  const uint32_t low = keys[first] >> 32, high = keys[first + count - 1] >> 32;
  if (low == high) return first + count / 2;
  const uint64_t bit = uint64_t(1) << (32 + 31 - __builtin_clz(low ^ high));
  return static_cast<uint32_t>(std::partition_point(keys.begin() + first, keys.begin() + first + count,
                                                    [bit](uint64_t key) { return (key & bit) == 0; }) -
                               keys.begin());
}

uint32_t count_nodes(const std::vector<uint64_t>& keys, uint32_t first, uint32_t count) {
  if (count <= kLeafBoxes) return 1;
  const uint32_t half = split_of(keys, first, count);
  return 1 + count_nodes(keys, first, half - first) + count_nodes(keys, half, first + count - half);
}

// Nodes in depth-first order: an inner node's first child follows it.
uint32_t add_nodes(const std::vector<uint64_t>& keys, uint32_t first, uint32_t count,
                   std::vector<BoxTree::Node>& nodes) {
  const uint32_t node = static_cast<uint32_t>(nodes.size());
  nodes.push_back({{}, first, count});
  if (count <= kLeafBoxes) return node;
  const uint32_t half = split_of(keys, first, count);
  add_nodes(keys, first, half - first, nodes);  // node + 1
  nodes[node] = {{}, add_nodes(keys, half, first + count - half, nodes), 0};
  return node;
}

}  // namespace

FloatBox float_box(const Vec3& lo, const Vec3& hi, const Vec3& origin) {
  return {{float_of(lo.x - origin.x), float_of(lo.y - origin.y), float_of(lo.z - origin.z)},
          {float_of(hi.x - origin.x), float_of(hi.y - origin.y), float_of(hi.z - origin.z)}};
}

void BoxTree::CentreBounds::add(const FloatBox& box) {
  for (int a = 0; a < 3; ++a)
    lo[a] = std::min(lo[a], doubled_centre(box, a)), hi[a] = std::max(hi[a], doubled_centre(box, a));
}

uint32_t BoxTree::CentreBounds::morton_code(const FloatBox& box) const {
  uint32_t code = 0;
  for (int a = 0; a < 3; ++a) {
    const double scale = hi[a] > lo[a] ? 1023.0 / (hi[a] - lo[a]) : 0.0;
    const double cell = (doubled_centre(box, a) - lo[a]) * scale;  // not > 0 when NaN
    code |= spread_bits(cell > 0 ? std::min(static_cast<uint32_t>(cell), 1023u) : 0u) << a;
  }
  return code;
}

void BoxTree::set_leaf_boxes(const Node& leaf, const FloatBox* boxes) {
  // Rounded outward by a step beyond the nearest: that covers the rounding of lo + q * step in
  // leaf_boxes and of the products here, far below a step (a leaf's extent is zero, when every
  // step is, or at least a float's step at its corners).
  for (int a = 0; a < 3; ++a) {
    const double lo = leaf.box.lo[a], extent = double(leaf.box.hi[a]) - lo;
    const double per_unit = extent > 0 ? 65535.0 / extent : 0.0;
    for (uint32_t k = 0; k < leaf.count; ++k) {
      LeafBox& q = boxes_[leaf.first + k];
      const double from = (boxes[k].lo[a] - lo) * per_unit, to = (boxes[k].hi[a] - lo) * per_unit;
      q.lo[a] = from >= 2 ? static_cast<uint16_t>(std::min(from, 65535.0) - 1) : 0;
      q.hi[a] = to <= 65533 ? static_cast<uint16_t>(to) + 2 : 65535;  // not below ceil(to) + 1
    }
  }
}

void BoxTree::build_nodes(std::vector<uint64_t>& keys) {
  const uint32_t n = static_cast<uint32_t>(keys.size());
  // Boxes near in Morton order are near in space. Two radix passes of 15 bits sort the codes.
  {
    std::vector<uint64_t> sorted_keys(n);
    constexpr int kDigitBits = 15;
    for (int shift = 32; shift < 62; shift += kDigitBits) {
      std::vector<uint32_t> start(1 + (1u << kDigitBits), 0);
      auto digit = [shift](uint64_t key) { return (key >> shift) & ((1u << kDigitBits) - 1); };
      for (uint64_t key : keys) ++start[digit(key) + 1];
      for (size_t d = 1; d < start.size(); ++d) start[d] += start[d - 1];
      for (uint64_t key : keys) sorted_keys[start[digit(key)]++] = key;
      keys.swap(sorted_keys);
    }
  }
  ids_.resize(n);
  for (uint32_t k = 0; k < n; ++k) ids_[k] = static_cast<uint32_t>(keys[k]);
  nodes_.reserve(count_nodes(keys, 0, n));
  add_nodes(keys, 0, n, nodes_);
  std::vector<uint64_t>().swap(keys);
}

void BoxTree::set_inner_boxes() {
  // Children come after their parent: from the last node back, each inner node's are set.
  for (size_t k = nodes_.size(); k-- > 0;)
    if (nodes_[k].count == 0) nodes_[k].box = merged(nodes_[k + 1].box, nodes_[nodes_[k].first].box);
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
