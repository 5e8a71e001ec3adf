// Exact cropping and capping: exact volumes, planes through vertices and edges, in-plane faces.
#include "exact/crop.h"

#include <gtest/gtest.h>

#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "exact/exact_mesh.h"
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

TEST(Crop, OpenMeshCropsButDoesNotCap) {
  const Mesh open = read_mesh(mesh_path("real/holes/hole_capsule.off"));
  ASSERT_FALSE(open.is_closed());
  EXPECT_GT(cropped(open, 0, 0, 1, 0, false).num_faces(), 0u);
  EXPECT_THROW(cropped(open, 0, 0, 1, 0, true), PreconditionError);
  EXPECT_THROW(cropped(unit_cube(), 0, 0, 0, 1, false), std::invalid_argument);
}

}  // namespace
}  // namespace meshpro::exact
