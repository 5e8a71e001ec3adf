#pragma once
// One index per distinct exact point, for the translation units of exact/ only: points that are
// exactly equal get one id, whether they came from an input's doubles or were constructed. Points
// that are doubles (every input point of a double mesh) are kept as their doubles; the exact
// kernel's point is made only for the few that an exact construction or predicate needs.
#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#include "exact/exact_mesh_impl.h"

namespace meshpro::exact {

using PointId = uint32_t;
constexpr PointId kNoPoint = 0xFFFFFFFFu;
using Doubles = std::array<double, 3>;

// Welding key: a point's doubles, or the truncated doubles of an exact point's coordinates. Equal
// points get equal keys; different points rarely do, and are then told apart exactly.
inline Doubles key_of(const Point& p) {
  Doubles d;
  if (!known_doubles(p, d)) {
    const auto& e = CGAL::exact(p);
    d = {CGAL::to_double(e.x()), CGAL::to_double(e.y()), CGAL::to_double(e.z())};
  }
  return {d[0] + 0.0, d[1] + 0.0, d[2] + 0.0};  // + 0.0: -0.0 and 0.0 are one point
}
inline size_t hash_of(const Doubles& key) {
  size_t h = 0;
  for (double d : key) {
    uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    h = (h ^ bits) * 0x9E3779B97F4A7C15ull;
  }
  return h ^ (h >> 29);
}

class PointTable {
 public:
  void reserve(size_t n) {
    keys_.reserve(n);
    is_double_.reserve(n);
    points_.reserve(n);
    made_.reserve(n);
    grow_slots(n);
  }
  size_t size() const { return keys_.size(); }
  // The id of a point given by its doubles.
  PointId index_of(const Doubles& xyz) {
    const Doubles key{xyz[0] + 0.0, xyz[1] + 0.0, xyz[2] + 0.0};
    return find_or_add(key, true, nullptr);
  }
  // The id of any exact point.
  PointId index_of(const Point& p) {
    Doubles d;
    if (known_doubles(p, d)) return index_of(d);
    return find_or_add(key_of(p), false, &p);
  }
  // Whether the point is exactly its doubles (then doubles_of is the point).
  bool is_double(PointId i) const { return is_double_[i]; }
  const Doubles& doubles_of(PointId i) const { return keys_[i]; }
  // The exact point, made from its doubles when first asked for. References stay valid until the
  // next point is added.
  const Point& point(PointId i) const {
    if (!made_[i]) {
      const Doubles& d = keys_[i];
      points_[i] = Point(d[0], d[1], d[2]);
      made_[i] = 1;
    }
    return points_[i];
  }
  CGAL::Bbox_3 box(PointId i) const {
    if (is_double_[i]) {
      const Doubles& d = keys_[i];
      return {d[0], d[1], d[2], d[0], d[1], d[2]};
    }
    return points_[i].bbox();
  }

 private:
  PointId find_or_add(const Doubles& key, bool is_double, const Point* p) {
    if (2 * (keys_.size() + 1) > slots_.size()) grow_slots(2 * (keys_.size() + 1));
    const size_t mask = slots_.size() - 1;
    for (size_t s = hash_of(key) & mask;; s = (s + 1) & mask) {
      const PointId i = slots_[s];
      if (i == kNoPoint) {
        slots_[s] = add(key, is_double, p);
        return slots_[s];
      }
      if (keys_[i] != key) continue;
      // The same key: equal when both are these doubles, otherwise told apart exactly.
      if (is_double && is_double_[i]) return i;
      if (point(i) == (p ? *p : Point(key[0], key[1], key[2]))) return i;
    }
  }
  PointId add(const Doubles& key, bool is_double, const Point* p) {
    keys_.push_back(key);
    is_double_.push_back(is_double);
    points_.push_back(p ? *p : Point());
    made_.push_back(p != nullptr);
    return static_cast<PointId>(keys_.size() - 1);
  }
  // Open addressing with linear probing, at most half full.
  void grow_slots(size_t at_least) {
    size_t n = 16;
    while (n < 2 * at_least) n *= 2;
    if (n <= slots_.size()) return;
    slots_.assign(n, kNoPoint);
    for (PointId i = 0; i < keys_.size(); ++i)
      for (size_t s = hash_of(keys_[i]) & (n - 1);; s = (s + 1) & (n - 1))
        if (slots_[s] == kNoPoint) {
          slots_[s] = i;
          break;
        }
  }
  std::vector<Doubles> keys_;
  std::vector<char> is_double_;
  mutable std::vector<Point> points_;  // every point that is not doubles; the others once asked for
  mutable std::vector<char> made_;
  std::vector<PointId> slots_;
};

}  // namespace meshpro::exact
