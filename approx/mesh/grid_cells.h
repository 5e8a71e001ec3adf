#pragma once
// Uniform grid cells for spatial hashing (vertex clustering, crack stitching).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "approx/mesh/vec3.h"

namespace meshpro {

using GridCell = std::array<int64_t, 3>;

struct GridCellHash {
  size_t operator()(const GridCell& c) const {
    // Unsigned arithmetic: cells far from the origin would overflow a signed product.
    const auto u = [](int64_t x) { return static_cast<uint64_t>(x); };
    return static_cast<size_t>(u(c[0]) * 73856093u ^ u(c[1]) * 19349663u ^ u(c[2]) * 83492791u);
  }
};

// The cell of offset q (a point minus the grid's origin) for cell sizes `spacing`.
inline GridCell grid_cell(const Vec3& q, const Vec3& spacing) {
  GridCell cell;
  for (int i = 0; i < 3; ++i) {
    const double c = std::floor(q[i] / spacing[i]);
    // Cells beyond int64 would only arise from absurd spacings; clamp so hashing stays defined.
    cell[i] = static_cast<int64_t>(std::max(-9e18, std::min(9e18, c)));
  }
  return cell;
}

}  // namespace meshpro
