// The exact arrangement behind the booleans and -fixintersections, on what corefinement refused:
// solids crossing themselves (triple points, coplanar overlaps), overlapping and nested shells in
// one file, back-to-back sheets. Each result is closed, outward, a valid (edge-manifold) mesh, free
// of exact crossings once rounded, and its volume is checked exactly before rounding.
#include <gtest/gtest.h>

#include <initializer_list>
#include <random>

#include "approx/io/mesh_io.h"
#include "approx/mesh/mesh_append.h"
#include "approx/surfaces/primitive_shapes.h"
#include "approx/warps/translate_scale_rotate.h"
#include "exact/arrangement_pieces.h"
#include "exact/boolean.h"
#include "exact/exact_mesh.h"
#include "exact/point_table.h"
#include "exact/rounding.h"
#include "exact/self_intersection_removal.h"
#include "exact/self_intersections.h"
#include "test_support.h"

namespace meshpro::exact {
namespace {
using meshpro::testing::is_valid;
using meshpro::testing::mesh_path;
using meshpro::testing::reversed;

Mesh merged(std::initializer_list<Mesh> parts) {
  Mesh m;
  for (const Mesh& part : parts) append_mesh(m, part);
  return m;
}

ExactScalar volume_of(const Mesh& m) { return exact_volume(ExactMesh(m, true)); }

// What every result must be once rounded.
::testing::AssertionResult is_clean_solid(const ExactMesh& result) {
  const Mesh m = round_to_mesh(result, "test");
  if (!is_valid(m)) return ::testing::AssertionFailure() << "invalid mesh";
  if (!m.is_closed()) return ::testing::AssertionFailure() << "not closed";
  if (const size_t crossings = count_self_intersections(m))
    return ::testing::AssertionFailure() << crossings << " crossing face pairs";
  if (count_zero_area_faces(m)) return ::testing::AssertionFailure() << "zero-area faces";
  if (!(exact_volume(result).sign() > 0)) return ::testing::AssertionFailure() << "not outward";
  return ::testing::AssertionSuccess();
}

ExactMesh self_union(const Mesh& m) {
  ExactMesh e(m);
  const SelfIntersectionReport report = fix_self_intersections(e);
  EXPECT_TRUE(report.self_union);
  EXPECT_FALSE(report.refilled);
  return e;
}

ExactMesh boolean_of(ExactMesh a, const Mesh& b, BooleanOp op) {
  ExactMesh other(b);
  prepare_solid(a, "-test", "a");
  prepare_solid(other, "-test", "b");
  boolean(a, other, op);
  return a;
}
ExactMesh boolean_of(const Mesh& a, const Mesh& b, BooleanOp op) { return boolean_of(ExactMesh(a), b, op); }

// The arrangement's point table keeps input points as doubles and gives exactly equal points one id,
// however they were made.
TEST(PointTable, ExactlyEqualPointsGetOneIdAndOthersTheirOwn) {
  PointTable table;
  const PointId one = table.index_of(Doubles{1.0, 0.0, -0.0});
  EXPECT_EQ(table.index_of(Doubles{1.0, -0.0, 0.0}), one);  // -0.0 is 0.0
  EXPECT_TRUE(table.is_double(one));
  // (1/3) * 3 is exactly 1, but its interval is not a single double: told apart exactly.
  const Kernel::FT third = Kernel::FT(1) / Kernel::FT(3);
  const Point made(third * 3, Kernel::FT(0), Kernel::FT(0));
  std::array<double, 3> d;
  ASSERT_FALSE(known_doubles(made, d));
  EXPECT_EQ(table.index_of(made), one);
  // A point 2^-80 away has the same truncated doubles, and its own id; the double point keeps its id.
  const Point near(Kernel::FT(1) + Kernel::FT(std::ldexp(1.0, -80)) * third, Kernel::FT(0), Kernel::FT(0));
  const PointId other = table.index_of(near);
  EXPECT_NE(other, one);
  EXPECT_FALSE(table.is_double(other));
  EXPECT_EQ(table.index_of(near), other);
  EXPECT_EQ(table.index_of(Doubles{1.0, 0.0, 0.0}), one);
  EXPECT_EQ(table.point(one), Point(1, 0, 0));
  EXPECT_EQ(table.point(other), near);
  // Many points: the table grows and keeps every id.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-1, 1);
  std::vector<Doubles> points;
  for (int i = 0; i < 20000; ++i) points.push_back({coordinate(random), coordinate(random), coordinate(random)});
  std::vector<PointId> ids;
  for (const Doubles& p : points) ids.push_back(table.index_of(p));
  EXPECT_EQ(table.size(), points.size() + 2);
  for (size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(table.index_of(points[i]), ids[i]);
    EXPECT_EQ(table.doubles_of(ids[i]), points[i]);
  }
  // Exact points stay where they are as points are added; with its index freed, the table still
  // finds every point and adds new ones.
  const Point& kept = table.point(other);
  table.release_index();
  for (int i = 0; i < 5000; ++i) table.index_of(Doubles{coordinate(random), 2.0, 0.0});
  EXPECT_EQ(&kept, &table.point(other));
  EXPECT_EQ(kept, near);
  for (size_t i = 0; i < points.size(); i += 97) EXPECT_EQ(table.index_of(points[i]), ids[i]);
  EXPECT_EQ(table.index_of(near), other);
  const size_t before = table.size();
  EXPECT_EQ(table.index_of(Doubles{5, 5, 5}), before);
}

// Winding numbers are kept in 16 bits: more layers than that are refused, never wrapped.
TEST(ArrangementWinding, MoreLayersThan16BitsHoldAreRefused) {
  EXPECT_EQ((Winding{32766, -32767} + Winding{1, 0}), (Winding{32767, -32767}));
  EXPECT_EQ(times(-1, Winding{32767, -32767}), (Winding{-32767, 32767}));
  EXPECT_THROW(Winding({32767, 0}) + Winding({1, 0}), PreconditionError);
  EXPECT_THROW(Winding({0, -32768}) - Winding({0, 1}), PreconditionError);
  EXPECT_THROW(times(-1, Winding{0, -32768}), PreconditionError);
  EXPECT_EQ(unit_winding(1), (Winding{0, 1}));
}

constexpr double kHalf = 0.2;  // the bars' half width
Mesh bar(int axis) {
  Vec3 lo{-kHalf, -kHalf, -kHalf}, hi{kHalf, kHalf, kHalf};
  (&lo.x)[axis] = -1, (&hi.x)[axis] = 1;
  return axis_box(lo, hi);
}

TEST(Arrangement, ThreeOrthogonalBarsInOneFileBecomeOneSolid) {
  // Coplanar overlapping faces and triple points everywhere the bars meet.
  const Mesh bars = merged({bar(0), bar(1), bar(2)});
  const ExactMesh u = self_union(bars);
  EXPECT_TRUE(is_clean_solid(u));
  // Three bars less twice the cube all three share: 0.832, exactly for the doubles given.
  const ExactScalar one_bar = volume_of(bar(0)),
                    core = volume_of(axis_box({-kHalf, -kHalf, -kHalf}, {kHalf, kHalf, kHalf}));
  EXPECT_TRUE(exact_volume(u) == one_bar + one_bar + one_bar - core - core);
  EXPECT_NEAR(exact_volume(u).to_double(), 0.832, 1e-15);
  // After a generic rigid rotation the faces are only nearly coplanar and the points inexact.
  Mesh turned = bars;
  rotate(turned, 0.7, {0.1, 0.2, 0.3}, {0.3, 0.5, 0.8});
  const ExactMesh v = self_union(turned);
  EXPECT_TRUE(is_clean_solid(v));
  EXPECT_NEAR(exact_volume(v).to_double(), 0.832, 1e-12);
}

TEST(Arrangement, TwoSpheresInOneFileAreTheirUnionAndOneOperand) {
  const Mesh a = geodesic_sphere(8, 1.0, {0, 0, 0}), b = geodesic_sphere(8, 1.0, {0.7, 0.2, 0.1});
  const Mesh both = merged({a, b});
  const ExactMesh fixed = self_union(both);
  EXPECT_TRUE(is_clean_solid(fixed));
  const ExactMesh u = boolean_of(a, b, BooleanOp::Union);
  EXPECT_TRUE(exact_volume(fixed) == exact_volume(u));
  EXPECT_EQ(fixed.num_faces(), u.num_faces());
  // The file as an operand means its union: each boolean with a box equals the one built from the
  // clean union, exactly.
  const Mesh slab = axis_box({0.2, -2, -0.3}, {3, 2, 0.4});
  for (BooleanOp op : {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Difference}) {
    SCOPED_TRACE(static_cast<int>(op));
    const ExactMesh from_file = boolean_of(both, slab, op);
    EXPECT_TRUE(is_clean_solid(from_file));
    EXPECT_TRUE(exact_volume(from_file) == exact_volume(boolean_of(u, slab, op)));
  }
  const ExactMesh slab_minus_file = boolean_of(slab, both, BooleanOp::Difference);
  EXPECT_TRUE(is_clean_solid(slab_minus_file));
  ExactMesh clean_union = u;
  ExactMesh slab_exact(slab);
  prepare_solid(slab_exact, "-test", "slab");
  boolean(slab_exact, clean_union, BooleanOp::Difference);
  EXPECT_TRUE(exact_volume(slab_minus_file) == exact_volume(slab_exact));
}

TEST(Arrangement, NestedShellAddsToTheSolidOrIsACavity) {
  const Mesh outer = geodesic_sphere(8, 1.0), inner = geodesic_sphere(6, 0.5, {0.1, 0, 0});
  const Mesh rod = axis_box({0, -0.2, -0.15}, {2, 0.25, 0.2});  // through both shells
  // The same orientation: a doubly covered core, still the outer ball.
  const Mesh doubled = merged({outer, inner});
  for (BooleanOp op : {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Difference}) {
    SCOPED_TRACE(static_cast<int>(op));
    const ExactMesh r = boolean_of(doubled, rod, op);
    EXPECT_TRUE(is_clean_solid(r));
    EXPECT_TRUE(exact_volume(r) == exact_volume(boolean_of(outer, rod, op)));
  }
  // Reversed: a cavity, the hollow ball.
  const Mesh hollow = merged({outer, reversed(inner)});
  const ExactMesh shell = boolean_of(outer, inner, BooleanOp::Difference);
  EXPECT_TRUE(exact_volume(shell) == volume_of(outer) - volume_of(inner));
  for (BooleanOp op : {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Difference}) {
    SCOPED_TRACE(static_cast<int>(op));
    const ExactMesh r = boolean_of(hollow, rod, op);
    EXPECT_TRUE(is_clean_solid(r));
    EXPECT_TRUE(exact_volume(r) == exact_volume(boolean_of(shell, rod, op)));
  }
}

// More parts than the labelling scans every piece for (it then asks a grid, and counts only the
// parts whose boxes hold a ray's start): twelve hollow cubes in a row (24 shells, each cavity a
// reversed cube), an island inside the first cavity, and a rod through two cavities and the gap
// between them. Every shell's winding number must still reach the cells inside the others.
TEST(Arrangement, ManyNestedAndSeparateShellsKeepTheirWindingNumbers) {
  Mesh row;
  for (int k = 0; k < 12; ++k) {
    const double x = 3.0 * k;
    append_mesh(row, axis_box({x, 0, 0}, {x + 2, 2, 2}));
    append_mesh(row, reversed(axis_box({x + 0.5, 0.5, 0.5}, {x + 1.5, 1.5, 1.5})));
  }
  append_mesh(row, axis_box({0.75, 0.75, 0.75}, {1.25, 1.25, 1.25}));  // the island: 0.125
  // x in [10, 10.5] and [12.5, 13] in cavities, [11, 12] between cubes: 2 x 0.25^2 = 0.125.
  const Mesh rod = axis_box({10, 0.875, 0.875}, {13, 1.125, 1.125});
  const ExactMesh united = boolean_of(row, rod, BooleanOp::Union);
  EXPECT_TRUE(is_clean_solid(united));
  EXPECT_TRUE(exact_volume(united) == ExactScalar(12 * 7.0 + 0.125 + 0.125));
  // The rod inside the walls: x in [10.5, 11] and [12, 12.5].
  const ExactMesh common = boolean_of(row, rod, BooleanOp::Intersection);
  EXPECT_TRUE(exact_volume(common) == ExactScalar(2 * 0.5 * 0.0625));
  // Nothing crosses: the self-union, made all the same, is the row.
  ExactMesh self(row);
  EXPECT_TRUE(fix_self_intersections(self, /*cancel_reversed_copies=*/true).self_union);
  EXPECT_TRUE(is_clean_solid(self));
  EXPECT_TRUE(exact_volume(self) == ExactScalar(12 * 7.0 + 0.125));
}

TEST(Arrangement, BackToBackSheetIsRemoved) {
  // A square sheet given twice, facing both ways, through a cube: winding number zero on both
  // sides, so nothing of it bounds the solid.
  const Mesh cube = axis_box({0, 0, 0}, {1, 1, 1});
  const Mesh sheet = Mesh::from_soup(meshpro::testing::soup_of(
      {{-0.5, -0.5, 0.5}, {1.5, -0.5, 0.5}, {1.5, 1.5, 0.5}, {-0.5, 1.5, 0.5}}, {{0, 1, 2, 3}}));
  // Built from the soup as given: the mesh builder would drop the second copy.
  const PolygonSoup file =
      meshpro::testing::joined(meshpro::testing::joined(cube.to_soup(), sheet.to_soup()), reversed(sheet).to_soup());
  ExactMesh u = exact_faces_as_given(file);
  const SelfIntersectionReport report = fix_self_intersections(u);
  EXPECT_TRUE(report.self_union);
  EXPECT_TRUE(is_clean_solid(u));
  EXPECT_EQ(exact_volume(u).to_double(), 1.0);
  const Mesh m = round_to_mesh(u, "test");
  for (Index v = 0; v < m.num_vertices(); ++v) {
    const Vec3& p = m.position(v);
    const bool on_cube = p.x == 0 || p.x == 1 || p.y == 0 || p.y == 1 || p.z == 0 || p.z == 1;
    EXPECT_TRUE(on_cube) << p.x << " " << p.y << " " << p.z;
  }
}

TEST(Arrangement, CoincidentCopiesMergedAgainstTheirNeighboursKeepTheirMeaning) {
  // A cube's top face given three times, the first copy reversed: the copies merge into one piece
  // facing down with winding change -1, which at each edge runs the same way as its neighbour and
  // cancels it. The labelling must not take that edge for a regular one (opposite pieces, the same
  // cell in front): the solid is still the cube.
  const Mesh cube = axis_box({0, 0, 0}, {1, 1, 1});
  const PolygonSoup cube_faces = cube.to_soup();
  PolygonSoup top;
  top.points = cube_faces.points;
  for (size_t f = 0; f < cube_faces.num_faces(); ++f) {
    bool on_top = true;
    for (Index k = cube_faces.face_offsets[f]; k < cube_faces.face_offsets[f + 1]; ++k)
      on_top = on_top && cube_faces.points[cube_faces.face_vertices[k]].z == 1;
    if (!on_top) continue;
    top.face_vertices.insert(top.face_vertices.end(), cube_faces.face_vertices.begin() + cube_faces.face_offsets[f],
                             cube_faces.face_vertices.begin() + cube_faces.face_offsets[f + 1]);
    top.close_face();
  }
  ASSERT_EQ(top.num_faces(), 1u);
  PolygonSoup reversed_top = top;
  std::reverse(reversed_top.face_vertices.begin(), reversed_top.face_vertices.end());
  using meshpro::testing::joined;
  ExactMesh u = exact_faces_as_given(joined(joined(reversed_top, cube_faces), top));
  const SelfIntersectionReport report = fix_self_intersections(u);
  EXPECT_TRUE(report.self_union);
  EXPECT_GE(report.arrangement.coplanar_groups, 1u);
  EXPECT_TRUE(is_clean_solid(u));
  EXPECT_TRUE(exact_volume(u) == ExactScalar(1));
}

TEST(Arrangement, SelfIntersectingOperandsMeanTheirSelfUnion) {
  const Mesh a = read_mesh(mesh_path("real/booleans/manifold_self_intersect/self_intersectA.obj"));
  const Mesh b = read_mesh(mesh_path("real/booleans/manifold_self_intersect/self_intersectB.obj"));
  ASSERT_GT(count_self_intersections(a), 0u);
  const ExactMesh clean_a = self_union(a), clean_b = self_union(b);
  EXPECT_TRUE(is_clean_solid(clean_a));
  for (BooleanOp op : {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Difference}) {
    SCOPED_TRACE(static_cast<int>(op));
    const ExactMesh r = boolean_of(a, b, op);
    EXPECT_TRUE(is_clean_solid(r));
    ExactMesh expected = clean_a;
    boolean(expected, clean_b, op);
    EXPECT_TRUE(exact_volume(r) == exact_volume(expected));
  }
}

}  // namespace
}  // namespace meshpro::exact
