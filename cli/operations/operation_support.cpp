#include "cli/operations/operation_support.h"

#include <cmath>

#include "approx/common/errors.h"
#include "approx/mesh/bounding_box.h"
#include "exact/self_intersections.h"

namespace meshpro::cli {

Vec3 vec(const Arguments& a, size_t first) { return {a[first].number, a[first + 1].number, a[first + 2].number}; }

double times_radius(const Context& c, double value, const std::string& op) {
  const double radius = bounding_box(c.mesh).radius();
  if (!(radius > 0) || !std::isfinite(radius))
    throw PreconditionError("-" + op + ": the working mesh has no extent (radius " + std::to_string(radius) +
                            "), and this operation's lengths are given in units of it");
  return value * radius;
}

void run_voxel(Context& c, const std::string& op, double voxel_size_factor,
               const std::function<Mesh(const voxel::VoxelSettings&, voxel::VoxelReport*)>& operation) {
  settle_exact_mesh(c);
  voxel::VoxelSettings s;
  s.voxel_size = times_radius(c, voxel_size_factor, op);
  s.adaptivity = c.voxel_adaptivity;
  s.triangulate = c.voxel_triangles;
  s.operation = "-" + op;
  s.check = exact::zero_area_or_crossing_defect;
  voxel::VoxelReport r;
  c.mesh = operation(s, &r);
  log_line(c, op, "voxel " + std::to_string(s.voxel_size) + ": " + r.summary());
}

std::string turned_shells_text(size_t shells) {
  return shells == 1 ? "1 shell faced inwards and was turned outwards to bound its volume"
                     : std::to_string(shells) + " shells faced inwards and were turned outwards to bound their volume";
}

}  // namespace meshpro::cli
