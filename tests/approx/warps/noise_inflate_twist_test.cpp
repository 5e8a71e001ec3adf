#include "approx/warps/noise_inflate_twist.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "approx/analysis/normals_curvature.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "test_support.h"

namespace meshpro {
namespace {

TEST(Noise, DisplacementsAreWithinFactorTimesAverageEdgeLength) {
  const Mesh original = geodesic_sphere(8);
  Mesh m = original;
  std::mt19937_64 rng(1);
  add_noise(m, 0.3, rng);
  const std::vector<double> lengths = vertex_average_edge_lengths(original);
  double largest = 0;
  for (Index v = 0; v < m.num_vertices(); ++v) {
    const double d = distance(m.position(v), original.position(v));
    EXPECT_LE(d, 0.3 * lengths[v] * (1 + 1e-12));
    largest = std::max(largest, d / (0.3 * lengths[v]));
  }
  EXPECT_GT(largest, 0.9);  // lengths really spread over [0, bound]
  EXPECT_EQ(m.num_faces(), original.num_faces());
}

TEST(Noise, DirectionsAreUniformOnTheSphere) {
  Mesh m = geodesic_sphere(24);
  const Mesh original = m;
  std::mt19937_64 rng(2);
  add_noise(m, 1.0, rng);
  Vec3 mean;
  for (Index v = 0; v < m.num_vertices(); ++v) mean += normalized(m.position(v) - original.position(v));
  mean = mean / static_cast<double>(m.num_vertices());
  EXPECT_LT(norm(mean), 0.05);  // ~1/sqrt(n) for uniform directions
}

TEST(Noise, IsRepeatableUnderTheSameSeedAndDiffersUnderAnother) {
  Mesh a = geodesic_sphere(6), b = a, c = a;
  std::mt19937_64 r1(42), r2(42), r3(43);
  add_noise(a, 0.5, r1);
  add_noise(b, 0.5, r2);
  add_noise(c, 0.5, r3);
  EXPECT_EQ(a.positions(), b.positions());
  EXPECT_NE(a.positions(), c.positions());
}

TEST(Noise, RefusesANegativeFactor) {
  Mesh m = geodesic_sphere(2);
  std::mt19937_64 rng(1);
  EXPECT_THROW(add_noise(m, -1, rng), std::invalid_argument);
}

TEST(Inflate, MovesAlongTheNormalByFactorTimesEdgeLength) {
  Mesh m = geodesic_sphere(16, 1.0);
  const double edge = vertex_average_edge_lengths(m)[0];
  const double r0 = norm(m.position(0));
  inflate(m, 0.5);
  EXPECT_NEAR(norm(m.position(0)), r0 + 0.5 * edge, 1e-3 * edge);
}

TEST(Inflate, InflateThenDeflateReturnsNearTheOriginal) {
  const Mesh original = geodesic_sphere(16);
  Mesh m = original;
  inflate(m, 0.2);
  inflate(m, -0.2);
  const double edge = vertex_average_edge_lengths(original)[0];
  for (Index v = 0; v < m.num_vertices(); ++v) EXPECT_LT(distance(m.position(v), original.position(v)), 0.01 * edge);
}

TEST(Twist, BottomStaysTopTurnsAQuarter) {
  Mesh m = box_grid(4, {2, 2, 2});
  const Mesh original = m;
  twist(m);
  for (Index v = 0; v < m.num_vertices(); ++v) {
    const Vec3 a = original.position(v) - Vec3(1, 1, 1), b = m.position(v) - Vec3(1, 1, 1);
    EXPECT_DOUBLE_EQ(b.y, a.y);
    EXPECT_NEAR(std::hypot(b.x, b.z), std::hypot(a.x, a.z), 1e-12);  // a rotation about y
    if (a.y == -1) {
      EXPECT_NEAR(distance(a, b), 0, 1e-12);
    }
    if (a.y == 1) {
      EXPECT_NEAR(b.x, a.z, 1e-12);
      EXPECT_NEAR(b.z, -a.x, 1e-12);
    }
  }
  EXPECT_TRUE(m.is_closed());
}

}  // namespace
}  // namespace meshpro
