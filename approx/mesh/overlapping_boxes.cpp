#include "approx/mesh/overlapping_boxes.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <thread>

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
  const uint32_t n = static_cast<uint32_t>(entries_.size());
  if (n == 0) return;
  nodes_.reserve(n / 3 + 1);
  if (n < kTwoThreadBoxes || n <= kLeafBoxes || std::thread::hardware_concurrency() < 2) {
    build(0, n, nodes_);
    return;
  }
  // The root split here, its two subtrees built at once, the second's node links moved past the first's.
  uint32_t half;
  split(0, n, half);
  nodes_.push_back({});
  std::vector<Node> second;
  second.reserve(n / 6 + 1);
  std::thread other([&] { build(half, n - half, second); });
  build(0, half, nodes_);
  other.join();
  const uint32_t offset = static_cast<uint32_t>(nodes_.size());
  for (Node& node : second)
    if (node.count == 0) node.first += offset;
  nodes_.insert(nodes_.end(), second.begin(), second.end());
  nodes_[0] = {merged(nodes_[1].box, nodes_[offset].box), offset, 0};
}

void BoxTree::split(uint32_t first, uint32_t count, uint32_t& half) {
  // At the median centre along the axis the centres spread most on.
  float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (uint32_t k = first; k < first + count; ++k) {
    const FloatBox& b = entries_[k].box;
    for (int a = 0; a < 3; ++a) {
      const float centre = b.lo[a] + b.hi[a];
      lo[a] = std::min(lo[a], centre), hi[a] = std::max(hi[a], centre);
    }
  }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
  half = first + count / 2;
  std::nth_element(entries_.begin() + first, entries_.begin() + half, entries_.begin() + first + count,
                   [axis](const Entry& x, const Entry& y) {
                     return x.box.lo[axis] + x.box.hi[axis] < y.box.lo[axis] + y.box.hi[axis];
                   });
}

uint32_t BoxTree::build(uint32_t first, uint32_t count, std::vector<Node>& nodes) {
  const uint32_t node = static_cast<uint32_t>(nodes.size());
  nodes.push_back({});
  if (count <= kLeafBoxes) {
    FloatBox box = entries_[first].box;
    for (uint32_t k = first + 1; k < first + count; ++k) box = merged(box, entries_[k].box);
    nodes[node] = {box, first, count};
    return node;
  }
  uint32_t half;
  split(first, count, half);
  build(first, half - first, nodes);  // node + 1
  const uint32_t second = build(half, first + count - half, nodes);
  nodes[node] = {merged(nodes[node + 1].box, nodes[second].box), second, 0};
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
