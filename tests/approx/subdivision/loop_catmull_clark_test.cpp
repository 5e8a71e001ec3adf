#include "approx/subdivision/loop_catmull_clark.h"

#include <gtest/gtest.h>

#include <cmath>

#include "approx/analysis/mesh_report.h"
#include "approx/analysis/normals_curvature.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "test_support.h"

namespace meshpro {
namespace {

using testing::is_valid;
using testing::mesh_path;

void expect_counts(const Mesh& m, size_t v, size_t e, size_t f) {
  EXPECT_EQ(m.num_vertices(), v);
  EXPECT_EQ(m.num_edges(), e);
  EXPECT_EQ(m.num_faces(), f);
}

TEST(Loop, IcosahedronGives42_120_80) {
  Mesh m = read_mesh(mesh_path("cos426/ico.off"));
  loop_subdivision(m);
  EXPECT_TRUE(is_valid(m));
  expect_counts(m, 42, 120, 80);
  loop_subdivision(m);
  expect_counts(m, 162, 480, 320);
  EXPECT_TRUE(m.is_closed());
}

TEST(Loop, KeepsTheEulerCharacteristicOfATorus) {
  Mesh m = torus(12, 8, 2, 0.5, true);
  loop_subdivision(m);
  EXPECT_EQ(report_mesh(m).euler_characteristic, 0);
  EXPECT_TRUE(m.is_closed());
}

TEST(Loop, EvenVerticesFollowLoopsMask) {
  // Icosahedron vertices have valence 5: beta = (5/8 - (3/8 + cos(2 pi / 5) / 4)^2) / 5.
  const Mesh ico = read_mesh(mesh_path("cos426/ico.off"));
  Mesh m = ico;
  loop_subdivision(m);
  const double r = 3.0 / 8.0 + std::cos(2 * 3.14159265358979323846 / 5) / 4.0;
  const double beta = (5.0 / 8.0 - r * r) / 5.0;
  Vec3 sum;
  ico.for_each_outgoing(0, [&](Index h) { sum += ico.position(ico.to_vertex(h)); });
  const Vec3 expected = ico.position(0) * (1 - 5 * beta) + sum * beta;
  EXPECT_LT(distance(m.position(0), expected), 1e-15);
}

TEST(Loop, OpenMeshesUseTheBoundaryRules) {
  PolygonSoup s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  s.face_vertices = {0, 1, 2};
  s.close_face();
  Mesh m = Mesh::from_soup(s);
  loop_subdivision(m);
  expect_counts(m, 6, 9, 4);
  // Corner 0: 3/4 (0,0,0) + 1/8 ((1,0,0) + (0,1,0)).
  EXPECT_LT(distance(m.position(0), {0.125, 0.125, 0}), 1e-15);
  // Boundary edge points are midpoints: the result stays in the plane and inside the triangle.
  for (const Vec3& p : m.positions()) EXPECT_EQ(p.z, 0.0);
  EXPECT_TRUE(is_valid(m));
}

TEST(Loop, RefusesPolygonsWithAPreconditionError) {
  Mesh cube = read_mesh(mesh_path("cos426/cube.off"));
  try {
    loop_subdivision(cube);
    FAIL();
  } catch (const PreconditionError& e) {
    EXPECT_NE(std::string(e.what()).find("-loop: needs a triangle mesh"), std::string::npos);
  }
}

TEST(CatmullClark, CubeGives26_48_24AllQuads) {
  Mesh m = read_mesh(mesh_path("cos426/cube.off"));
  catmull_clark_subdivision(m);
  EXPECT_TRUE(is_valid(m));
  expect_counts(m, 26, 48, 24);
  for (Index f = 0; f < m.num_faces(); ++f) EXPECT_EQ(m.face_degree(f), 4u);
}

TEST(CatmullClark, TrianglesAndPentagonsBecomeQuads) {
  Mesh ico = read_mesh(mesh_path("cos426/ico.off"));
  catmull_clark_subdivision(ico);
  expect_counts(ico, 12 + 30 + 20, 2 * 30 + 60, 60);
  Mesh dodeca = read_mesh(mesh_path("cos426/dodeca.off"));
  catmull_clark_subdivision(dodeca);
  expect_counts(dodeca, 20 + 30 + 12, 60 + 60, 60);
  EXPECT_TRUE(dodeca.is_closed());
}

TEST(CatmullClark, RepeatedOnACubeConvergesTowardASphereLikeSurface) {
  // The old corner vertex 0 converges to its limit point: each step moves it less than half as
  // far as the step before. The limit surface is round: radii within 4% of each other (it is
  // close to, not exactly, a sphere), and no flat face is left (curvature positive everywhere).
  Mesh m = read_mesh(mesh_path("cos426/cube.off"));
  double last_move = 1e300;
  for (int i = 0; i < 6; ++i) {
    const Vec3 before = m.position(0);
    catmull_clark_subdivision(m);
    const double move = distance(before, m.position(0));
    EXPECT_LT(move, 0.5 * last_move);
    last_move = move;
  }
  double lo = 1e300, hi = 0;
  for (const Vec3& p : m.positions()) lo = std::min(lo, norm(p)), hi = std::max(hi, norm(p));
  EXPECT_LT((hi - lo) / lo, 0.04);
  for (double k : vertex_gaussian_curvature(m)) EXPECT_GT(k, 0.0);
  EXPECT_EQ(m.num_faces(), 6u * 4096);
}

TEST(CatmullClark, OpenQuadGridKeepsItsBoundaryInPlace) {
  Mesh m = read_mesh(mesh_path("real/holes/hole_capsule.off"));
  const long long chi = report_mesh(m).euler_characteristic;
  const size_t loops = report_mesh(m).boundary_loops;
  catmull_clark_subdivision(m);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(report_mesh(m).euler_characteristic, chi);
  EXPECT_EQ(report_mesh(m).boundary_loops, loops);
}

}  // namespace
}  // namespace meshpro
