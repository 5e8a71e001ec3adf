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

TEST(LevelSet, UnitCubeVolumeWithinOnePercent) {
  const voxel::LevelSetMeasures m = voxel::measure_level_set(read_mesh(testing::mesh_path("cos426/cube.off")), 0.02);
  EXPECT_NEAR(m.volume, 1.0, 0.01);
  EXPECT_GT(m.active_voxels, 0u);
}

TEST(LevelSet, SphereVolumeConvergesAsVoxelsShrink) {
  const Mesh sphere = geodesic_sphere(32);
  const double exact = 4.0 / 3.0 * kPi;
  const double coarse = std::abs(voxel::measure_level_set(sphere, 0.1).volume - exact);
  const double fine = std::abs(voxel::measure_level_set(sphere, 0.025).volume - exact);
  EXPECT_LT(fine, 0.01 * exact);
  EXPECT_LT(fine, coarse);
}

TEST(LevelSet, PolygonFacesAreRasterizedToo) {
  // The dodecahedron's pentagons are fanned through the adapter; a missing fan triangle would
  // leak the flood fill and lose the volume.
  const Mesh dodeca = read_mesh(testing::mesh_path("cos426/dodeca.off"));
  const double volume = report_mesh(dodeca).volume;
  const double h = 0.01 * bounding_box(dodeca).radius();
  EXPECT_NEAR(voxel::measure_level_set(dodeca, h).volume, volume, 0.02 * volume);
}

TEST(LevelSet, RefusesANonPositiveVoxelSize) {
  const Mesh cube = read_mesh(testing::mesh_path("cos426/cube.off"));
  EXPECT_THROW(voxel::measure_level_set(cube, 0.0), PreconditionError);
  EXPECT_THROW(voxel::measure_level_set(cube, -1.0), PreconditionError);
}

}  // namespace
}  // namespace meshpro
