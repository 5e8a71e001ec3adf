#include "voxel/level_set.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "approx/analysis/mesh_report.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "test_support.h"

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
  EXPECT_EQ(cube.resigned_voxels(), 0u);  // its edges mislead the nearest-polygon test; the winding number agrees
}

// A unit cube (z from 0 to 1) with a V-groove down its top along z: opening `degrees`, apex at
// (0.5, 1 - depth). Caps are fanned from the apex, which sees every corner of the notched square.
Mesh grooved_cube(double degrees, double depth) {
  const double half_width = depth * std::tan(degrees / 2 * kPi / 180);
  const std::vector<std::array<double, 2>> outline = {{0.5, 1 - depth}, {0.5 - half_width, 1}, {0, 1}, {0, 0}, {1, 0},
                                                      {1, 1},           {0.5 + half_width, 1}};
  const uint32_t n = static_cast<uint32_t>(outline.size());
  std::vector<Vec3> points;
  for (double z : {0.0, 1.0})
    for (const auto& [x, y] : outline) points.push_back({x, y, z});
  std::vector<std::vector<uint32_t>> faces;
  for (uint32_t k = 1; k + 1 < n; ++k) {
    faces.push_back({0, k + 1, k});  // z = 0, facing -z
    faces.push_back({n, n + k, n + k + 1});
  }
  for (uint32_t k = 0; k < n; ++k) {
    const uint32_t next = (k + 1) % n;
    faces.push_back({k, next, n + next, n + k});
  }
  return Mesh::from_soup(testing::soup_of(std::move(points), std::move(faces)));
}

// The highest point where the isosurface crosses the vertical line x = 0.5, z = 0.5: the groove's
// floor if the grid kept it all, higher where it was filled.
double highest_crossing_of_the_groove_plane(const Mesh& m) {
  double highest = -1;
  for (Index f = 0; f < m.num_faces(); ++f)
    m.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      const Vec3 p = m.position(a), q = m.position(b), r = m.position(c);
      // Barycentric coordinates of (0.5, 0.5) in the triangle projected on the xz-plane.
      const double det = (q.x - p.x) * (r.z - p.z) - (r.x - p.x) * (q.z - p.z);
      if (det == 0) return;
      const double u = ((0.5 - p.x) * (r.z - p.z) - (r.x - p.x) * (0.5 - p.z)) / det;
      const double v = ((q.x - p.x) * (0.5 - p.z) - (0.5 - p.x) * (q.z - p.z)) / det;
      if (u < 0 || v < 0 || u + v > 1) return;
      highest = std::max(highest, p.y + u * (q.y - p.y) + v * (r.y - p.y));
    });
  return highest;
}

TEST(LevelSet, NarrowGrooveIsKeptUntilItIsAboutAVoxelWide) {
  // OpenVDB's flood from the outside cannot enter where the groove is narrower than about two
  // voxels: alone it filled this one up to where it is 1.45 voxels wide (2.7 voxels deep). With the
  // winding number signing that air, only the bottom, where no grid point lies inside the groove,
  // is lost: up to 0.4 voxels wide (0.75 deep).
  const double h = 0.02, degrees = 30, depth = 0.5;
  const double width_per_height = 2 * std::tan(degrees / 2 * kPi / 180);
  voxel::LevelSetOptions options;
  options.voxel_size = h;
  const voxel::LevelSet level_set(grooved_cube(degrees, depth), options);
  EXPECT_EQ(level_set.signing(), voxel::Signing::FloodFill);
  EXPECT_GT(level_set.resigned_voxels(), 0u);
  const double filled = highest_crossing_of_the_groove_plane(level_set.extract({})) - (1 - depth);
  EXPECT_GT(filled, 0);
  EXPECT_LT(filled * width_per_height, 0.75 * h) << "filled " << filled / h << " voxels deep";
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
