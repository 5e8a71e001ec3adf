#include "approx/remeshing/vertex_cluster.h"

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

TEST(ClusterVertices, MergesEachCellIntoItsCentroid) {
  const Mesh sphere = geodesic_sphere(16);
  Mesh m = sphere;
  BuildReport r;
  cluster_vertices(m, {0.25, 0.25, 0.25}, &r);
  EXPECT_TRUE(is_valid(m));
  EXPECT_LT(m.num_vertices(), sphere.num_vertices() / 4);
  EXPECT_GT(r.dropped_degenerate_faces, 0u);
  EXPECT_NEAR(report_mesh(m).volume, report_mesh(sphere).volume, 0.15 * report_mesh(sphere).volume);
}

TEST(ClusterVertices, SeparateSpacingsPerAxis) {
  Mesh m = box_grid(8);
  cluster_vertices(m, {1.0 / 8, 1.0 / 8, 2.0}, nullptr);  // collapses z into one layer
  EXPECT_TRUE(is_valid(m));
  for (const Vec3& p : m.positions()) EXPECT_NEAR(p.z, 0.5, 0.5);
}

TEST(ClusterVertices, ATinyCellChangesNothing) {
  Mesh m = read_mesh(mesh_path("cos426/cube.off"));
  cluster_vertices(m, {1e-6, 1e-6, 1e-6});
  EXPECT_EQ(m.num_vertices(), 8u);
  EXPECT_EQ(m.num_faces(), 6u);
}

TEST(ClusterVertices, RefusesANonPositiveSpacing) {
  Mesh m = read_mesh(mesh_path("cos426/cube.off"));
  EXPECT_THROW(cluster_vertices(m, {0, 1, 1}), std::invalid_argument);
  EXPECT_THROW(cluster_vertices(m, {1, -1, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace meshpro
