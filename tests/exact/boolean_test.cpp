// Exact booleans on near-degenerate inputs: every result closed, valid, free of self-intersections
// and outward-oriented after rounding, with the volume identities exact before rounding.
#include "exact/boolean.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_set>

#include "approx/analysis/winding_number.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/mesh/bounding_box.h"
#include "approx/mesh/mesh_append.h"
#include "approx/surfaces/primitive_shapes.h"
#include "approx/warps/translate_scale_rotate.h"
#include "exact/crop.h"
#include "exact/exact_mesh.h"
#include "exact/exact_mesh_impl.h"
#include "exact/exact_test_support.h"
#include "exact/rounding.h"
#include "exact/self_intersections.h"
#include "exact/volume.h"
#include "test_support.h"

namespace meshpro::exact {
namespace {
using meshpro::testing::is_valid;
using meshpro::testing::joined;
using meshpro::testing::mesh_path;
using meshpro::testing::reversed;
using meshpro::testing::soup_of;

Mesh box(const Vec3& lo, const Vec3& hi) { return axis_box(lo, hi); }
Mesh unit_cube() { return box({0, 0, 0}, {1, 1, 1}); }

Mesh rotated(Mesh m, double angle, const Vec3& center, const Vec3& axis) {
  rotate(m, angle, center, axis);
  return m;
}

// Moves every coordinate `ulps` representable doubles up.
Mesh nudged(Mesh m, int ulps) {
  for (Index v = 0; v < m.num_vertices(); ++v) {
    Vec3 p = m.position(v);
    for (int i = 0; i < ulps; ++i) {
      p.x = std::nextafter(p.x, INFINITY);
      p.y = std::nextafter(p.y, INFINITY);
      p.z = std::nextafter(p.z, INFINITY);
    }
    m.set_position(v, p);
  }
  return m;
}

using testing::compute;
using testing::solid;

// The checks every rounded result must pass.
::testing::AssertionResult is_valid_solid(const ExactMesh& result) {
  const Mesh m = round_to_mesh(result, "test");
  if (!is_valid(m)) return ::testing::AssertionFailure() << "invalid mesh";
  if (!m.is_closed()) return ::testing::AssertionFailure() << "not closed";
  const size_t crossings = count_self_intersections(m);
  if (crossings) return ::testing::AssertionFailure() << crossings << " self-intersections";
  if (m.num_faces() > 0 && !(exact_volume(m) > 0))
    return ::testing::AssertionFailure() << "not outward (volume " << exact_volume(m) << ")";
  return ::testing::AssertionSuccess();
}

// Union, intersection and both differences of a and b: each valid; vol(A u B) + vol(A n B) =
// vol(A) + vol(B) and vol(A - B) + vol(A n B) = vol(A) exactly, and to 1e-9 after rounding.
void check_pair_unguarded(const Mesh& mesh_a, const Mesh& mesh_b);
void check_pair(const Mesh& mesh_a, const Mesh& mesh_b) {
  try {
    check_pair_unguarded(mesh_a, mesh_b);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw: " << e.what();
  }
}
void check_pair_unguarded(const Mesh& mesh_a, const Mesh& mesh_b) {
  const ExactMesh a = solid(mesh_a), b = solid(mesh_b);
  const ExactMesh u = compute(a, b, BooleanOp::Union);
  const ExactMesh i = compute(a, b, BooleanOp::Intersection);
  const ExactMesh d = compute(a, b, BooleanOp::Difference);
  const ExactMesh e = compute(b, a, BooleanOp::Difference);
  for (const ExactMesh* r : {&u, &i, &d, &e}) EXPECT_TRUE(is_valid_solid(*r));
  const ExactScalar va = exact_volume(a), vb = exact_volume(b);
  EXPECT_TRUE(exact_volume(u) + exact_volume(i) == va + vb) << "union + intersection != A + B";
  EXPECT_TRUE(exact_volume(d) + exact_volume(i) == va) << "(A - B) + (A n B) != A";
  EXPECT_TRUE(exact_volume(e) + exact_volume(i) == vb) << "(B - A) + (A n B) != B";
  const double scale = va.to_double() + vb.to_double();
  const double ru = exact::exact_volume(round_to_mesh(u, "test")), ri = exact::exact_volume(round_to_mesh(i, "test"));
  const double rd = exact::exact_volume(round_to_mesh(d, "test"));
  EXPECT_NEAR(ru + ri, scale, 1e-9 * scale);
  EXPECT_NEAR(rd + ri, va.to_double(), 1e-9 * scale);
}

const Vec3 kAxes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

TEST(BooleanStress, CubeWithRotatedCopy) {
  for (double angle : {1e-9, 1e-12, 1e-15})
    for (const Vec3& axis : kAxes) {
      SCOPED_TRACE("angle " + std::to_string(angle) + " axis " + std::to_string(axis.x) + std::to_string(axis.y));
      check_pair(unit_cube(), rotated(unit_cube(), angle, {0.5, 0.5, 0.5}, axis));
    }
}

TEST(BooleanStress, CubeWithCopyTranslatedByUlps) {
  for (int ulps : {1, 2, 10}) {
    SCOPED_TRACE(ulps);
    check_pair(unit_cube(), nudged(unit_cube(), ulps));
  }
}

TEST(BooleanStress, CubesSharingAFaceAnEdgeAVertex) {
  for (const Vec3& offset : {Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{1, 1, 1}}) {
    SCOPED_TRACE(offset.x + offset.y + offset.z);
    Mesh b = unit_cube();
    translate(b, offset);
    check_pair(unit_cube(), b);
    const ExactMesh u = compute(solid(unit_cube()), solid(b), BooleanOp::Union);
    EXPECT_EQ(exact_volume(u).to_double(), 2.0);
  }
}

TEST(BooleanStress, EdgeContactIsReportedNonManifold) {
  Mesh b = unit_cube();
  translate(b, {1, 1, 0});
  ExactMesh r = solid(unit_cube());
  BooleanReport report;
  boolean(r, solid(b), BooleanOp::Union, &report);
  EXPECT_TRUE(report.non_manifold_result);
  EXPECT_GT(report.split_elements, 0u);
  EXPECT_TRUE(is_valid_solid(r));
}

TEST(BooleanStress, SphereWithItselfAndRotatedCopies) {
  const Mesh sphere = geodesic_sphere(6);
  check_pair(sphere, sphere);
  for (double angle : {0.1, 1e-9}) {
    SCOPED_TRACE(angle);
    check_pair(sphere, rotated(sphere, angle, {0, 0, 0}, {0.3, 0.5, 0.8}));
  }
}

TEST(BooleanStress, SphereWithCopyRotatedBelowRoundingIsValidOrRefused) {
  // Rotated by 1e-14 rad, every face nearly coincides with its copy; the exact results are right,
  // and rounding some of them leaves crossings no repair removes. Those must be refused (exit 3),
  // never written.
  const Mesh sphere = geodesic_sphere(6);
  const ExactMesh a = solid(sphere), b = solid(rotated(sphere, 1e-14, {0, 0, 0}, {0.3, 0.5, 0.8}));
  const ExactMesh u = compute(a, b, BooleanOp::Union), i = compute(a, b, BooleanOp::Intersection);
  EXPECT_TRUE(exact_volume(u) + exact_volume(i) == exact_volume(a) + exact_volume(b));
  for (BooleanOp op : {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Difference}) {
    const ExactMesh r = compute(a, b, op);
    try {
      EXPECT_TRUE(is_valid_solid(r));
    } catch (const PreconditionError& e) {
      EXPECT_NE(std::string(e.what()).find("rounding the exact result to double precision"), std::string::npos)
          << e.what();
    }
  }
}

TEST(BooleanStress, NestedAndTouchingFromInside) {
  check_pair(box({-1, -1, -1}, {2, 2, 2}), unit_cube());               // strictly inside
  check_pair(box({0, 0, 0}, {2, 2, 2}), unit_cube());                  // touching three faces from inside
  check_pair(box({-1, -1, 0}, {2, 2, 2}), box({0, 0, 0}, {1, 1, 1}));  // one face in the outer's face
  const ExactMesh u = compute(solid(box({-1, -1, -1}, {2, 2, 2})), solid(unit_cube()), BooleanOp::Difference);
  EXPECT_EQ(exact_volume(u).to_double(), 26.0);  // a hollow box: two shells
}

TEST(BooleanStress, ThinSlabCrossingABox) {
  for (double thickness : {1e-10, 1e-14}) {
    SCOPED_TRACE(thickness);
    check_pair(unit_cube(), box({-0.5, -0.5, 0.5}, {1.5, 1.5, 0.5 + thickness}));
    check_pair(unit_cube(),
               rotated(box({-0.5, -0.5, 0.5}, {1.5, 1.5, 0.5 + thickness}), 1e-7, {0.5, 0.5, 0.5}, {1, 1, 0}));
  }
}

TEST(BooleanStress, CoplanarOverlappingFaces) {
  check_pair(unit_cube(), box({0.5, 0, 0}, {1.5, 1, 1}));
  check_pair(unit_cube(), box({0.25, 0.25, 0}, {0.75, 0.75, 1}));  // a column through two faces
  check_pair(unit_cube(), box({0.5, 0.5, 0.5}, {1.5, 1.5, 1.5}));
}

TEST(BooleanStress, ChainOfTenBooleans) {
  ExactMesh r = solid(unit_cube());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> offset(-0.3, 0.3);
  for (int k = 0; k < 10; ++k) {
    Mesh b = rotated(box({0.2, 0.2, 0.2}, {0.8, 0.8, 1.3}), 0.2 * k, {0.5, 0.5, 0.5}, kAxes[k % 3]);
    translate(b, {offset(rng), offset(rng), offset(rng)});
    const ExactMesh before = r;
    const ExactMesh operand = solid(b);
    const BooleanOp op = k % 3 == 0 ? BooleanOp::Union : (k % 3 == 1 ? BooleanOp::Difference : BooleanOp::Intersection);
    boolean(r, operand, op);
    if (op == BooleanOp::Difference) {  // (R - B) + (R n B) = R, exactly
      EXPECT_TRUE(exact_volume(r) + exact_volume(compute(before, operand, BooleanOp::Intersection)) ==
                  exact_volume(before));
    }
  }
  EXPECT_TRUE(is_valid_solid(r));
}

TEST(BooleanStress, HundredRandomTinyRotationsAndOffsets) {
  std::mt19937_64 rng(426);
  std::uniform_int_distribution<int> exponent(-15, -6), ulps(0, 20), shape(0, 2);
  std::uniform_real_distribution<double> unit(-1, 1);
  const Mesh sphere = geodesic_sphere(3);
  for (int k = 0; k < 100; ++k) {
    SCOPED_TRACE(k);
    const int s = shape(rng);
    const Mesh a = s == 0 ? unit_cube() : (s == 1 ? sphere : box({0, 0, 0}, {1, 2, 0.5}));
    const Vec3 axis{unit(rng), unit(rng), unit(rng)};
    const double angle = unit(rng) * std::pow(10.0, exponent(rng));
    Mesh b = nudged(rotated(a, angle, {0.5, 0.5, 0.5}, axis), ulps(rng));
    if (k % 4 == 1) translate(b, {std::pow(10.0, exponent(rng)), 0, 0});
    if (k % 4 == 2) translate(b, {0.5, 0, 0});  // overlapping, nearly coplanar side faces
    check_pair(a, b);
  }
}

// A - A, A n A, A u A for the shipped real solids the exact path accepts.
TEST(BooleanReal, IdentitiesOnRealMeshes) {
  for (const char* path : {"real/clean/spot.obj", "real/clean/bob_small.ply", "real/booleans/ballA_ballB/ballA.off",
                           "real/booleans/manifold_offset34/Offset3.obj", "real/booleans/mcut_042/src-mesh042.off",
                           "real/booleans/cgal_coplanar_cube/coplanar_with_cube2.off"}) {
    SCOPED_TRACE(path);
    const ExactMesh a = solid(read_mesh(mesh_path(path)));
    const ExactScalar va = exact_volume(a);
    EXPECT_TRUE(exact_volume(compute(a, a, BooleanOp::Union)) == va);
    EXPECT_TRUE(exact_volume(compute(a, a, BooleanOp::Intersection)) == va);
    EXPECT_EQ(compute(a, a, BooleanOp::Difference).num_faces(), 0u);
    EXPECT_TRUE(is_valid_solid(compute(a, a, BooleanOp::Union)));
  }
}

TEST(BooleanReal, ShippedPairs) {
  const char* pairs[][2] = {
      {"real/booleans/ballA_ballB/ballA.off", "real/booleans/ballA_ballB/ballB.off"},
      {"real/booleans/manifold_offset34/Offset3.obj", "real/booleans/manifold_offset34/Offset4.obj"},
      {"real/booleans/manifold_havocglass8/Havocglass8_left.obj",
       "real/booleans/manifold_havocglass8/Havocglass8_right.obj"},
      {"real/booleans/mcut_042/src-mesh042.off", "real/booleans/mcut_042/cut-mesh042.off"},
      {"real/booleans/mcut_052/src-mesh052.off", "real/booleans/mcut_052/cut-mesh052.off"},
      {"real/booleans/mcut_057/src-mesh057.off", "real/booleans/mcut_057/cut-mesh057.off"}};
  for (const auto& pair : pairs) {
    SCOPED_TRACE(pair[0]);
    check_pair(read_mesh(mesh_path(pair[0])), read_mesh(mesh_path(pair[1])));
  }
  for (const char* other : {"coplanar_with_cube", "coplanar_with_cube2", "coplanar_with_cube4", "cube_on_cube_corner",
                            "cube_on_cube_edge"}) {
    SCOPED_TRACE(other);
    check_pair(read_mesh(mesh_path("real/booleans/cgal_coplanar_cube/cube.off")),
               read_mesh(mesh_path(std::string("real/booleans/cgal_coplanar_cube/") + other + ".off")));
  }
}

TEST(BooleanReal, EdgeTangentDifferenceIsPinchedAlongTheEdge) {
  // cube - B, where B's roof ridge lies in the cube's top face: the true result is pinched along
  // the ridge, four faces meeting there. Paired radially, each face with its neighbour across the
  // inside, it is a closed mesh with the ridge's vertices duplicated, and the volume identities
  // hold exactly.
  const Mesh cube = read_mesh(mesh_path("real/booleans/cgal_coplanar_cube/cube.off"));
  const Mesh house = read_mesh(mesh_path("real/booleans/cgal_coplanar_cube/edge_tangent_to_cube.off"));
  check_pair(cube, house);
  const ExactMesh a = solid(cube), b = solid(house);
  ExactMesh d = a;
  BooleanReport report;
  boolean(d, b, BooleanOp::Difference, &report);
  EXPECT_TRUE(report.non_manifold_result);
  EXPECT_GT(report.split_elements, 0u);
  const Mesh rounded = round_to_mesh(d, "subtract");
  EXPECT_TRUE(rounded.is_closed());
  EXPECT_EQ(count_self_intersections(rounded), 0u);
}

TEST(BooleanPreconditions, RefusesOpenOperandsAndTakesSelfIntersectingOnes) {
  Mesh open = read_mesh(mesh_path("real/holes/hole_capsule.off"));
  ASSERT_FALSE(open.is_closed());
  ExactMesh e(open);
  try {
    prepare_solid(e, "-union", "capsule.off");
    FAIL() << "accepted an open operand";
  } catch (const PreconditionError& error) {
    EXPECT_NE(std::string(error.what()).find("-union: capsule.off is not closed"), std::string::npos) << error.what();
  }
  // Closed in the winding sense but crossing itself: accepted, as it has one meaning.
  ExactMesh crossing(read_mesh(mesh_path("real/booleans/manifold_self_intersect/self_intersectA.obj")));
  EXPECT_NO_THROW(prepare_solid(crossing, "-union", "A"));
}

TEST(BooleanDoubleForm, TheUnionOfTwoSpheresKeepsTheirPointsAsDoublesAndMakesPointsOnlyWhereTheyCross) {
  const Mesh a = geodesic_sphere(8), b = geodesic_sphere(8, 1.0, {0.6, 0.2, 0.1});
  // A closed, outward triangle mesh is a solid as it is: nothing made exact to check it.
  ExactMesh u = solid(a);
  EXPECT_TRUE(u.impl().doubles.has_value());
  BooleanReport report;
  boolean(u, solid(b), BooleanOp::Union, &report);
  const auto& form = u.impl().doubles;
  ASSERT_TRUE(form.has_value()) << "a closed manifold union was not kept in the double form";
  EXPECT_GT(form->exact_points.size(), 0u);
  EXPECT_LE(form->exact_points.size(), report.arrangement.constructed_points);
  // Every input point outside the other sphere is in the union as its doubles, none made exact.
  const WindingNumber inside_a(a), inside_b(b);
  size_t outside_the_other = 0;
  for (const Vec3& p : a.positions()) outside_the_other += inside_b(p) < 0.5;
  for (const Vec3& p : b.positions()) outside_the_other += inside_a(p) < 0.5;
  std::unordered_set<Vec3, Vec3Hash> inputs(a.positions().begin(), a.positions().end());
  inputs.insert(b.positions().begin(), b.positions().end());
  size_t from_inputs = 0;
  for (Index v = 0; v < form->mesh.num_vertices(); ++v) from_inputs += inputs.count(form->mesh.position(v));
  EXPECT_EQ(from_inputs, outside_the_other);
  for (const auto& [v, p] : form->exact_points) EXPECT_EQ(inputs.count(form->mesh.position(v)), 0u);
  EXPECT_TRUE(is_valid_solid(u));
  check_pair(a, b);  // the volume identities, exactly
}

// The mesh with each face fanned from its first corner.
Mesh fanned(const Mesh& m) {
  const PolygonSoup s = m.to_soup();
  PolygonSoup t;
  t.points = s.points;
  t.face_offsets = {0};
  for (size_t f = 0; f < s.num_faces(); ++f)
    for (uint32_t k = s.face_offsets[f] + 1; k + 1 < s.face_offsets[f + 1]; ++k) {
      for (uint32_t corner : {s.face_offsets[f], k, k + 1}) t.face_vertices.push_back(s.face_vertices[corner]);
      t.face_offsets.push_back(static_cast<uint32_t>(t.face_vertices.size()));
    }
  return Mesh::from_soup(t);
}

// The arrangement reads a double form as it is; from the exact surface of the same operands it
// must build the same solid: the same counts, the same exact volume.
TEST(BooleanDoubleForm, ReadingTheDoubleFormGivesWhatTheExactSurfaceGives) {
  ExactMesh cropped(geodesic_sphere(6));
  crop(cropped, 0.3, 0.2, 1, 0.1, /*cap=*/true);
  ASSERT_TRUE(cropped.impl().doubles.has_value());
  ASSERT_GT(cropped.impl().doubles->exact_points.size(), 0u);  // its cap's rim was constructed
  const std::pair<ExactMesh, ExactMesh> pairs[] = {
      {solid(geodesic_sphere(6)), solid(geodesic_sphere(6, 1.0, {0.6, 0.2, 0.1}))},
      {solid(fanned(unit_cube())), solid(fanned(box({1, 0, 0}, {2, 1, 1})))},              // a shared face
      {solid(fanned(unit_cube())), solid(fanned(box({0.5, 0.5, 0.5}, {1.5, 1.5, 1.5})))},  // coplanar overlaps
      {cropped, solid(geodesic_sphere(6, 0.8, {0.5, 0, 0}))},  // constructed points read exactly
  };
  for (const auto& [a, b] : pairs)
    for (BooleanOp op : {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Difference}) {
      ExactMesh from_doubles = a, from_surface = a;
      ExactMesh b_surface = b;
      ASSERT_TRUE(from_doubles.impl().doubles.has_value());
      // The exact surfaces, fanned as the double form's reading fans (prepare_solid does the same).
      fan_triangulate(from_surface.impl().surface());  // drops the double form
      fan_triangulate(b_surface.impl().surface());
      ASSERT_FALSE(from_surface.impl().doubles.has_value());
      BooleanReport doubles_report, surface_report;
      boolean(from_doubles, b, op, &doubles_report);
      boolean(from_surface, b_surface, op, &surface_report);
      EXPECT_EQ(doubles_report.arrangement.cut_faces, surface_report.arrangement.cut_faces);
      EXPECT_EQ(doubles_report.arrangement.constructed_points, surface_report.arrangement.constructed_points);
      EXPECT_EQ(doubles_report.arrangement.coplanar_groups, surface_report.arrangement.coplanar_groups);
      EXPECT_EQ(from_doubles.num_faces(), from_surface.num_faces());
      EXPECT_TRUE(exact_volume(from_doubles) == exact_volume(from_surface));
      EXPECT_TRUE(is_valid_solid(from_doubles));
    }
}

// Solids of doubles are read where they are: the result equals the boolean of prepared copies,
// exactly, and the inputs are left as they were.
TEST(BooleanDoubleForm, BooleanOfDoublesReadInPlaceGivesWhatTheCopiesGive) {
  const std::pair<Mesh, Mesh> pairs[] = {
      {geodesic_sphere(6), geodesic_sphere(6, 1.0, {0.6, 0.2, 0.1})},
      {fanned(unit_cube()), fanned(box({0.5, 0.5, 0.5}, {1.5, 1.5, 1.5}))},  // coplanar overlaps
  };
  for (const auto& [a, b] : pairs) {
    ASSERT_TRUE(is_closed_outward_triangle_mesh(a));
    ASSERT_TRUE(is_closed_outward_triangle_mesh(b));
    const std::vector<Vec3> a_before = a.positions(), b_before = b.positions();
    for (BooleanOp op : {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Difference}) {
      BooleanReport in_place_report, copied_report;
      const ExactMesh in_place = boolean_of_doubles(a, b, op, &in_place_report);
      ExactMesh copied(a), other(b);
      SolidOperand first{&copied, "a"}, second{&other, "b"};
      checked_boolean(first, second, op, &copied_report);
      EXPECT_TRUE(in_place.impl().doubles.has_value());
      EXPECT_EQ(in_place_report.arrangement.cut_faces, copied_report.arrangement.cut_faces);
      EXPECT_EQ(in_place_report.arrangement.constructed_points, copied_report.arrangement.constructed_points);
      EXPECT_EQ(in_place.num_faces(), copied.num_faces());
      EXPECT_TRUE(exact_volume(in_place) == exact_volume(copied));
      EXPECT_TRUE(in_place.free_of_self_intersections);
      EXPECT_TRUE(is_valid_solid(in_place));
    }
    EXPECT_EQ(a.positions(), a_before);
    EXPECT_EQ(b.positions(), b_before);
  }
}

TEST(BooleanDoubleForm, OnlyClosedOutwardTriangleMeshesAreReadAsTheyAre) {
  EXPECT_TRUE(is_closed_outward_triangle_mesh(geodesic_sphere(4)));
  EXPECT_TRUE(is_closed_outward_triangle_mesh(Mesh()));
  EXPECT_FALSE(is_closed_outward_triangle_mesh(unit_cube()));  // quads
  EXPECT_FALSE(is_closed_outward_triangle_mesh(reversed(geodesic_sphere(4))));
  PolygonSoup open = geodesic_sphere(4).to_soup();
  open.face_vertices.resize(open.face_offsets[open.num_faces() - 1]);
  open.face_offsets.pop_back();
  EXPECT_FALSE(is_closed_outward_triangle_mesh(Mesh::from_soup(open)));
}

TEST(BooleanPreconditions, InsideOutOperandIsReoriented) {
  ExactMesh e(reversed(unit_cube()));
  size_t turned = 0;
  prepare_solid(e, "-union", "inverted", &turned);
  EXPECT_EQ(turned, 1u);
  EXPECT_EQ(exact_volume(e).to_double(), 1.0);
}

// Shells are oriented by nesting: a group of shells whose boxes overlap (one with those inside it)
// that faces in overall is turned, and a shell apart from the others is a group of its own.
TEST(ShellOrientation, AnInsideOutShellApartFromTheOthersIsTurnedOutwards) {
  // A unit cube and, apart from it, an inside-out unit cube (volume 0 in all), united with a box
  // that half overlaps the first: Manifold's answer, not the first cube and the box alone.
  const Mesh two = joined(unit_cube(), reversed(box({3, 0, 0}, {4, 1, 1})));
  EXPECT_FALSE(is_closed_outward_triangle_mesh(joined(geodesic_sphere(3), reversed(box({3, 0, 0}, {4, 1, 1})))));
  ExactMesh a(two);
  size_t turned = 0;
  prepare_solid(a, "-union", "two cubes", &turned);
  EXPECT_EQ(turned, 1u);
  EXPECT_EQ(exact_volume(a).to_double(), 2.0);
  const ExactMesh u = compute(a, solid(box({0.5, 0, 0}, {1.5, 1, 0.5})), BooleanOp::Union);
  EXPECT_TRUE(is_valid_solid(u));
  EXPECT_EQ(exact_volume(u).to_double(), 2.25);
}

TEST(ShellOrientation, AReversedShellInsideAnOutwardOneIsACavity) {
  const Mesh hollow = joined(box({0, 0, 0}, {3, 3, 3}), reversed(box({1, 1, 1}, {2, 2, 2})));
  EXPECT_EQ(exact_volume(solid(hollow)).to_double(), 26.0);
  // Inside out as a whole, it is turned into the same ball with its cavity.
  size_t turned = 0;
  ExactMesh inside_out(reversed(hollow));
  prepare_solid(inside_out, "-union", "inside out", &turned);
  EXPECT_EQ(turned, 2u);
  EXPECT_EQ(exact_volume(inside_out).to_double(), 26.0);
  // A same-orientation shell inside adds nothing.
  EXPECT_EQ(exact_volume(compute(solid(joined(box({0, 0, 0}, {3, 3, 3}), box({1, 1, 1}, {2, 2, 2}))),
                                 solid(box({5, 0, 0}, {6, 1, 1})), BooleanOp::Union))
                .to_double(),
            28.0);
}

// checked_boolean prepares both operands, in order, then runs the boolean.
struct CheckedCase {
  Mesh first, second;
  ExactMesh x, y;
  SolidOperand a, b;
  CheckedCase(Mesh f, Mesh s)
      : first(std::move(f)), second(std::move(s)), x(first), y(second), a{&x, "A"}, b{&y, "B"} {}
};

TEST(CheckedBoolean, AgreesWithPrepareThenBoolean) {
  CheckedCase c(unit_cube(), rotated(unit_cube(), 0.4, {0.5, 0.5, 0.5}, {1, 1, 0}));
  checked_boolean(c.a, c.b, BooleanOp::Union);
  EXPECT_TRUE(c.x.free_of_self_intersections);
  const ExactMesh expected =
      compute(solid(unit_cube()), solid(rotated(unit_cube(), 0.4, {0.5, 0.5, 0.5}, {1, 1, 0})), BooleanOp::Union);
  EXPECT_EQ(exact_volume(c.x), exact_volume(expected));
  EXPECT_EQ(c.x.num_faces(), expected.num_faces());
}

TEST(CheckedBoolean, TheFirstOpenOperandIsNamed) {
  Mesh open = unit_cube();
  PolygonSoup s = open.to_soup();
  s.face_offsets.pop_back();  // drop the last face
  s.face_vertices.resize(s.face_offsets.back());
  Mesh first = unit_cube();
  PolygonSoup t = first.to_soup();
  t.face_offsets.pop_back();
  t.face_vertices.resize(t.face_offsets.back());
  CheckedCase c(Mesh::from_soup(t), Mesh::from_soup(s));
  try {
    checked_boolean(c.a, c.b, BooleanOp::Intersection);
    FAIL() << "accepted an open operand";
  } catch (const PreconditionError& error) {
    EXPECT_NE(std::string(error.what()).find("-intersect: A is not closed"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace meshpro::exact
