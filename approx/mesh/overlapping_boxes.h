#pragma once
// Every pair of overlapping boxes among many small ones (a mesh's faces), found through a tree of
// boxes, on two threads when there are many. The boxes are doubles rounded to floats, and kept in
// 12 bytes within their leaf's box, rounded outward: a pair of double boxes that overlap (or touch)
// always overlaps so, and the caller's exact tests drop the few extra pairs the rounding adds.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <type_traits>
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

// At most this many boxes in a leaf of the tree: the pairs in and between leaves are tested one by
// one, which is cheaper than more levels of nodes for a few boxes.
constexpr uint32_t kLeafBoxes = 8;

// A box as doubles, for the tests between the boxes of two leaves.
struct DoubleBox {
  std::array<double, 3> lo, hi;
};
inline bool overlap(const DoubleBox& a, const DoubleBox& b) {
  return a.lo[0] <= b.hi[0] && b.lo[0] <= a.hi[0] && a.lo[1] <= b.hi[1] && b.lo[1] <= a.hi[1] && a.lo[2] <= b.hi[2] &&
         b.lo[2] <= a.hi[2];
}

// A box within its leaf's box, 16 bits a coordinate: steps of 1/65535 of the leaf's extent,
// rounded outward by one more step, so that it holds the box it stands for.
struct LeafBox {
  std::array<uint16_t, 3> lo, hi;
};

// A bounding volume hierarchy over boxes (a linear one: the boxes sorted by the Morton codes of
// their centres, split where the codes' highest differing bit turns on): each node's box holds its
// children's, each leaf a few boxes, stored in the order of the leaves. It holds 16 bytes a box
// (its place in its leaf and its index) and about 11 for the nodes (a node for every three
// boxes), where float boxes would take 28 and 11; box_of is called three times a box rather than
// the boxes kept while they are sorted. The search takes about a fifth longer for it.
class BoxTree {
 public:
  struct Node {
    FloatBox box;
    uint32_t first;  // leaf: its first box; inner node: its second child (the first is the next node)
    uint32_t count;  // leaf: how many boxes; inner node: 0
  };

  // The tree of boxes box_of(0) ... box_of(n - 1).
  template <class BoxOf>
  BoxTree(size_t n, BoxOf box_of) {
    if (n == 0) return;
    CentreBounds bounds;
    for (size_t i = 0; i < n; ++i) bounds.add(box_of(i));
    std::vector<uint64_t> keys(n);
    for (size_t i = 0; i < n; ++i) keys[i] = uint64_t(bounds.morton_code(box_of(i))) << 32 | i;
    build_nodes(keys);
    boxes_.resize(n);
    for (Node& node : nodes_) {
      if (node.count == 0) continue;
      FloatBox leaf[kLeafBoxes];
      for (uint32_t k = 0; k < node.count; ++k) leaf[k] = box_of(ids_[node.first + k]);
      node.box = leaf[0];
      for (uint32_t k = 1; k < node.count; ++k) node.box = merged(node.box, leaf[k]);
      set_leaf_boxes(node, leaf);
    }
    set_inner_boxes();
  }

  const std::vector<Node>& nodes() const { return nodes_; }
  uint32_t id(size_t k) const { return ids_[k]; }  // the index given to the constructor, of box k in leaf order
  // The boxes of a leaf as doubles, each holding the box given for it; returns how many.
  uint32_t leaf_boxes(const Node& leaf, DoubleBox* out) const {
    for (int a = 0; a < 3; ++a) {
      const double lo = leaf.box.lo[a], hi = leaf.box.hi[a], step = (hi - lo) / 65535.0;
      auto at = [&](uint16_t q) { return q == 0 ? lo : q == 65535 ? hi : lo + q * step; };
      for (uint32_t k = 0; k < leaf.count; ++k) {
        const LeafBox& box = boxes_[leaf.first + k];
        out[k].lo[a] = at(box.lo[a]);
        out[k].hi[a] = at(box.hi[a]);
      }
    }
    return leaf.count;
  }

 private:
  // The box of the boxes' centres, for their Morton codes.
  struct CentreBounds {
    std::array<double, 3> lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    void add(const FloatBox& box);
    uint32_t morton_code(const FloatBox& box) const;  // 30 bits: a grid of 1024 cells a side
  };
  static FloatBox merged(const FloatBox& a, const FloatBox& b) {
    FloatBox m;
    for (int k = 0; k < 3; ++k) m.lo[k] = std::min(a.lo[k], b.lo[k]), m.hi[k] = std::max(a.hi[k], b.hi[k]);
    return m;
  }
  // The leaf's boxes (given in its order) within its box.
  void set_leaf_boxes(const Node& leaf, const FloatBox* boxes);
  // Sorts the keys (Morton code << 32 | id), sets the ids in that order and the nodes without
  // their boxes, and frees the keys.
  void build_nodes(std::vector<uint64_t>& keys);
  void set_inner_boxes();
  std::vector<LeafBox> boxes_;
  std::vector<uint32_t> ids_;
  std::vector<Node> nodes_;
};

