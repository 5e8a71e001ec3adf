// Exact self-intersection removal: overlapping shells merged without a boolean come out as their
// union, with no exact self-intersection left.
#include "exact/self_intersection_removal.h"

#include <gtest/gtest.h>

#include "approx/analysis/mesh_report.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/mesh/mesh_append.h"
#include "approx/surfaces/primitive_shapes.h"
#include "exact/boolean.h"
#include "exact/self_intersections.h"
#include "test_support.h"

namespace meshpro::exact {
namespace {
using meshpro::testing::is_valid;
using meshpro::testing::mesh_path;

TEST(FixIntersections, TwoOverlappingSpheresBecomeTheirUnion) {
  const Mesh a = geodesic_sphere(6, 1.0, {0, 0, 0}), b = geodesic_sphere(6, 1.0, {0.7, 0.2, 0.1});
  Mesh merged = a;
  append_mesh(merged, b);
  ASSERT_GT(count_self_intersections(merged), 0u);
  ExactMesh fixed(merged);
  fix_self_intersections(fixed);
  const Mesh result = round_to_mesh(fixed, "fixintersections");
  EXPECT_TRUE(is_valid(result));
  EXPECT_TRUE(result.is_closed());
  EXPECT_EQ(count_self_intersections(result), 0u);
  ExactMesh u(a), other(b);
  prepare_solid(u, "-union", "a");
  prepare_solid(other, "-union", "b");
  boolean(u, other, BooleanOp::Union);
  EXPECT_TRUE(exact_volume(fixed) == exact_volume(u));  // the same solid, exactly
}

TEST(FixIntersections, ShippedSelfIntersectingSolid) {
  const Mesh m = read_mesh(mesh_path("real/booleans/manifold_self_intersect/self_intersectA.obj"));
  ASSERT_EQ(count_self_intersections(m), 338u);
  ExactMesh fixed(m);
  fix_self_intersections(fixed);
  const Mesh result = round_to_mesh(fixed, "fixintersections");
  EXPECT_TRUE(result.is_closed());
  EXPECT_EQ(count_self_intersections(result), 0u);
}

TEST(FixIntersections, TriplePointsAreCutExactly) {
  // Three faces cross at one point here, which CGAL 5.5's autorefinement cannot cut (the previous
  // path removed and refilled the crossing regions). The arrangement cuts them exactly.
  const Mesh wing = read_mesh(mesh_path("real/selfintersect/bad-stl-wing.stl"));
  ASSERT_EQ(count_self_intersections(wing), 53u);
  ExactMesh e(wing);
  const SelfIntersectionReport report = fix_self_intersections(e);
  EXPECT_TRUE(report.self_union);
  EXPECT_FALSE(report.refilled);
  const Mesh result = round_to_mesh(e, "fixintersections");
  EXPECT_TRUE(is_valid(result));
  EXPECT_TRUE(result.is_closed());
  EXPECT_EQ(count_self_intersections(result), 0u);
  const MeshReport before = report_mesh(wing), after = report_mesh(result);
  EXPECT_EQ(after.euler_characteristic, 2);
  EXPECT_NEAR(after.volume, before.volume, 0.005 * before.volume);
  EXPECT_TRUE(bounding_box(result).min == bounding_box(wing).min);
  EXPECT_TRUE(bounding_box(result).max == bounding_box(wing).max);
}

TEST(FixIntersections, UnresolvableConfigurationsAreRefusedCleanly) {
  // An open, non-manifold OpenSCAD export with 7545 crossing pairs, 2812 of them coplanar: neither
  // the exact cut nor the refilling resolves it. The operation must say so, leave the mesh as it
  // was, and point to the voxel path.
  const Mesh scan = read_mesh(mesh_path("real/selfintersect/openscad-nonmanifold-crash.obj"));
  ExactMesh e(scan);
  const size_t faces_before = e.num_faces();
  try {
    fix_self_intersections(e);
    EXPECT_EQ(count_self_intersections(round_to_mesh(e, "fixintersections")), 0u);
  } catch (const PreconditionError& error) {
    EXPECT_NE(std::string(error.what()).find("-fixintersections:"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("-voxelremesh"), std::string::npos);
    EXPECT_EQ(e.num_faces(), faces_before);
  }
}

}  // namespace
}  // namespace meshpro::exact
