// Transforms against hand-computed coordinates.
#include "approx/warps/translate_scale_rotate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "test_support.h"

namespace meshpro {
namespace {

constexpr double kPi = 3.14159265358979323846;

Mesh unit_triangle() {
  PolygonSoup s;
  s.points = {{1, 0, 0}, {0, 2, 0}, {0, 0, 3}};
  s.face_vertices = {0, 1, 2};
  s.close_face();
  return Mesh::from_soup(s);
}

void expect_near(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Transform, TranslateMovesEveryVertex) {
  Mesh m = unit_triangle();
  translate(m, {1, -2, 0.5});
  EXPECT_EQ(m.position(0), Vec3(2, -2, 0.5));
  EXPECT_EQ(m.position(1), Vec3(1, 0, 0.5));
  EXPECT_EQ(m.position(2), Vec3(1, -2, 3.5));
}

TEST(Transform, ScaleIsAboutTheOrigin) {
  Mesh m = unit_triangle();
  scale(m, {2, 3, -1});
  EXPECT_EQ(m.position(0), Vec3(2, 0, 0));
  EXPECT_EQ(m.position(1), Vec3(0, 6, 0));
  EXPECT_EQ(m.position(2), Vec3(0, 0, -3));
}

TEST(Transform, RotateQuarterTurnAboutZIsCounterClockwise) {
  Mesh m = unit_triangle();
  rotate(m, kPi / 2, {0, 0, 0}, {0, 0, 1});
  expect_near(m.position(0), {0, 1, 0});
  expect_near(m.position(1), {-2, 0, 0});
  expect_near(m.position(2), {0, 0, 3});
}

TEST(Transform, RotateAboutAnOffsetAxisKeepsPointsOnTheAxis) {
  Mesh m = unit_triangle();
  // Axis through (1, 0, 0) along x: vertex 0 stays, vertex 1 (0,2,0) -> (0,0,2) after a quarter turn.
  rotate(m, kPi / 2, {1, 0, 0}, {2, 0, 0});
  expect_near(m.position(0), {1, 0, 0});
  expect_near(m.position(1), {0, 0, 2});
  expect_near(m.position(2), {0, -3, 0});
}

TEST(Transform, RotateByAThirdTurnAboutTheDiagonalPermutesAxes) {
  Mesh m = unit_triangle();
  rotate(m, 2 * kPi / 3, {0, 0, 0}, {1, 1, 1});
  expect_near(m.position(0), {0, 1, 0});
  expect_near(m.position(1), {0, 0, 2});
  expect_near(m.position(2), {3, 0, 0});
}

TEST(Transform, RotateRefusesAZeroAxis) {
  Mesh m = unit_triangle();
  EXPECT_THROW(rotate(m, 1, {0, 0, 0}, {0, 0, 0}), std::invalid_argument);
}

TEST(Transform, GeometryChangesInvalidateStoredNormals) {
  Mesh m = unit_triangle();
  m.set_vertex_normals(std::vector<Vec3>(3, {0, 0, 1}));
  EXPECT_TRUE(m.has_normals());
  translate(m, {1, 0, 0});
  EXPECT_FALSE(m.has_normals());
}

}  // namespace
}  // namespace meshpro
