#include "approx/analysis/winding_number.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "approx/surfaces/primitive_shapes.h"
#include "test_shapes.h"
#include "test_support.h"

namespace meshpro {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The definition, without the hierarchy: the sum of every triangle's solid angle over 4 pi.
double brute_force(const Mesh& m, const Vec3& q) {
  double sum = 0;
  for (Index f = 0; f < m.num_faces(); ++f) {
    std::vector<Vec3> c;
    m.for_each_face_halfedge(f, [&](Index h) { c.push_back(m.position(m.to_vertex(h)) - q); });
    for (size_t k = 1; k + 1 < c.size(); ++k) {
      const Vec3 &a = c[0], &b = c[k], &d = c[k + 1];
      const double la = norm(a), lb = norm(b), ld = norm(d);
      sum += 2 * std::atan2(dot(a, cross(b, d)), la * lb * ld + dot(a, b) * ld + dot(b, d) * la + dot(d, a) * lb);
    }
  }
  return sum / (4 * kPi);
}

TEST(WindingNumber, OneInsideZeroOutsideAClosedSurface) {
  const Mesh sphere = geodesic_sphere(16);
  const WindingNumber w(sphere);
  for (const Vec3& q : {Vec3{0, 0, 0}, Vec3{0.5, 0.2, -0.3}, Vec3{0, 0, 0.98}}) EXPECT_NEAR(w(q), 1.0, 0.03);
  for (const Vec3& q : {Vec3{3, 0, 0}, Vec3{0, 1.05, 0}, Vec3{100, 100, 100}}) EXPECT_NEAR(w(q), 0.0, 0.02);
}

TEST(WindingNumber, AgreesWithTheDirectSumWithinTheFarFieldError) {
  const Mesh torus_mesh = torus(48, 24, 1.0, 0.3, false);
  const WindingNumber w(torus_mesh);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.6, 1.6);
  for (int k = 0; k < 200; ++k) {
    const Vec3 q{u(rng), u(rng), u(rng) * 0.4};
    EXPECT_NEAR(w(q), brute_force(torus_mesh, q), 0.03) << q.x << " " << q.y << " " << q.z;
  }
}

TEST(WindingNumber, HalfOnTheDiskSpanningAHole) {
  // The upper hemisphere, open at the equator: on its spanning disk the winding number is 1/2.
  PolygonSoup soup = geodesic_sphere(16).to_soup(), upper;
  upper.points = soup.points;
  for (size_t f = 0; f < soup.num_faces(); ++f) {
    double z = 0;
    for (uint32_t k = soup.face_offsets[f]; k < soup.face_offsets[f + 1]; ++k)
      z += soup.points[soup.face_vertices[k]].z;
    if (z < 0) continue;
    for (uint32_t k = soup.face_offsets[f]; k < soup.face_offsets[f + 1]; ++k)
      upper.face_vertices.push_back(soup.face_vertices[k]);
    upper.close_face();
  }
  const WindingNumber w(Mesh::from_soup(upper));
  EXPECT_NEAR(w({0, 0, 0}), 0.5, 0.02);
  EXPECT_GT(w({0, 0, 0.5}), 0.6);
  EXPECT_LT(w({0, 0, -0.5}), 0.4);
}

TEST(WindingNumber, InsideOutSurfaceGivesMinusOne) {
  EXPECT_NEAR(WindingNumber(testing::reversed(geodesic_sphere(8)))({0.1, 0, 0}), -1.0, 0.03);
}

}  // namespace
}  // namespace meshpro
