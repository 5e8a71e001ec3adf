#include <gtest/gtest.h>

#include <cmath>

#include "approx/analysis.h"
#include "approx/errors.h"
#include "approx/io.h"
#include "approx/primitives.h"
#include "test_support.h"
#include "voxel/level_set.h"

namespace meshpro {
namespace {

constexpr double kPi = 3.14159265358979323846;

double level_set_volume(const Mesh& mesh, double voxel_size) {
  voxel::LevelSetOptions options;
  options.voxel_size = voxel_size;
  return voxel::LevelSet(mesh, options).volume();
}

TEST(LevelSet, UnitCubeVolumeWithinOnePercent) {
  voxel::LevelSetOptions options;
  options.voxel_size = 0.02;
  const voxel::LevelSet cube(read_mesh(testing::mesh_path("cos426/cube.off")), options);
  EXPECT_NEAR(cube.volume(), 1.0, 0.01);
  EXPECT_GT(cube.active_voxels(), 0u);
  EXPECT_EQ(cube.signing(), voxel::Signing::FloodFill);
}

TEST(LevelSet, SphereVolumeConvergesAsVoxelsShrink) {
  const Mesh sphere = geodesic_sphere(32);
  const double exact = 4.0 / 3.0 * kPi;
  const double coarse = std::abs(level_set_volume(sphere, 0.1) - exact);
  const double fine = std::abs(level_set_volume(sphere, 0.025) - exact);
  EXPECT_LT(fine, 0.01 * exact);
  EXPECT_LT(fine, coarse);
}

TEST(LevelSet, PolygonFacesAreRasterizedToo) {
  // The dodecahedron's pentagons are fanned through the adapter; a missing fan triangle would
  // leak the flood fill and lose the volume.
  const Mesh dodeca = read_mesh(testing::mesh_path("cos426/dodeca.off"));
  const double volume = report_mesh(dodeca).volume;
  const double h = 0.01 * bounding_box(dodeca).radius();
  EXPECT_NEAR(level_set_volume(dodeca, h), volume, 0.02 * volume);
}

TEST(LevelSet, RefusesANonPositiveVoxelSize) {
  const Mesh cube = read_mesh(testing::mesh_path("cos426/cube.off"));
  EXPECT_THROW(level_set_volume(cube, 0.0), PreconditionError);
  EXPECT_THROW(level_set_volume(cube, -1.0), PreconditionError);
}

}  // namespace
}  // namespace meshpro
