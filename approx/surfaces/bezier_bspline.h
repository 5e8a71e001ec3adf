#pragma once
// Parametric surfaces from a control grid: -bezier and -bspline. The surface is added to the
// working mesh (the original's scripts start from an empty mesh).
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro {

// The tensor-product Bezier surface of degree (m - 1, n - 1) of an m x n control grid given in
// row order (m rows of n points), sampled at 4m x 4n parameter values spaced evenly over
// [0, 1]^2 including the ends and triangulated (two triangles per grid cell). The patch's corners
// are its corner control points. Throws PreconditionError when the grid does not have m x n points
// or m or n is below 2.
Mesh bezier_surface(const std::vector<Vec3>& control, int m, int n);

// The uniform cubic B-spline surface of the same grid over its whole valid parameter domain,
// sampled and triangulated alike. Needs m, n >= 4.
Mesh bspline_surface(const std::vector<Vec3>& control, int m, int n);

}  // namespace meshpro
