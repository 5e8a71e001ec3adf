#pragma once
// Every pair of overlapping boxes among many small ones (a mesh's faces), found through a tree of
// boxes, on two threads when there are many. The boxes are doubles rounded to floats, so that the
// search holds 24 bytes a box and no copy of them: a pair of double boxes that overlap (or touch)
// always overlaps as floats, and the caller's exact tests drop the few extra pairs the rounding adds.
#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

#include "approx/mesh/vec3.h"

namespace meshpro {

struct FloatBox {
  std::array<float, 3> lo, hi;
};

// The double box [lo, hi], taken relative to `origin` (any point near the boxes: float precision
// is relative to the distance from it), rounded to floats. Every box of one search must use the
// same origin: then rounding keeps every order between the boxes' coordinates.
FloatBox float_box(const Vec3& lo, const Vec3& hi, const Vec3& origin);

inline bool overlap(const FloatBox& a, const FloatBox& b) {
  return a.lo[0] <= b.hi[0] && b.lo[0] <= a.hi[0] && a.lo[1] <= b.hi[1] && b.lo[1] <= a.hi[1] && a.lo[2] <= b.hi[2] &&
         b.lo[2] <= a.hi[2];
}

// From this many boxes the search runs on two threads (below it, starting a thread costs more
// than it saves).
constexpr size_t kTwoThreadBoxes = 50000;

// A bounding volume hierarchy over boxes (a linear one: the boxes sorted by the Morton codes of
// their centres, split where the codes' highest differing bit turns on): each node's box holds its
// children's, each leaf a few boxes, stored in the order of the leaves.
class BoxTree {
 public:
  // The tree of boxes box_of(0) ... box_of(n - 1).
  template <class BoxOf>
  BoxTree(size_t n, BoxOf box_of) {
    boxes_.reserve(n);
    for (size_t i = 0; i < n; ++i) boxes_.push_back(box_of(i));
    build_tree();
  }

  struct Node {
    FloatBox box;
    uint32_t first;  // leaf: its first box; inner node: its second child (the first is the next node)
    uint32_t count;  // leaf: how many boxes; inner node: 0
  };
  const std::vector<Node>& nodes() const { return nodes_; }
  const FloatBox& box(size_t k) const { return boxes_[k]; }  // in leaf order
  uint32_t id(size_t k) const { return ids_[k]; }            // the index given to the constructor

 private:
  void build_tree();
  uint32_t build(uint32_t first, uint32_t count);
  std::vector<FloatBox> boxes_;
  std::vector<uint32_t> ids_;
  std::vector<Node> nodes_;
  std::vector<uint64_t> keys_;  // while building: Morton code << 32 | id, ascending
};

namespace overlapping_boxes_detail {

// One unit of the search: the pairs within a node (b == a) or between two nodes.
struct Task {
  uint32_t a, b;
};

template <class Visit>
void visit_leaves(const BoxTree& tree, const BoxTree::Node& a, const BoxTree::Node& b, Visit& visit) {
  for (uint32_t i = a.first; i < a.first + a.count; ++i)
    for (uint32_t j = b.first; j < b.first + b.count; ++j)
      if (overlap(tree.box(i), tree.box(j))) visit(tree.id(i), tree.id(j));
}

template <class Visit>
void between(const BoxTree& tree, uint32_t a, uint32_t b, Visit& visit) {
  const auto& nodes = tree.nodes();
  if (!overlap(nodes[a].box, nodes[b].box)) return;
  const bool a_leaf = nodes[a].count > 0, b_leaf = nodes[b].count > 0;
  if (a_leaf && b_leaf) return visit_leaves(tree, nodes[a], nodes[b], visit);
  if (a_leaf) {  // descend the inner one
    between(tree, a, b + 1, visit);
    return between(tree, a, nodes[b].first, visit);
  }
  between(tree, a + 1, b, visit);
  between(tree, nodes[a].first, b, visit);
}

template <class Visit>
void within(const BoxTree& tree, uint32_t a, Visit& visit) {
  const BoxTree::Node& node = tree.nodes()[a];
  if (node.count > 0) {
    for (uint32_t i = node.first; i < node.first + node.count; ++i)
      for (uint32_t j = i + 1; j < node.first + node.count; ++j)
        if (overlap(tree.box(i), tree.box(j))) visit(tree.id(i), tree.id(j));
    return;
  }
  within(tree, a + 1, visit);
  within(tree, node.first, visit);
  between(tree, a + 1, node.first, visit);
}

template <class Visit>
void run(const BoxTree& tree, const Task& task, Visit& visit) {
  if (task.a == task.b) return within(tree, task.a, visit);
  between(tree, task.a, task.b, visit);
}

// The search split into tasks: the pairs within each node `depth` levels down, and between the
// two children of each node above them.
std::vector<Task> tasks(const BoxTree& tree, int depth);

}  // namespace overlapping_boxes_detail

// Calls visit(i, j) once for each pair i != j (in either order) whose boxes box_of(i), box_of(j)
// overlap or touch, among the first n. `make_visitor()` makes one visitor per thread, so that each
// collects into its own storage; which pairs a thread meets, and in what order, varies from run to
// run.
template <class BoxOf, class MakeVisitor>
void for_each_overlapping_box_pair(size_t n, BoxOf box_of, MakeVisitor make_visitor) {
  if (n < 2) return;
  const bool two_threads = n >= kTwoThreadBoxes && std::thread::hardware_concurrency() >= 2;
  const BoxTree tree(n, box_of);
  if (!two_threads) {
    auto visit = make_visitor();
    overlapping_boxes_detail::within(tree, 0, visit);
    return;
  }
  // Many small tasks taken in turn, so that neither thread waits long for the other.
  const std::vector<overlapping_boxes_detail::Task> tasks = overlapping_boxes_detail::tasks(tree, 6);
  std::atomic<size_t> next{0};
  auto work = [&](auto& visit) {
    for (size_t k; (k = next.fetch_add(1)) < tasks.size();) overlapping_boxes_detail::run(tree, tasks[k], visit);
  };
  auto first = make_visitor();
  auto second = make_visitor();
  std::thread other([&] { work(second); });
  work(first);
  other.join();
}

}  // namespace meshpro
