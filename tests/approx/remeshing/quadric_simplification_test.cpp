#include "approx/remeshing/quadric_simplification.h"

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

TEST(Simplify, ReachesTheFractionAndStaysAClosedManifoldSphere) {
  const Mesh sphere = geodesic_sphere(32);  // 20480 faces
  Mesh m = sphere;
  const SimplifyReport r = simplify(m, 0.1);
  EXPECT_TRUE(is_valid(m));
  EXPECT_LE(m.num_faces(), 2048u);
  EXPECT_GE(m.num_faces(), 2040u);
  EXPECT_GT(r.collapsed, 0u);
  const MeshReport rep = report_mesh(m);
  EXPECT_TRUE(rep.closed);
  EXPECT_EQ(rep.euler_characteristic, 2);
  // Vertices stay near the sphere: quadrics keep them on the tangent planes.
  for (const Vec3& p : m.positions()) EXPECT_NEAR(norm(p), 1.0, 0.01);
  EXPECT_NEAR(rep.volume, report_mesh(sphere).volume, 0.01 * report_mesh(sphere).volume);
}

TEST(Simplify, AFlatGridCollapsesToFewFacesWithoutLeavingThePlaneOrItsOutline) {
  PolygonSoup s;
  const int n = 20;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) s.points.push_back({double(i), double(j), 0.0});
  auto id = [&](int i, int j) { return static_cast<uint32_t>(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      for (uint32_t v : {id(i, j), id(i + 1, j), id(i + 1, j + 1)}) s.face_vertices.push_back(v);
      s.close_face();
      for (uint32_t v : {id(i, j), id(i + 1, j + 1), id(i, j + 1)}) s.face_vertices.push_back(v);
      s.close_face();
    }
  Mesh m = Mesh::from_soup(s);
  simplify(m, 0.05);
  EXPECT_TRUE(is_valid(m));
  EXPECT_LE(m.num_faces(), 40u);
  const BoundingBox box = bounding_box(m);
  EXPECT_NEAR(box.min.x, 0, 1e-9);
  EXPECT_NEAR(box.max.x, n, 1e-9);
  EXPECT_NEAR(box.max.y, n, 1e-9);
  for (const Vec3& p : m.positions()) EXPECT_NEAR(p.z, 0.0, 1e-9);
  EXPECT_NEAR(report_mesh(m).area, double(n * n), 1e-6);  // the outline is kept
  EXPECT_EQ(report_mesh(m).boundary_loops, 1u);
}

TEST(Simplify, KeepsTheTopologyOfATorus) {
  Mesh m = torus(48, 24, 2, 0.6, true);
  simplify(m, 0.2);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(report_mesh(m).genus, 1);
  EXPECT_TRUE(m.is_closed());
}

TEST(Simplify, FractionOneKeepsEverything) {
  Mesh m = read_mesh(mesh_path("real/clean/spot.obj"));
  const size_t faces = m.num_faces();
  simplify(m, 1.0);
  EXPECT_EQ(m.num_faces(), faces);
}

TEST(Simplify, RefusesPolygonsAndFractionsOutOfRange) {
  Mesh cube = read_mesh(mesh_path("cos426/cube.off"));
  EXPECT_THROW(simplify(cube, 0.5), PreconditionError);
  Mesh ico = read_mesh(mesh_path("cos426/ico.off"));
  EXPECT_THROW(simplify(ico, 1.5), std::invalid_argument);
  EXPECT_THROW(simplify(ico, -0.1), std::invalid_argument);
}

}  // namespace
}  // namespace meshpro
