#include "approx/surfaces/revolution_sweep.h"

#include <gtest/gtest.h>

#include <cmath>

#include "approx/analysis/mesh_report.h"
#include "approx/common/errors.h"
#include "test_support.h"

namespace meshpro {
namespace {

constexpr double kPi = 3.14159265358979323846;

PointList circle(double r, int n, const Vec3& centre, bool in_xz) {
  PointList c;
  c.closed = true;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    c.points.push_back(in_xz ? centre + Vec3(r * std::cos(a), 0, r * std::sin(a))
                             : centre + Vec3(r * std::cos(a), r * std::sin(a), 0));
  }
  return c;
}

TEST(Revolution, CircleAroundAnOffsetAxisGivesATorusOfVolumeTwoPiSquaredRrSquared) {
  // Profile: a circle of radius 0.5 centred 2 from the axis (the z axis through (1, 1, 0)).
  const double R = 2, r = 0.5;
  const PointList profile = circle(r, 96, {1 + R, 1, 0}, true);
  const Mesh m = revolution_surface(profile, {1, 1, 0}, {0, 0, 3}, 2 * kPi / 256);
  EXPECT_TRUE(testing::is_valid(m));
  EXPECT_TRUE(m.is_closed());
  const MeshReport rep = report_mesh(m);
  EXPECT_EQ(rep.genus, 1);
  EXPECT_NEAR(rep.volume, 2 * kPi * kPi * R * r * r, 0.01 * 2 * kPi * kPi * R * r * r);
}

TEST(Revolution, ProfileEndsOnTheAxisCloseIntoPoles) {
  // A half circle from pole to pole around the z axis: a sphere.
  PointList half;
  for (int i = 0; i <= 32; ++i) {
    const double a = kPi * i / 32;
    half.points.push_back({std::sin(a), 0, std::cos(a)});
  }
  const Mesh m = revolution_surface(half, {0, 0, 0}, {0, 0, 1}, 2 * kPi / 64);
  EXPECT_TRUE(testing::is_valid(m));
  EXPECT_TRUE(m.is_closed());
  EXPECT_EQ(m.num_vertices(), 2u + 31u * 64u);
  EXPECT_NEAR(report_mesh(m).volume, 4.0 / 3.0 * kPi, 0.01 * 4.0 / 3.0 * kPi);
}

TEST(Revolution, RefusesABadAxisOrStep) {
  const PointList p = circle(1, 8, {3, 0, 0}, true);
  EXPECT_THROW(revolution_surface(p, {0, 0, 0}, {0, 0, 0}, 0.1), std::invalid_argument);
  EXPECT_THROW(revolution_surface(p, {0, 0, 0}, {0, 0, 1}, 0), std::invalid_argument);
  EXPECT_THROW(revolution_surface(PointList{{{1, 0, 0}}, false}, {0, 0, 0}, {0, 0, 1}, 0.1), PreconditionError);
}

TEST(Sweep, CircleAlongALineGivesACappedCylinder) {
  const double r = 0.25, length = 3;
  const PointList section = circle(r, 128, {0, 0, 0}, false);
  PointList line;
  for (int i = 0; i <= 10; ++i) line.points.push_back({length * i / 10.0, 0, 0});
  const Mesh m = sweep_surface(section, line);
  EXPECT_TRUE(testing::is_valid(m));
  EXPECT_TRUE(m.is_closed());
  // Every tube vertex is r from the x axis, and the tube spans x in [0, length].
  const BoundingBox box = bounding_box(m);
  EXPECT_NEAR(box.min.x, 0, 1e-12);
  EXPECT_NEAR(box.max.x, length, 1e-12);
  for (const Vec3& p : m.positions()) EXPECT_NEAR(std::hypot(p.y, p.z), r, 1e-12);
  const double polygon_area = 0.5 * 128 * r * r * std::sin(2 * kPi / 128);
  EXPECT_NEAR(report_mesh(m).volume, polygon_area * length, 1e-9);
}

TEST(Sweep, RotationMinimizingFramesDoNotTwistAlongAHelix) {
  // Along a helix, the frame's rotation about the tangent stays small between neighbours.
  const PointList section = circle(0.1, 4, {0, 0, 0}, false);
  PointList helix;
  for (int i = 0; i <= 200; ++i) {
    const double a = 0.05 * i;
    helix.points.push_back({std::cos(a), std::sin(a), 0.2 * a});
  }
  const Mesh m = sweep_surface(section, helix);
  EXPECT_TRUE(m.is_closed());
  EXPECT_TRUE(testing::is_valid(m));
  // Ring i's first corner relative to its centre: consecutive directions turn by less than
  // the tangent does (no spin about the path).
  double worst = 0;
  for (int i = 0; i + 1 <= 200; ++i) {
    const Vec3 a = normalized(m.position(4 * i) - helix.points[i]);
    const Vec3 b = normalized(m.position(4 * (i + 1)) - helix.points[i + 1]);
    worst = std::max(worst, std::acos(std::min(1.0, dot(a, b))));
  }
  EXPECT_LT(worst, 0.06);
}

}  // namespace
}  // namespace meshpro
