#include "approx/remeshing/edge_split_collapse.h"

#include <gtest/gtest.h>

#include <random>

#include "approx/analysis/mesh_report.h"
#include "approx/analysis/normals_curvature.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "approx/warps/noise_inflate_twist.h"
#include "test_support.h"

namespace meshpro {
namespace {

using testing::is_valid;
using testing::mesh_path;

double longest_edge(const Mesh& m) {
  double l = 0;
  for (Index e = 0; e < m.num_edges(); ++e) {
    const Index h = Mesh::edge_halfedge(e);
    l = std::max(l, distance(m.position(m.from_vertex(h)), m.position(m.to_vertex(h))));
  }
  return l;
}

size_t edges_shorter_than(const Mesh& m, double bound) {
  size_t n = 0;
  for (Index e = 0; e < m.num_edges(); ++e) {
    const Index h = Mesh::edge_halfedge(e);
    n += distance(m.position(m.from_vertex(h)), m.position(m.to_vertex(h))) < bound;
  }
  return n;
}

TEST(SplitLongEdges, LeavesNoEdgeLongerThanTheBoundAndKeepsTheSurface) {
  Mesh m = read_mesh(mesh_path("cos426/ico.off"));
  const MeshReport before = report_mesh(m);
  const size_t splits = split_long_edges(m, 0.3);
  EXPECT_TRUE(is_valid(m));
  EXPECT_GT(splits, 0u);
  EXPECT_LE(longest_edge(m), 0.3);
  const MeshReport after = report_mesh(m);
  EXPECT_TRUE(after.closed);
  EXPECT_EQ(after.euler_characteristic, 2);
  EXPECT_NEAR(after.area, before.area, 1e-12 * before.area);  // midpoints stay on the faces
  EXPECT_NEAR(after.volume, before.volume, 1e-12 * before.volume);
  // Each split adds one vertex.
  EXPECT_EQ(m.num_vertices(), 12u + splits);
}

TEST(SplitLongEdges, PolygonsGainCornersAndOpenMeshesKeepTheirBoundary) {
  Mesh cube = read_mesh(mesh_path("cos426/cube.off"));
  split_long_edges(cube, 0.6);
  EXPECT_TRUE(is_valid(cube));
  EXPECT_LE(longest_edge(cube), 0.6);
  EXPECT_EQ(cube.num_faces(), 6u);  // quads became octagons
  Mesh capsule = read_mesh(mesh_path("real/holes/hole_capsule.off"));
  const size_t loops = report_mesh(capsule).boundary_loops;
  split_long_edges(capsule, 0.5 * longest_edge(capsule));
  EXPECT_TRUE(is_valid(capsule));
  EXPECT_EQ(report_mesh(capsule).boundary_loops, loops);
}

TEST(SplitLongEdges, RefusesANonPositiveLength) {
  Mesh m = read_mesh(mesh_path("cos426/ico.off"));
  EXPECT_THROW(split_long_edges(m, 0), std::invalid_argument);
}

TEST(CollapseShortEdges, LeavesNoEdgeShorterExceptTheReportedSkips) {
  Mesh m = geodesic_sphere(20);
  std::mt19937_64 rng(9);
  add_noise(m, 0.8, rng);
  const double bound = 0.8 * report_mesh(m).mean_edge;
  const size_t faces = m.num_faces();
  const CollapseReport r = collapse_short_edges(m, bound);
  EXPECT_TRUE(is_valid(m));
  EXPECT_GT(r.collapsed, 0u);
  EXPECT_LT(m.num_faces(), faces);
  EXPECT_TRUE(m.is_closed());
  EXPECT_EQ(report_mesh(m).euler_characteristic, 2);
  EXPECT_LE(edges_shorter_than(m, bound), r.skipped_flip + r.skipped_nonmanifold);
}

TEST(CollapseShortEdges, NeverFlipsAFace) {
  Mesh m = geodesic_sphere(12);
  const CollapseReport r = collapse_short_edges(m, 2.0 * report_mesh(m).mean_edge);
  EXPECT_TRUE(is_valid(m));
  // Every surviving face still faces outward on a convex shape.
  for (Index f = 0; f < m.num_faces(); ++f) {
    Vec3 c;
    size_t k = 0;
    m.for_each_face_halfedge(f, [&](Index h) {
      c += m.position(m.to_vertex(h));
      ++k;
    });
    EXPECT_GT(dot(face_area_vector(m, f), c), 0.0);
  }
  EXPECT_GT(r.collapsed, 0u);
  EXPECT_TRUE(m.is_closed());
}

TEST(CollapseShortEdges, ATetrahedronCannotCollapse) {
  Mesh m = read_mesh(mesh_path("cos426/tetra.off"));
  const CollapseReport r = collapse_short_edges(m, 10.0);
  EXPECT_EQ(r.collapsed, 0u);
  EXPECT_GT(r.skipped_nonmanifold, 0u);
  EXPECT_EQ(m.num_faces(), 4u);
}

TEST(CollapseShortEdges, ZeroLengthChangesNothing) {
  Mesh m = read_mesh(mesh_path("real/clean/spot.obj"));
  const size_t faces = m.num_faces();
  EXPECT_EQ(collapse_short_edges(m, 0).collapsed, 0u);
  EXPECT_EQ(m.num_faces(), faces);
}

}  // namespace
}  // namespace meshpro
