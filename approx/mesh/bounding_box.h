#pragma once
// The axis-aligned bounding box of points and meshes; its radius is the unit of every "x radius"
// parameter.
#include <algorithm>

#include "approx/mesh/mesh.h"

namespace meshpro {

struct BoundingBox {
  Vec3 min, max;
  bool empty = true;
  Vec3 center() const { return (min + max) * 0.5; }
  // Half the diagonal: the unit of every "x radius" parameter.
  double radius() const { return empty ? 0.0 : 0.5 * distance(min, max); }
  void add(const Vec3& p) {
    if (empty) {
      min = max = p;
      empty = false;
      return;
    }
    min = {std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z)};
  }
  bool intersects(const BoundingBox& o) const {
    return !empty && !o.empty && min.x <= o.max.x && o.min.x <= max.x && min.y <= o.max.y && o.min.y <= max.y &&
           min.z <= o.max.z && o.min.z <= max.z;
  }
};
inline BoundingBox bounding_box(const Mesh& mesh) {
  BoundingBox box;
  for (const Vec3& p : mesh.positions()) box.add(p);
  return box;
}

}  // namespace meshpro
