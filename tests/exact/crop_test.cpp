// Exact cropping and capping: exact volumes, planes through vertices and edges, in-plane faces.
#include "exact/crop.h"

#include <gtest/gtest.h>

#include <array>
#include <unordered_set>
#include <utility>
#include <vector>

#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "exact/exact_mesh.h"
#include "exact/exact_mesh_impl.h"
#include "exact/rounding.h"
#include "exact/self_intersections.h"
#include "exact/volume.h"
#include "test_support.h"

namespace meshpro::exact {
namespace {
using meshpro::testing::is_valid;
using meshpro::testing::mesh_path;
using meshpro::testing::soup_of;

Mesh unit_cube() {
  return Mesh::from_soup(
      soup_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
              {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}));
}

ExactMesh cropped(const Mesh& m, double a, double b, double c, double d, bool cap, CropReport* report = nullptr) {
  ExactMesh e(m);
  e.free_of_self_intersections = true;
  crop(e, a, b, c, d, cap, report);
  return e;
}

void expect_valid_closed(const ExactMesh& e) {
  const Mesh m = round_to_mesh(e, "test");
  EXPECT_TRUE(is_valid(m));
  EXPECT_TRUE(m.is_closed());
  EXPECT_EQ(count_self_intersections(m), 0u);
}

TEST(Crop, CappedHalfCubeHasVolumeExactlyOneHalf) {
  CropReport report;
  const ExactMesh half = cropped(unit_cube(), 0, 0, 1, -0.5, true, &report);
  EXPECT_TRUE(exact_volume(half) == ExactScalar(0.5));
  EXPECT_EQ(report.clipped_faces, 4u);
  EXPECT_EQ(report.cap_loops, 1u);
  expect_valid_closed(half);
  // The quads crossing the plane stay quads; the cap is triangulated.
  EXPECT_EQ(half.num_faces(), 5u + report.cap_faces);
}

TEST(Crop, PlanesThroughVerticesAndEdgesStayValid) {
  // x = y through two vertical edges, x + y + z = 1.5 through no vertex, x + y = 1 through two
  // vertical edges the other way, and x + y + z = 1 through three vertices.
  const double planes[][4] = {{1, -1, 0, 0}, {1, 1, 1, -1.5}, {1, 1, 0, -1}, {-1, -1, -1, 1}, {1, 1, 1, -1}};
  for (const auto& p : planes) {
    SCOPED_TRACE(p[3]);
    const ExactMesh positive = cropped(unit_cube(), p[0], p[1], p[2], p[3], true);
    const ExactMesh negative = cropped(unit_cube(), -p[0], -p[1], -p[2], -p[3], true);
    expect_valid_closed(positive);
    expect_valid_closed(negative);
    EXPECT_TRUE(exact_volume(positive) + exact_volume(negative) == ExactScalar(1.0));
  }
}

TEST(Crop, FacesInThePlaneGoToExactlyOneSide) {
  CropReport up, down;
  const ExactMesh above = cropped(unit_cube(), 0, 0, 1, 0, false, &up);  // the bottom face is in the plane
  const ExactMesh below = cropped(unit_cube(), 0, 0, -1, 0, false, &down);
  EXPECT_EQ(up.in_plane_kept, 1u);  // it faces -z: it bounds the part above
  EXPECT_EQ(down.in_plane_kept, 0u);
  EXPECT_EQ(down.in_plane_dropped, 1u);
  EXPECT_EQ(above.num_faces(), 6u);
  EXPECT_EQ(below.num_faces(), 0u);
}

TEST(Crop, TorusCapHasAHole) {
  const Mesh ring = torus(24, 16, 1.0, 0.3, true);
  CropReport report;
  const ExactMesh half = cropped(ring, 0, 0, 1, 0, true, &report);
  EXPECT_EQ(report.cap_loops, 2u);  // the annulus: outer and inner circle
  expect_valid_closed(half);
  const ExactMesh other = cropped(ring, 0, 0, -1, 0, true);
  EXPECT_TRUE(exact_volume(half) + exact_volume(other) == ExactScalar(exact::exact_volume(ring)) ||
              std::abs((exact_volume(half) + exact_volume(other)).to_double() - exact::exact_volume(ring)) < 1e-15);
}

// The same crop on the double form (the mesh as given: exact points only where the plane cuts) and
// on the exact surface (every point exact), which the double form falls back to.
struct BothPaths {
  ExactMesh doubles, surface;
  CropReport doubles_report, surface_report;
};
BothPaths crop_both_ways(const ExactMesh& input, const std::vector<std::array<double, 4>>& planes, bool cap) {
  BothPaths both{input, input, {}, {}};
  both.surface.impl().surface();  // drops the double form
  both.surface.free_of_self_intersections = true;
  for (const auto& p : planes) {
    crop(both.doubles, p[0], p[1], p[2], p[3], cap, &both.doubles_report);
    crop(both.surface, p[0], p[1], p[2], p[3], cap, &both.surface_report);
  }
  return both;
}

TEST(Crop, TheDoubleFormConstructsPointsOnlyOnCrossedEdgesAndAgreesWithTheExactSurface) {
  const Mesh sphere = geodesic_sphere(16);
  const double a = 0.2, b = -0.3, c = 1, d = 0.1;
  size_t crossed_edges = 0;
  auto side = [&](const Vec3& p) { return a * p.x + b * p.y + c * p.z + d > 0; };
  for (size_t e = 0; e < sphere.num_edges(); ++e) {
    const Index h = Mesh::edge_halfedge(static_cast<Index>(e));
    crossed_edges += side(sphere.position(sphere.from_vertex(h))) != side(sphere.position(sphere.to_vertex(h)));
  }
  for (const bool cap : {false, true}) {
    SCOPED_TRACE(cap ? "-cropcap" : "-crop");
    const BothPaths both = crop_both_ways(ExactMesh(sphere), {{a, b, c, d}}, cap);
    const auto& form = both.doubles.impl().doubles;
    ASSERT_TRUE(form.has_value()) << "the double form was not kept";
    EXPECT_FALSE(both.surface.impl().doubles.has_value());
    EXPECT_EQ(form->exact_points.size(), crossed_edges);
    // Every other vertex is an input point, as it was.
    std::unordered_set<Vec3, Vec3Hash> input_points(sphere.positions().begin(), sphere.positions().end());
    size_t passed_through = 0;
    for (Index v = 0; v < form->mesh.num_vertices(); ++v) passed_through += input_points.count(form->mesh.position(v));
    EXPECT_EQ(passed_through + form->exact_points.size(), form->mesh.num_vertices());
    EXPECT_EQ(both.doubles.num_faces(), both.surface.num_faces());
    EXPECT_EQ(both.doubles_report.clipped_faces, both.surface_report.clipped_faces);
    EXPECT_EQ(both.doubles_report.cap_faces, both.surface_report.cap_faces);
    EXPECT_TRUE(exact_volume(both.doubles) == exact_volume(both.surface));
    const Mesh rounded = round_to_mesh(both.doubles, "test");
    EXPECT_TRUE(is_valid(rounded));
    EXPECT_EQ(rounded.is_closed(), cap);
    EXPECT_EQ(count_self_intersections(rounded), 0u);
    EXPECT_EQ(rounded.num_faces(), round_to_mesh(both.surface, "test").num_faces());
    ExactMesh taken = both.doubles;
    EXPECT_EQ(round_to_mesh(std::move(taken), "test").positions(), rounded.positions());
    EXPECT_EQ(taken.num_faces(), 0u);
  }
}

TEST(Crop, ConsecutiveCapsCutConstructedPointsExactly) {
  // The second plane crosses the first cap, whose points are constructed: still exact, still
  // the double form, and the same solid as the exact surface gives.
  const BothPaths both =
      crop_both_ways(ExactMesh(geodesic_sphere(12)), {{0.1, 0.2, 1, 0.05}, {1, -0.3, 0.2, 0.1}}, true);
  ASSERT_TRUE(both.doubles.impl().doubles.has_value());
  EXPECT_EQ(both.doubles_report.cap_loops, 1u);
  EXPECT_TRUE(exact_volume(both.doubles) == exact_volume(both.surface));
  EXPECT_GT(exact_volume(both.doubles).to_double(), 0.5);
  expect_valid_closed(both.doubles);
}

TEST(Crop, ACapIsMadeWhereTheMeshCrossesItselfOnlyAwayFromThePlane) {
  // Two cubes crossing in 0.75 <= z <= 1, capped at z = 0.5: the cut's loop is one square, the cap
  // closes it, and the crossings are the input's, no more.
  auto cube_at = [](const Vec3& o) {
    std::vector<Vec3> p;
    for (int k = 0; k < 8; ++k) p.push_back(o + Vec3{double(k & 1), double(k >> 1 & 1), double(k >> 2)});
    return p;
  };
  std::vector<Vec3> points = cube_at({0, 0, 0});
  const std::vector<Vec3> second = cube_at({0.5, 0.25, 0.75});
  points.insert(points.end(), second.begin(), second.end());
  std::vector<std::vector<uint32_t>> faces;
  for (uint32_t o : {0u, 8u})
    for (const auto& q : std::vector<std::vector<uint32_t>>{
             {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {1, 3, 7, 5}, {3, 2, 6, 7}, {2, 0, 4, 6}})
      faces.push_back({q[0] + o, q[1] + o, q[2] + o, q[3] + o});
  const Mesh crossing = Mesh::from_soup(soup_of(points, faces));
  const size_t input_crossings = count_self_intersections(crossing);
  ASSERT_GT(input_crossings, 0u);
  ExactMesh e(crossing);
  CropReport report;
  crop(e, 0, 0, 1, -0.5, true, &report);
  EXPECT_EQ(report.cap_loops, 1u);
  EXPECT_TRUE(exact_volume(e) == ExactScalar(1.5));
  const Mesh rounded = round_to_mesh(e, "test");
  EXPECT_TRUE(rounded.is_closed());
  EXPECT_EQ(count_self_intersections(rounded), input_crossings);
  // Through the crossings, the loops cross: refused, naming the way out.
  ExactMesh through(crossing);
  try {
    crop(through, 0, 0, 1, -0.9, true);
    ADD_FAILURE() << "a cap across crossing loops was made";
  } catch (const PreconditionError& error) {
    EXPECT_NE(std::string(error.what()).find("-fixintersections"), std::string::npos) << error.what();
  }
}

TEST(Crop, OpenMeshCropsButDoesNotCap) {
  const Mesh open = read_mesh(mesh_path("real/holes/hole_capsule.off"));
  ASSERT_FALSE(open.is_closed());
  EXPECT_GT(cropped(open, 0, 0, 1, 0, false).num_faces(), 0u);
  EXPECT_THROW(cropped(open, 0, 0, 1, 0, true), PreconditionError);
  EXPECT_THROW(cropped(unit_cube(), 0, 0, 0, 1, false), std::invalid_argument);
}

}  // namespace
}  // namespace meshpro::exact
