// The large mode (MESHPRO_LARGE_TESTS=1, scripts/test-large.sh; not in every CI run): the whole
// pipeline on a 1.3M-face mesh runs to the end within the peak memory stated here.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "approx/analysis/components.h"
#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "test_support.h"

namespace meshpro {
namespace {

// Measured 2026-12-14 on 2 cores: 4.0 GB in 58 s. Loop subdivision makes 5.2M faces and the exact
// union converts them to the exact kernel: that is the peak. The stated ceiling leaves 25%.
constexpr double kStatedPeakBytes = 5e9;

TEST(LargePipeline, LoopSmoothUnionCropOnAMillionFaces) {
  if (!std::getenv("MESHPRO_LARGE_TESTS")) GTEST_SKIP() << "large mode only (MESHPRO_LARGE_TESTS=1)";
  const std::string input = ::testing::TempDir() + "meshpro_large_in.ply";
  const std::string operand = ::testing::TempDir() + "meshpro_large_operand.ply";
  const std::string output = ::testing::TempDir() + "meshpro_large_out.ply";
  const Mesh sphere = geodesic_sphere(256);
  ASSERT_EQ(sphere.num_faces(), 1310720u);
  write_mesh(sphere, input);
  write_mesh(geodesic_sphere(64, 0.6, {0.9, 0.1, 0.05}), operand);
  const double peak = testing::meshpro_peak_bytes(
      {input, output, "-v", "-loop", "-smooth", "-union", operand, "-crop", "0", "0.3", "1", "0.2"});
  ASSERT_GT(peak, 0) << "meshpro failed";
  std::printf("large pipeline: peak %.0f MB (stated ceiling %.0f MB)\n", peak / 1e6, kStatedPeakBytes / 1e6);
  EXPECT_LT(peak, kStatedPeakBytes);
  const Mesh result = read_mesh(output);
  EXPECT_TRUE(testing::is_valid(result));
  EXPECT_GT(result.num_faces(), 2000000u);
  EXPECT_EQ(count_boundary_loops(result), 1u);  // the crop's cut
}

}  // namespace
}  // namespace meshpro
