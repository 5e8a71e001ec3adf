#pragma once
// The generalized winding number of a mesh at query points (Jacobson et al. 2013), evaluated
// fast by Barill et al.'s 2018 hierarchy: a bounding-volume tree whose far clusters are replaced by
// their first-order (dipole) expansion. About 1 inside and 0 outside a closed outward surface;
// across a hole it falls smoothly from 1 to 0, about 0.5 on the hole's spanning disk, which is what
// makes it the inside test for meshes with holes, cracks and several overlapping shells.
#include <array>
#include <cstdint>
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro {

class WindingNumber {
 public:
  // Polygons are fanned from their first corner. The mesh is not referenced afterwards.
  explicit WindingNumber(const Mesh& mesh);
  double operator()(const Vec3& q) const;  // thread-safe

 private:
  struct Node {
    Vec3 center;                    // area-weighted centroid of the node's triangles
    Vec3 area_vector;               // sum of their area-weighted normals
    double radius = 0;              // of the ball around center holding all their corners
    uint32_t first = 0, count = 0;  // triangles [first, first + count) when a leaf
    uint32_t left = 0, right = 0;   // children when count == 0
  };
  uint32_t build(uint32_t first, uint32_t count);

  std::vector<std::array<Vec3, 3>> triangles_;
  std::vector<Node> nodes_;
};

}  // namespace meshpro
