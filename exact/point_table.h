#pragma once
// One index per distinct exact point, for the translation units of exact/ only: points that are
// exactly equal get one id, whether they came from an input's doubles or were constructed. Points
// that are doubles (every input point of a double mesh) are kept as their doubles, read where the
// operand holds them; the exact kernel's point is made only for the few that an exact construction
// or predicate needs.
#include <array>
#include <cstdint>
#include <cstring>
#include <deque>
#include <unordered_map>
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
// Every bit of the doubles reaches the low bits the table's mask keeps (splitmix64's finalizer):
// points on a coarse grid have doubles whose low mantissa bits are all zero, and a multiplication
// alone leaves those zero, so they all fell in a few slots (10,000 grid cubes: 30% of a union's time
// in probing).
inline uint64_t mixed_bits(uint64_t x) {
  x ^= x >> 30;
  x *= 0xBF58476D1CE4E5B9ull;
  x ^= x >> 27;
  x *= 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
inline size_t hash_of(const Doubles& key) {
  uint64_t h = 0x9E3779B97F4A7C15ull;
  for (double d : key) {
    d += 0.0;  // -0.0 and 0.0 are one point
    uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    h = mixed_bits(h ^ bits);
  }
  return static_cast<size_t>(h);
}

class PointTable {
 public:
  PointTable() = default;
  PointTable(PointTable&&) = default;  // a deque's elements stay where they are when it moves
  PointTable& operator=(PointTable&&) = default;
  PointTable(const PointTable&) = delete;  // a copy's keys would point into this table
  PointTable& operator=(const PointTable&) = delete;
  void reserve(size_t n) {
    keys_.reserve(n);
    is_double_.reserve(n);
    grow_slots(n);
  }
  size_t size() const { return keys_.size(); }
  // The id of a point given by doubles that stay where they are as long as the table (an
  // operand's vertex position): the table keeps where they are rather than a copy.
  PointId index_of_lasting(const Vec3& position) {
    return find_or_add({position.x, position.y, position.z}, true, nullptr, &position);
  }
  // The id of a point given by its doubles.
  PointId index_of(const Doubles& xyz) { return find_or_add(xyz, true, nullptr, nullptr); }
  // The id of any exact point.
  PointId index_of(const Point& p) {
    Doubles d;
    if (known_doubles(p, d)) return index_of(d);
    return find_or_add(key_of(p), false, &p, nullptr);
  }
  // Frees the index that finds a point's id, once every point is added: index_of rebuilds it.
  void release_index() { std::vector<PointId>().swap(slots_); }
  // Whether the point is exactly its doubles (then doubles_of is the point).
  bool is_double(PointId i) const { return is_double_[i]; }
  Doubles doubles_of(PointId i) const {
    const Vec3& d = *keys_[i];
    return {d.x, d.y, d.z};
  }
  // The exact point, made from its doubles when first asked for. References stay valid as long
  // as the table.
  const Point& point(PointId i) const {
    if (const auto it = exact_.find(i); it != exact_.end()) return it->second;
    const Vec3& d = *keys_[i];
    return exact_.emplace(i, Point(d.x, d.y, d.z)).first->second;
  }
  CGAL::Bbox_3 box(PointId i) const {
    if (is_double_[i]) {
      const Vec3& d = *keys_[i];
      return {d.x, d.y, d.z, d.x, d.y, d.z};
    }
    return exact_.at(i).bbox();
  }

 private:
  // `lasting`: where the key's doubles stay, if they do.
  PointId find_or_add(const Doubles& key, bool is_double, const Point* p, const Vec3* lasting) {
    // Growing doubles the slots; an index rebuilt after release_index is sized as reserve sizes it,
    // with room for an eighth more points.
    if (2 * (keys_.size() + 1) > slots_.size())
      grow_slots(slots_.empty() ? keys_.size() + keys_.size() / 8 + 1 : 2 * (keys_.size() + 1));
    const size_t mask = slots_.size() - 1;
    for (size_t s = hash_of(key) & mask;; s = (s + 1) & mask) {
      const PointId i = slots_[s];
      if (i == kNoPoint) {
        slots_[s] = add(key, is_double, p, lasting);
        return slots_[s];
      }
      const Vec3& k = *keys_[i];
      if (k.x != key[0] || k.y != key[1] || k.z != key[2]) continue;
      // The same key: equal when both are these doubles, otherwise told apart exactly.
      if (is_double && is_double_[i]) return i;
      if (point(i) == (p ? *p : Point(key[0], key[1], key[2]))) return i;
    }
  }
  PointId add(const Doubles& key, bool is_double, const Point* p, const Vec3* lasting) {
    if (!lasting) lasting = &kept_keys_.emplace_back(Vec3{key[0], key[1], key[2]});
    keys_.push_back(lasting);
    is_double_.push_back(is_double);
    const PointId i = static_cast<PointId>(keys_.size() - 1);
    if (p) exact_.emplace(i, *p);
    return i;
  }
  // Open addressing with linear probing, at most half full.
  void grow_slots(size_t at_least) {
    size_t n = 16;
    while (n < 2 * at_least) n *= 2;
    if (n <= slots_.size()) return;
    slots_.assign(n, kNoPoint);
    for (PointId i = 0; i < keys_.size(); ++i)
      for (size_t s = hash_of(doubles_of(i)) & (n - 1);; s = (s + 1) & (n - 1))
        if (slots_[s] == kNoPoint) {
          slots_[s] = i;
          break;
        }
  }
  // Each point's doubles, where they are: in an operand, or kept here (a deque, whose elements
  // stay where they are as it grows): 8 bytes a point of an operand rather than 24.
  std::vector<const Vec3*> keys_;
  std::deque<Vec3> kept_keys_;
  std::vector<char> is_double_;
  // Every point that is not doubles, and the others once asked for: few of a large input's points
  // are ever needed exactly.
  mutable std::unordered_map<PointId, Point> exact_;
  std::vector<PointId> slots_;
};

}  // namespace meshpro::exact
