#include "approx/surfaces/bezier_bspline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "approx/analysis/components.h"
#include "approx/common/errors.h"
#include "approx/mesh/mesh_append.h"
#include "test_support.h"

namespace meshpro {
namespace {

std::vector<Vec3> grid(int m, int n, const std::function<Vec3(int, int)>& f) {
  std::vector<Vec3> g;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) g.push_back(f(i, j));
  return g;
}

TEST(Bezier, HasFourMByFourNVerticesAndInterpolatesTheCorners) {
  const auto control = grid(4, 5, [](int i, int j) { return Vec3(i, j, std::sin(i + 2.0 * j)); });
  const Mesh m = bezier_surface(control, 4, 5);
  EXPECT_TRUE(testing::is_valid(m));
  EXPECT_EQ(m.num_vertices(), 16u * 20u);
  EXPECT_EQ(m.num_faces(), 2u * 15u * 19u);
  EXPECT_LT(distance(m.position(0), control[0]), 1e-15);
  EXPECT_LT(distance(m.position(19), control[4]), 1e-15);
  EXPECT_LT(distance(m.position(15 * 20), control[15]), 1e-15);
  EXPECT_LT(distance(m.position(16 * 20 - 1), control[19]), 1e-15);
}

TEST(Bezier, APlanarGridGivesAPlanarSurface) {
  // Points on the plane x + 2y - z = 3, irregularly spaced.
  const auto control = grid(4, 4, [](int i, int j) {
    const double x = i + 0.3 * j * j, y = j - 0.2 * i;
    return Vec3(x, y, x + 2 * y - 3);
  });
  const Mesh m = bezier_surface(control, 4, 4);
  for (const Vec3& p : m.positions()) EXPECT_NEAR(p.x + 2 * p.y - p.z, 3.0, 1e-12);
}

TEST(Bezier, RefusesAGridOfTheWrongSize) {
  const auto control = grid(3, 3, [](int i, int j) { return Vec3(i, j, 0); });
  EXPECT_THROW(bezier_surface(control, 4, 4), PreconditionError);
  EXPECT_THROW(bezier_surface(control, 1, 9), PreconditionError);
}

TEST(BSpline, EvenlySpacedCollinearRowsReproduceALinearSurface) {
  // Control points of a linear function on an even grid: the B-spline is that same plane, and
  // its samples are evenly spread over the inner grid region.
  const auto control = grid(5, 6, [](int i, int j) { return Vec3(i, j, 2.0 * i - 0.5 * j + 1); });
  const Mesh m = bspline_surface(control, 5, 6);
  EXPECT_EQ(m.num_vertices(), 20u * 24u);
  for (const Vec3& p : m.positions()) EXPECT_NEAR(p.z, 2 * p.x - 0.5 * p.y + 1, 1e-12);
  // The valid domain of a uniform cubic B-spline spans from the second to the second-last row.
  EXPECT_NEAR(m.position(0).x, 1.0, 1e-12);
  EXPECT_NEAR(m.position(0).y, 1.0, 1e-12);
  EXPECT_NEAR(m.position(20 * 24 - 1).x, 3.0, 1e-12);
  EXPECT_NEAR(m.position(20 * 24 - 1).y, 4.0, 1e-12);
}

TEST(BSpline, NeedsAtLeastFourByFour) {
  const auto control = grid(3, 4, [](int i, int j) { return Vec3(i, j, 0); });
  EXPECT_THROW(bspline_surface(control, 3, 4), PreconditionError);
}

TEST(Append, AddsASurfaceToTheWorkingMesh) {
  Mesh m;
  append_mesh(m, bezier_surface(grid(2, 2, [](int i, int j) { return Vec3(i, j, 0); }), 2, 2));
  EXPECT_EQ(m.num_vertices(), 64u);
  append_mesh(m, bezier_surface(grid(2, 2, [](int i, int j) { return Vec3(i, j, 5); }), 2, 2));
  EXPECT_EQ(m.num_vertices(), 128u);
  EXPECT_EQ(count_components(m), 2u);
}

}  // namespace
}  // namespace meshpro
