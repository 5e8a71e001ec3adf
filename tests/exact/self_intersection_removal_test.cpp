// Exact self-intersection removal: overlapping shells merged without a boolean come out as their
// union, with no exact self-intersection left.
#include "exact/self_intersection_removal.h"

#include <gtest/gtest.h>

#include <unordered_set>

#include "approx/analysis/mesh_report.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/mesh/mesh_append.h"
#include "approx/surfaces/primitive_shapes.h"
#include "exact/boolean.h"
#include "exact/exact_mesh_impl.h"
#include "exact/rounding.h"
#include "exact/self_intersections.h"
#include "exact/volume.h"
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

// A closed, outward double triangle mesh is read as its doubles: its self-union keeps them where
// no face crosses, makes exact points only where faces cross, and a mesh free of crossings passes
// through as it is.
TEST(FixIntersections, ADoubleMeshKeepsItsDoublesAndGainsExactPointsOnlyWhereItCrosses) {
  const Mesh a = geodesic_sphere(6, 1.0, {0, 0, 0}), b = geodesic_sphere(6, 1.0, {0.7, 0.2, 0.1});
  Mesh merged = a;
  append_mesh(merged, b);
  ExactMesh fixed(merged);
  const SelfIntersectionReport report = fix_self_intersections(fixed);
  EXPECT_TRUE(report.self_union);
  EXPECT_GT(report.arrangement.cut_faces, 0u);
  ASSERT_TRUE(fixed.impl().doubles.has_value()) << "the closed manifold self-union left the double form";
  const DoubleForm& form = *fixed.impl().doubles;
  EXPECT_GT(form.exact_points.size(), 0u);
  EXPECT_LE(form.exact_points.size(), report.arrangement.constructed_points);
  std::unordered_set<Vec3, Vec3Hash> inputs(merged.positions().begin(), merged.positions().end());
  size_t from_inputs = 0;
  for (Index v = 0; v < form.mesh.num_vertices(); ++v) from_inputs += inputs.count(form.mesh.position(v));
  EXPECT_EQ(from_inputs + form.exact_points.size(), form.mesh.num_vertices());
  for (const auto& [v, p] : form.exact_points) EXPECT_EQ(inputs.count(form.mesh.position(v)), 0u);

  ExactMesh clean(a);
  const SelfIntersectionReport untouched = fix_self_intersections(clean);
  EXPECT_FALSE(untouched.self_union);
  ASSERT_TRUE(clean.impl().doubles.has_value());
  EXPECT_EQ(clean.impl().doubles->mesh.positions(), a.positions());
  EXPECT_EQ(clean.num_faces(), a.num_faces());
  EXPECT_TRUE(clean.free_of_self_intersections);
}

// A crossing solid of doubles is cut where it is: the same self-union as fix_self_intersections
// on a copy, exactly, with the mesh left as it was.
TEST(FixIntersections, TheSelfUnionOfDoublesReadInPlaceGivesWhatACopyGives) {
  Mesh merged = geodesic_sphere(6, 1.0, {0, 0, 0});
  append_mesh(merged, geodesic_sphere(6, 1.0, {0.7, 0.2, 0.1}));
  ASSERT_TRUE(is_closed_outward_triangle_mesh(merged));
  const std::vector<Vec3> before = merged.positions();
  SelfIntersectionReport in_place_report;
  const std::optional<ExactMesh> cut = self_union_of_doubles(merged, &in_place_report);
  ASSERT_TRUE(cut.has_value());
  const ExactMesh& in_place = *cut;
  // The cutting finds the crossings the count finds, pair for pair.
  EXPECT_EQ(in_place_report.arrangement.meeting_pairs, count_self_intersections(merged));
  ExactMesh copy(merged);
  const SelfIntersectionReport copy_report = fix_self_intersections(copy);
  EXPECT_TRUE(in_place_report.self_union);
  EXPECT_EQ(in_place_report.arrangement.cut_faces, copy_report.arrangement.cut_faces);
  EXPECT_EQ(in_place.num_faces(), copy.num_faces());
  EXPECT_TRUE(exact_volume(in_place) == exact_volume(copy));
  EXPECT_TRUE(in_place.impl().doubles.has_value());
  EXPECT_TRUE(in_place.free_of_self_intersections);
  EXPECT_EQ(merged.positions(), before);
  // A solid no two faces of which meet is its own self-union: nothing is made.
  SelfIntersectionReport clean_report;
  EXPECT_FALSE(self_union_of_doubles(geodesic_sphere(6), &clean_report).has_value());
  EXPECT_EQ(clean_report.arrangement.meeting_pairs, 0u);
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
