// Exact self-intersection removal: overlapping shells merged without a boolean come out as their
// union, with no exact self-intersection left.
#include <gtest/gtest.h>

#include "approx/errors.h"
#include "approx/io.h"
#include "approx/parametric.h"
#include "approx/primitives.h"
#include "exact/boolean.h"
#include "exact/self_intersection_removal.h"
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

TEST(FixIntersections, UnresolvableConfigurationsAreRefusedCleanly) {
  // CGAL's autorefinement does not handle three faces meeting at one intersection point, which
  // these scans have; the operation must say so, not crash or write a crossing mesh.
  for (const char* path : {"real/selfintersect/bad-stl-wing.stl", "real/selfintersect/openscad-nonmanifold-crash.obj"}) {
    SCOPED_TRACE(path);
    ExactMesh e(read_mesh(mesh_path(path)));
    try {
      fix_self_intersections(e);
      EXPECT_EQ(count_self_intersections(round_to_mesh(e, "fixintersections")), 0u);
    } catch (const PreconditionError& error) {
      EXPECT_NE(std::string(error.what()).find("-fixintersections:"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace meshpro::exact
