#include "approx/remeshing/face_split_star.h"

#include <gtest/gtest.h>

#include "approx/analysis/mesh_report.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "test_support.h"

namespace meshpro {
namespace {

using testing::is_valid;
using testing::mesh_path;

TEST(SplitFaces, DodecahedronGives50_120_72) {
  Mesh m = read_mesh(mesh_path("cos426/dodeca.off"));
  const double area = report_mesh(m).area;
  split_faces(m);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(m.num_vertices(), 50u);
  EXPECT_EQ(m.num_edges(), 120u);
  EXPECT_EQ(m.num_faces(), 72u);
  EXPECT_TRUE(m.is_closed());
  EXPECT_NEAR(report_mesh(m).area, area, 1e-12 * area);  // planar faces: the same surface
  size_t pentagons = 0;
  for (Index f = 0; f < m.num_faces(); ++f) pentagons += m.face_degree(f) == 5;
  EXPECT_EQ(pentagons, 12u);
}

TEST(SplitFaces, TriangleBecomesFourTriangles) {
  Mesh m = read_mesh(mesh_path("cos426/tetra.off"));
  split_faces(m);
  EXPECT_EQ(m.num_faces(), 16u);
  EXPECT_EQ(m.num_vertices(), 10u);
}

TEST(StarFaces, CubeGives14_36_24AndMovesCentresOutward) {
  Mesh m = read_mesh(mesh_path("cos426/cube.off"));
  const double volume = report_mesh(m).volume;
  star_faces(m, 0.5);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(m.num_vertices(), 14u);
  EXPECT_EQ(m.num_edges(), 36u);
  EXPECT_EQ(m.num_faces(), 24u);
  // Each centre moves 0.5 x edge length 1 outward: six pyramids of height 0.5 on unit squares.
  EXPECT_NEAR(report_mesh(m).volume, volume + 6 * (1.0 / 3.0) * 0.5, 1e-12);
  EXPECT_NEAR(norm(m.position(8)), 1.0, 1e-12);  // the first face centre: 0.5 + 0.5 from the centre
}

TEST(StarFaces, ZeroFactorKeepsTheSurface) {
  Mesh m = read_mesh(mesh_path("cos426/dodeca.off"));
  const double area = report_mesh(m).area;
  star_faces(m, 0);
  EXPECT_NEAR(report_mesh(m).area, area, 1e-12 * area);
  EXPECT_EQ(m.num_faces(), 60u);
}

}  // namespace
}  // namespace meshpro
