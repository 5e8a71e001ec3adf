#pragma once
// One index per distinct exact point, for the translation units of exact/ only: points that are
// exactly equal get one id, whether they came from an input's doubles or were constructed.
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

#include "exact/exact_mesh_impl.h"

namespace meshpro::exact {

using PointId = uint32_t;
constexpr PointId kNoPoint = 0xFFFFFFFFu;

// Welding key: the nearest-or-truncated double of each exact coordinate. Equal points get equal
// keys; different points rarely do, and are then told apart exactly.
struct PointKey {
  double xyz[3];
  bool operator==(const PointKey& o) const { return xyz[0] == o.xyz[0] && xyz[1] == o.xyz[1] && xyz[2] == o.xyz[2]; }
};
struct PointKeyHash {
  size_t operator()(const PointKey& k) const {
    size_t h = 0;
    for (double d : k.xyz) {
      uint64_t bits;
      std::memcpy(&bits, &d, sizeof bits);
      h = (h ^ bits) * 0x9E3779B97F4A7C15ull;
    }
    return h ^ (h >> 29);
  }
};

inline PointKey key_of(const Point& p) {
  std::array<double, 3> d;
  if (!known_doubles(p, d)) {
    const auto& e = CGAL::exact(p);
    d = {CGAL::to_double(e.x()), CGAL::to_double(e.y()), CGAL::to_double(e.z())};
  }
  return {{d[0] + 0.0, d[1] + 0.0, d[2] + 0.0}};  // + 0.0: -0.0 and 0.0 are one point
}

// Every point of the arrangement once: input points welded where exactly equal, constructed points
// merged with any equal point, input or constructed.
class PointTable {
 public:
  void reserve(size_t n) {
    points.reserve(n);
    boxes.reserve(n);
    next_.reserve(n);
    first_.reserve(n);
  }
  PointId index_of(const Point& p) {
    const auto [it, inserted] = first_.emplace(key_of(p), static_cast<PointId>(points.size()));
    if (inserted) return add(p);
    for (PointId i = it->second;; i = next_[i]) {
      if (points[i] == p) return i;
      if (next_[i] == kNoPoint) return next_[i] = add(p);
    }
  }
  std::vector<Point> points;
  std::vector<CGAL::Bbox_3> boxes;  // enclose the exact points

 private:
  PointId add(const Point& p) {
    points.push_back(p);
    boxes.push_back(p.bbox());
    next_.push_back(kNoPoint);
    return static_cast<PointId>(points.size() - 1);
  }
  std::unordered_map<PointKey, PointId, PointKeyHash> first_;
  std::vector<PointId> next_;  // the next point with the same key
};

}  // namespace meshpro::exact
