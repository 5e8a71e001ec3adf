#pragma once
// Union-find over 0..n-1 with path halving; the smaller index represents each set, so a merged
// element keeps the earliest one's data.
#include <algorithm>
#include <numeric>
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro {

struct DisjointSets {
  std::vector<Index> parent;
  explicit DisjointSets(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), Index{0}); }
  Index find(Index v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  }
  void unite(Index a, Index b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace meshpro