namespace overlapping_boxes_detail {

// One unit of the search: the pairs within a node (b == a) or between two nodes.
struct Task {
  uint32_t a, b;
};

// The boxes of the leaves a thread met last, decoded: the search meets a leaf many times among
// nearby nodes, and decoding costs about what testing its pairs does.
class DecodedLeaves {
 public:
  const DoubleBox* of(const BoxTree& tree, uint32_t node) {
    Slot& slot = slots_[node % kSlots];
    if (slot.node != node) {
      tree.leaf_boxes(tree.nodes()[node], slot.boxes);
      slot.node = node;
    }
    return slot.boxes;
  }
  static bool share_a_slot(uint32_t a, uint32_t b) { return a % kSlots == b % kSlots; }

 private:
  static constexpr uint32_t kSlots = 64;
  struct Slot {
    uint32_t node = 0xFFFFFFFFu;
    DoubleBox boxes[kLeafBoxes];
  };
  std::array<Slot, kSlots> slots_;
};

// One thread's search, calling visit(i, j) for each pair it finds.
template <class Visit>
class Search {
 public:
  Search(const BoxTree& tree, Visit& visit) : tree_(tree), nodes_(tree.nodes()), visit_(visit) {}

  void run(const Task& task) {
    if (task.a == task.b) return within(task.a);
    between(task.a, task.b);
  }

  void within(uint32_t a) {
    const BoxTree::Node& node = nodes_[a];
    if (node.count > 0) {
      const DoubleBox* boxes = decoded_.of(tree_, a);
      for (uint32_t i = 0; i < node.count; ++i)
        for (uint32_t j = i + 1; j < node.count; ++j)
          if (overlap(boxes[i], boxes[j])) visit_(tree_.id(node.first + i), tree_.id(node.first + j));
      return;
    }
    within(a + 1);
    within(node.first);
    between(a + 1, node.first);
  }

  void between(uint32_t a, uint32_t b) {
    if (!overlap(nodes_[a].box, nodes_[b].box)) return;
    const bool a_leaf = nodes_[a].count > 0, b_leaf = nodes_[b].count > 0;
    if (a_leaf && b_leaf) return leaves(a, b);
    if (a_leaf) {  // descend the inner one
      between(a, b + 1);
      return between(a, nodes_[b].first);
    }
    between(a + 1, b);
    between(nodes_[a].first, b);
  }

 private:
  void leaves(uint32_t a, uint32_t b) {
    const DoubleBox* in_a = decoded_.of(tree_, a);
    DoubleBox own[kLeafBoxes];  // when b would take a's slot
    const DoubleBox* in_b =
        DecodedLeaves::share_a_slot(a, b) ? (tree_.leaf_boxes(nodes_[b], own), own) : decoded_.of(tree_, b);
    const BoxTree::Node &na = nodes_[a], &nb = nodes_[b];
    for (uint32_t i = 0; i < na.count; ++i)
      for (uint32_t j = 0; j < nb.count; ++j)
        if (overlap(in_a[i], in_b[j])) visit_(tree_.id(na.first + i), tree_.id(nb.first + j));
  }

  const BoxTree& tree_;
  const std::vector<BoxTree::Node>& nodes_;
  Visit& visit_;
  DecodedLeaves decoded_;
};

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
    overlapping_boxes_detail::Search<decltype(visit)>(tree, visit).within(0);
    return;
  }
  // Many small tasks taken in turn, so that neither thread waits long for the other.
  const std::vector<overlapping_boxes_detail::Task> tasks = overlapping_boxes_detail::tasks(tree, 6);
  std::atomic<size_t> next{0};
  auto work = [&](auto& visit) {
    overlapping_boxes_detail::Search<std::remove_reference_t<decltype(visit)>> search(tree, visit);
    for (size_t k; (k = next.fetch_add(1)) < tasks.size();) search.run(tasks[k]);
  };
  auto first = make_visitor();
  auto second = make_visitor();
  std::thread other([&] { work(second); });
  work(first);
  other.join();
}

}  // namespace meshpro
