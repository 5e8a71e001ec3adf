#include "exact/volume.h"

#include <gtest/gtest.h>

#include "approx/analysis/mesh_report.h"
#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "approx/warps/translate_scale_rotate.h"
#include "test_support.h"

namespace meshpro {
namespace {

TEST(ExactVolume, UnitCubeIsExactlyOne) {
  EXPECT_EQ(exact::exact_volume(read_mesh(testing::mesh_path("cos426/cube.off"))), 1.0);
}

TEST(ExactVolume, FarFromTheOriginItStaysExact) {
  // Dyadic sizes and offsets keep every coordinate exact in double, so the true volume is exactly
  // 1/64; summed in doubles so far from the origin, the tetrahedra cancel to garbage.
  Mesh m = box_grid(3, {0.125, 0.25, 0.5});
  translate(m, {1e8, -3e7, 5e6});
  EXPECT_EQ(exact::exact_volume(m), 1.0 / 64);
}

TEST(ExactVolume, AgreesWithTheDoubleVolumeOfASphere) {
  const Mesh m = geodesic_sphere(12);
  EXPECT_NEAR(exact::exact_volume(m), report_mesh(m).volume, 1e-12);
}

}  // namespace
}  // namespace meshpro
