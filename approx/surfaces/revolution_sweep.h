#pragma once
// Procedural surfaces: -revolution and -sweep. Profiles, cross-sections and centerlines are
// ordered lists of points (a file's vertices; its faces only say whether the list is closed).
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro {

struct PointList {
  std::vector<Vec3> points;
  bool closed = false;  // the last point connects back to the first
};

// The surface swept by the profile turning about the axis through `point` along `direction`, in
// equal steps as close to `angle_step` radians as divide a full turn (at least 3). Profile points
// on the axis become single poles. Closed results are oriented outward. Throws std::invalid_argument for a
// zero direction or a non-positive step, PreconditionError for a profile of fewer than 2 points.
Mesh revolution_surface(const PointList& profile, const Vec3& point, const Vec3& direction, double angle_step);

// The cross-section polygon (in its own x, y coordinates, z along the path) moved along the
// centerline with rotation-minimizing frames (double reflection, Wang et al. 2008), so it does not
// twist. An open centerline gets both ends capped with the cross-section, making a closed solid;
// closed results are oriented outward. Throws PreconditionError for a cross-section of fewer than
// 3 points or a centerline of fewer than 2 distinct points.
Mesh sweep_surface(const PointList& cross_section, const PointList& centerline);

}  // namespace meshpro
