// The voxel path: volumes against the lens formula and the exact path, broken operands, offsets,
// and the memory ceiling. Agreement with exact results on real pairs: exact_agreement_test.cpp.
#include "voxel/level_set_operations.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "approx/analysis/components.h"
#include "approx/analysis/mesh_report.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "approx/warps/translate_scale_rotate.h"
#include "exact/boolean.h"
#include "exact/exact_mesh.h"
#include "exact/rounding.h"
#include "test_support.h"
#include "voxel_test_support.h"

namespace meshpro {
namespace {

using namespace voxel_testing;

constexpr double kPi = 3.14159265358979323846;

// Two unit balls whose centres are d apart: union, intersection (the lens) and difference.
struct BallPair {
  double union_volume, lens, difference;
};
BallPair balls_at(double d) {
  const double ball = 4.0 / 3.0 * kPi, lens = kPi / 12 * (4 + d) * (2 - d) * (2 - d);
  return {2 * ball - lens, lens, ball - lens};
}

double exact_boolean_volume(const Mesh& a, const Mesh& b, BooleanOp op) {
  exact::ExactMesh x(a), y(b);
  exact::prepare_solid(x, "-test", "a");
  exact::prepare_solid(y, "-test", "b");
  exact::boolean(x, y, op);
  return exact::exact_volume(x).to_double();
}

TEST(VoxelBoolean, SphereBooleansMatchTheLensFormulaAtTheDefaultVoxelSize) {
  const Mesh a = geodesic_sphere(64), b = geodesic_sphere(64, 1.0, {1, 0, 0});
  const BallPair expected = balls_at(1);
  const double h = default_voxel(a);
  const double expected_volume[] = {expected.union_volume, expected.lens, expected.difference};
  int k = 0;
  for (BooleanOp op : {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Difference}) {
    const Mesh r = voxel::voxel_boolean(a, b, op, settings(h));
    EXPECT_TRUE(is_valid_solid(r));
    EXPECT_LT(std::abs(volume(r) - expected_volume[k]) / expected_volume[k], 0.005) << "operation " << k;
    ++k;
  }
}

TEST(VoxelBoolean, VolumeErrorDecreasesAsTheVoxelSizeHalves) {
  const Mesh a = geodesic_sphere(64), b = geodesic_sphere(64, 1.0, {1, 0, 0});
  const BallPair expected = balls_at(1);
  double previous_union = INFINITY, previous_lens = INFINITY;
  for (double h : {0.16, 0.08, 0.04}) {
    const double union_error =
        std::abs(volume(voxel::voxel_boolean(a, b, BooleanOp::Union, settings(h))) - expected.union_volume);
    const double lens_error =
        std::abs(volume(voxel::voxel_boolean(a, b, BooleanOp::Intersection, settings(h))) - expected.lens);
    EXPECT_LT(union_error, previous_union) << "h = " << h;
    EXPECT_LT(lens_error, previous_lens) << "h = " << h;
    previous_union = union_error;
    previous_lens = lens_error;
  }
}

using testing::sphere_with_hole;

TEST(VoxelBoolean, SphereWithATwoVoxelHoleUnitesWithABox) {
  const Mesh sphere = geodesic_sphere(48);
  const double h = default_voxel(sphere);
  const Mesh holed = sphere_with_hole(48, 2 * h);
  ASSERT_FALSE(holed.is_closed());
  Mesh box = box_grid(2, {1, 1, 1});
  translate(box, {0.5, -0.5, -0.5});
  const Mesh r = voxel::voxel_boolean(holed, box, BooleanOp::Union, settings(h));
  EXPECT_TRUE(is_valid_solid(r));
  const double expected = exact_boolean_volume(sphere, box, BooleanOp::Union);
  EXPECT_LT(std::abs(volume(r) - expected), 0.01 * expected);
}

TEST(VoxelRemesh, CavityBehindANeckNarrowerThanTwoVoxelsStaysHollow) {
  // A unit cube hollowed by a cube of side 0.5, open to the outside by a square channel 1.5
  // voxels wide. OpenVDB's flood from the outside cannot pass the channel and filled the cavity
  // (14% too much volume); the winding number finds the cavity's air, and the tiles inside it follow.
  const double h = 0.02, neck = 1.5 * h;
  Mesh cavity = box_grid(2, {0.5, 0.5, 0.5}), channel = box_grid(2, {neck, neck, 0.5});
  translate(cavity, {0.25, 0.25, 0.25});
  translate(channel, {0.5 - neck / 2, 0.5 - neck / 2, 0.7});
  exact::ExactMesh solid(box_grid(2)), air(cavity), channel_air(channel);
  exact::prepare_solid(solid, "-test", "cube");
  exact::prepare_solid(air, "-test", "cavity");
  exact::prepare_solid(channel_air, "-test", "channel");
  exact::boolean(air, channel_air, BooleanOp::Union);
  exact::boolean(solid, air, BooleanOp::Difference);
  const Mesh hollow = exact::round_to_mesh(solid, "test");
  const double expected = 1 - 0.125 - neck * neck * 0.25;  // the channel runs 0.25 through the wall
  ASSERT_NEAR(volume(hollow), expected, 1e-12);
  voxel::VoxelReport report;
  const Mesh remeshed = voxel::voxel_remesh(hollow, settings(h), &report);
  EXPECT_TRUE(is_valid_solid(remeshed));
  EXPECT_GT(report.resigned_voxels, 0u);
  EXPECT_EQ(count_components(remeshed), 1u);  // no core left floating in the cavity
  EXPECT_LT(std::abs(volume(remeshed) - expected), 0.01 * expected) << volume(remeshed);
}

using testing::unstitched_cube;

TEST(VoxelBoolean, CubeOfSixUnstitchedFacesWithGapsUnitesWithABox) {
  const Mesh cube = unstitched_cube(0.003);
  ASSERT_EQ(count_components(cube), 6u);
  Mesh box = box_grid(2, {1, 1, 1});
  translate(box, {0.5, 0.25, 0.25});
  const double h = default_voxel(cube);
  const Mesh r = voxel::voxel_boolean(cube, box, BooleanOp::Union, settings(h));
  EXPECT_TRUE(is_valid_solid(r));
  const double expected = exact_boolean_volume(box_grid(2, {1, 1, 1}), box, BooleanOp::Union);
  EXPECT_LT(std::abs(volume(r) - expected), 0.01 * expected);
}

TEST(VoxelBoolean, SelfIntersectingAndOverlappingShellsCountOnce) {
  // Two overlapping spheres in one mesh, not united: closed, two shells, crossing each other.
  PolygonSoup soup = geodesic_sphere(48).to_soup();
  const PolygonSoup second = geodesic_sphere(48, 1.0, {1, 0, 0}).to_soup();
  const uint32_t offset = static_cast<uint32_t>(soup.points.size());
  soup.points.insert(soup.points.end(), second.points.begin(), second.points.end());
  for (size_t f = 0; f < second.num_faces(); ++f) {
    for (uint32_t k = second.face_offsets[f]; k < second.face_offsets[f + 1]; ++k)
      soup.face_vertices.push_back(second.face_vertices[k] + offset);
    soup.close_face();
  }
  const Mesh shells = Mesh::from_soup(soup);
  ASSERT_GT(exact::count_self_intersections(shells), 0u);
  const Mesh remeshed = voxel::voxel_remesh(shells, settings(default_voxel(shells)));
  EXPECT_TRUE(is_valid_solid(remeshed));
  EXPECT_EQ(count_components(remeshed), 1u);
  EXPECT_LT(std::abs(volume(remeshed) - balls_at(1).union_volume), 0.005 * balls_at(1).union_volume);
}

TEST(VoxelRemesh, ClosesABrokenScanIntoAWatertightCopy) {
  const Mesh holed = sphere_with_hole(48, 0.03);
  const Mesh r = voxel::voxel_remesh(holed, settings(0.02));
  EXPECT_TRUE(is_valid_solid(r));
  EXPECT_EQ(count_components(r), 1u);
  EXPECT_NEAR(volume(r), 4.0 / 3.0 * kPi, 0.005 * 4.0 / 3.0 * kPi);
}

TEST(VoxelRemesh, TrianglesOnRequestAndAdaptivityKeepTheSolid) {
  const Mesh sphere = geodesic_sphere(32);
  voxel::VoxelSettings s = settings(0.02);
  const Mesh quads = voxel::voxel_remesh(sphere, s);
  s.triangulate = true;
  const Mesh triangles = voxel::voxel_remesh(sphere, s);
  EXPECT_EQ(report_mesh(quads).faces_by_degree.count(3), 0u);
  EXPECT_EQ(report_mesh(triangles).faces_by_degree.size(), 1u);
  EXPECT_EQ(triangles.num_faces(), 2 * quads.num_faces());
  EXPECT_NEAR(volume(triangles), volume(quads), 1e-3 * volume(quads));
  s.triangulate = false;
  s.adaptivity = 0.1;
  const Mesh adaptive = voxel::voxel_remesh(sphere, s);
  EXPECT_LT(adaptive.num_faces(), quads.num_faces() / 2);
  EXPECT_TRUE(testing::is_valid(adaptive));
  EXPECT_TRUE(adaptive.is_closed());
  EXPECT_NEAR(volume(adaptive), volume(quads), 0.02 * volume(quads));
}

TEST(VoxelOffset, GrownCubeHasTheMinkowskiVolume) {
  const Mesh cube = box_grid(4, {1, 1, 1});
  for (double d : {0.05, 0.1}) {
    const Mesh grown = voxel::offset_solid(cube, d, settings(0.01));
    EXPECT_TRUE(is_valid_solid(grown)) << d;
    // Cube + ball of radius d: the cube, six slabs, twelve quarter cylinders, eight ball octants.
    const double expected = 1 + 6 * d + 3 * kPi * d * d + 4.0 / 3.0 * kPi * d * d * d;
    EXPECT_LT(std::abs(volume(grown) - expected), 0.005 * expected) << d;
  }
}

TEST(VoxelOffset, ShrunkSphereHasTheSmallerRadius) {
  const Mesh sphere = geodesic_sphere(48);
  const Mesh shrunk = voxel::offset_solid(sphere, -0.2, settings(0.02));
  EXPECT_TRUE(is_valid_solid(shrunk));
  const double expected = 4.0 / 3.0 * kPi * 0.8 * 0.8 * 0.8;
  EXPECT_LT(std::abs(volume(shrunk) - expected), 0.005 * expected);
  EXPECT_EQ(voxel::offset_solid(sphere, -1.5, settings(0.05)).num_faces(), 0u);  // shrunk away
}

TEST(VoxelBoolean, RefusesAVoxelSizeThatWouldExhaustMemoryBeforeAnyWork) {
  const Mesh a = geodesic_sphere(8), b = geodesic_sphere(8, 1.0, {1, 0, 0});
  try {
    voxel::voxel_boolean(a, b, BooleanOp::Union, settings(1e-5));
    FAIL() << "expected a refusal";
  } catch (const PreconditionError& e) {
    EXPECT_NE(std::string(e.what()).find("more than the"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-voxelsize"), std::string::npos) << e.what();
  }
  EXPECT_THROW(voxel::voxel_remesh(a, settings(0)), PreconditionError);
  EXPECT_THROW(voxel::voxel_remesh(a, settings(-1)), PreconditionError);
}

using testing::meshpro_peak_bytes;

// The memory ceiling refuses what its estimate says will not fit, so the estimate must bound the
// real peak (or a run it let through could be killed) without being so loose that it refuses runs
// that fit. Measured on the largest default case the tests afford, two 200k-face spheres at the
// default voxel size, and at half that size, each against the same run at a voxel size too coarse
// to cost anything. At the default size the grids are small beside the meshes, and the difference
// of two peaks swings with how many malloc arenas the threads happened to open (18 to 27 MB seen),
// so the estimate's looseness is judged at half the size, where the grids dominate.
TEST(VoxelBoolean, MemoryEstimateBoundsThePeakOfALargeDefaultCase) {
#ifdef MESHPRO_SANITIZED
  GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine inflate the peak being measured";
#endif
  const Mesh a = geodesic_sphere(100), b = geodesic_sphere(100, 1.0, {0.6, 0.2, 0.1});
  const std::string path_a = ::testing::TempDir() + "meshpro_peak_a.ply",
                    path_b = ::testing::TempDir() + "meshpro_peak_b.ply";
  write_mesh(a, path_a);
  write_mesh(b, path_b);
  const auto union_peak = [&](double voxel_size) {
    return meshpro_peak_bytes(
        {path_a, "/dev/null", "-boolean", "voxel", "-voxelsize", std::to_string(voxel_size), "-union", path_b});
  };
  const auto estimate = [&](double h) {
    return voxel::estimated_level_set_bytes(a, h, 6) + voxel::estimated_level_set_bytes(b, h, 6);
  };
  const double coarse = union_peak(0.5);
  ASSERT_GT(coarse, 0);
  const double h = default_voxel(a);
  for (const double relative_size : {kDefaultRelativeVoxel, kDefaultRelativeVoxel / 2}) {
    const double fine = union_peak(relative_size);
    ASSERT_GT(fine, 0);
    const double peak = fine - coarse;
    const double estimated = estimate(h * relative_size / kDefaultRelativeVoxel);
    std::printf(
        "voxel union of 2 x 200k faces at voxel size %g x radius: peak %.0f MB above reading, estimate %.0f MB\n",
        relative_size, peak / 1e6, estimated / 1e6);
    EXPECT_LT(peak, estimated);
    if (relative_size < kDefaultRelativeVoxel) {
      EXPECT_LT(estimated, 3 * peak);
    }
  }
}

}  // namespace
}  // namespace meshpro
