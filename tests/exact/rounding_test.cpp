// Rounding exact results to doubles (exact/rounding.h): the final check refuses a rounding that is
// another solid and lets an honest one through; snap rounding mends what nearest rounding breaks;
// every public boolean pair gives four valid results whose volumes add up.
#include "exact/rounding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/mesh/mesh_append.h"
#include "approx/surfaces/primitive_shapes.h"
#include "approx/warps/translate_scale_rotate.h"
#include "exact/boolean.h"
#include "exact/exact_mesh_impl.h"
#include "exact/exact_test_support.h"
#include "exact/self_intersections.h"
#include "exact/volume.h"
#include "test_shapes.h"
#include "test_support.h"

namespace meshpro::exact {
namespace {
using meshpro::testing::is_valid;
using meshpro::testing::joined;
using meshpro::testing::mesh_path;

// A tetrahedron of volume `h` / 6 with a unit right-angled base at `at`: a sliver when h is tiny.
Mesh sliver(const Vec3& at, double h) {
  PolygonSoup soup;
  soup.points = {at, at + Vec3{1, 0, 0}, at + Vec3{0, 1, 0}, at + Vec3{0, 0, h}};
  for (const auto& face : std::vector<std::array<uint32_t, 3>>{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}}) {
    for (uint32_t v : face) soup.face_vertices.push_back(v);
    soup.close_face();
  }
  return Mesh::from_soup(soup);
}

void expect_refused(const ExactMesh& exact, const Mesh& rounded, double bound, const std::string& reason) {
  try {
    check_same_solid(exact, rounded, bound, "test");
    ADD_FAILURE() << "accepted a rounding that " << reason;
  } catch (const PreconditionError& e) {
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

const Mesh kCube = axis_box({0, 0, 0}, {1, 1, 1});

TEST(FinalCheck, RefusesARoundingThatDropsAShell) {
  const ExactMesh two_cubes(joined(kCube, axis_box({2, 0, 0}, {3, 1, 1})));
  expect_refused(two_cubes, kCube, 1e-12, "loses a shell of volume 1");
}

TEST(FinalCheck, RefusesARoundingThatMergesTwoShells) {
  // One box through the outer corners of both cubes: its points come from two exact shells.
  const ExactMesh two_cubes(joined(kCube, axis_box({2, 0, 0}, {3, 1, 1})));
  const Mesh spanning = axis_box({0, 0, 0}, {3, 1, 1});
  expect_refused(two_cubes, spanning, 1e-12, "merges shells");
}

TEST(FinalCheck, RefusesARoundingThatMovesAShellsVolumeBeyondTheBound) {
  Mesh grown = kCube;
  Index far_corner = 0;
  for (Index v = 0; v < grown.num_vertices(); ++v)
    if (grown.position(v) == Vec3{1, 1, 1}) far_corner = v;
  grown.set_position(far_corner, {1 + 1e-9, 1, 1});  // still the cube's shell, through its other corners
  const ExactMesh cube(kCube);
  expect_refused(cube, grown, 1e-15, "moves the volume of a shell");
  // Within a bound that covers the move, it is the same solid.
  const SolidComparison same = check_same_solid(cube, grown, 1e-9, "test");
  EXPECT_EQ(same.rounded_shells, 1u);
  EXPECT_GT(same.volume_change, 0);
}

TEST(FinalCheck, LetsAnHonestRoundingOfASliverShellThroughWithAWarning) {
  const ExactMesh cube_and_sliver(joined(kCube, sliver({5, 5, 0}, 1e-20)));
  const SolidComparison same = check_same_solid(cube_and_sliver, kCube, 1e-19, "test");
  EXPECT_EQ(same.exact_shells, 2u);
  EXPECT_EQ(same.rounded_shells, 1u);
  ASSERT_EQ(same.vanished_shells.size(), 1u);
  EXPECT_NE(same.vanished_shells[0].find("vanished"), std::string::npos) << same.vanished_shells[0];
  // The same sliver's volume beyond the bound is a lost shell.
  expect_refused(cube_and_sliver, kCube, 1e-22, "loses a shell");
}

using testing::compute;
using testing::solid;

// What every rounded solid must be: a valid closed mesh with no zero-area face and no crossing.
::testing::AssertionResult is_clean_solid(const Mesh& m) {
  if (!is_valid(m)) return ::testing::AssertionFailure() << "invalid mesh";
  if (!m.is_closed()) return ::testing::AssertionFailure() << "not closed";
  if (const size_t crossings = count_self_intersections(m))
    return ::testing::AssertionFailure() << crossings << " crossings";
  if (const size_t flat = count_zero_area_faces(m)) return ::testing::AssertionFailure() << flat << " zero-area faces";
  return ::testing::AssertionSuccess();
}

TEST(SnapRounding, MendsWhatNearestRoundingBreaksAndKeepsTheVolumeWithinItsBound) {
  // A sphere and its copy turned by 1e-14 rad: their union's pieces are slivers a few ulps wide,
  // and rounding them to their nearest doubles makes faces zero-area and cross.
  const Mesh sphere = geodesic_sphere(6);
  Mesh turned = sphere;
  rotate(turned, 1e-14, {0, 0, 0}, {0.3, 0.5, 0.8});
  const ExactMesh a = solid(sphere), b = solid(turned);
  for (BooleanOp op : {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Difference}) {
    SCOPED_TRACE(static_cast<int>(op));
    const ExactMesh exact = compute(a, b, op);
    RoundingReport report;
    const Mesh rounded = round_to_mesh(exact, "test", &report);
    EXPECT_TRUE(is_clean_solid(rounded));
    EXPECT_TRUE(report.volume_checked);
    if (op != BooleanOp::Difference) {
      EXPECT_GT(report.passes, 1u) << report.summary();
    }
    const double change = exact_volume(rounded) - exact_volume(exact).to_double();
    EXPECT_LE(std::fabs(change), report.volume_bound + 1e-300) << report.summary();
  }
}

TEST(SnapRounding, AResultThatNeedsNoSnappingIsTheDoubleFormAsItWas) {
  // Cork's two balls: 276 points constructed, none of which breaks a face once rounded.
  const ExactMesh u = compute(solid(read_mesh(mesh_path("real/booleans/ballA_ballB/ballA.off"))),
                              solid(read_mesh(mesh_path("real/booleans/ballA_ballB/ballB.off"))), BooleanOp::Union);
  ASSERT_TRUE(u.impl().doubles);
  const Mesh expected = u.impl().doubles->mesh;
  RoundingReport report;
  const Mesh rounded = round_to_mesh(u, "test", &report);
  EXPECT_EQ(report.passes, 1u);
  EXPECT_EQ(rounded.positions(), expected.positions());
  EXPECT_EQ(rounded.num_faces(), expected.num_faces());
  EXPECT_TRUE(report.volume_checked);
  EXPECT_EQ(report.shells, 1u);
  EXPECT_GT(report.rounded_points, 0u);
  EXPECT_GT(report.volume_bound, 0);
}

// Manifold's pair of solids that touch along edges: their union touches itself there, with more
// than two faces at an edge, and is written closed with Manifold's volume.
TEST(PinchedResults, TheUnionOfSolidsTouchingAlongEdgesIsWrittenClosed) {
  const ExactMesh a = solid(read_mesh(mesh_path("real/booleans/manifold_union_difference/UnionDifference1.obj")));
  const ExactMesh b = solid(read_mesh(mesh_path("real/booleans/manifold_union_difference/UnionDifference2.obj")));
  const Mesh u = round_to_mesh(compute(a, b, BooleanOp::Union), "test");
  EXPECT_TRUE(is_clean_solid(u));
  EXPECT_EQ(exact_volume(u), 1.5);
}

// One row of tests/data/reference/manifold_boolean_volumes.tsv: a shipped boolean pair and
// Manifold's volumes of its operands and of its four results (written by
// scripts/manifold-reference-volumes.sh).
struct ReferencePair {
  std::string first, second, operands, status;
  double first_volume = 0, second_volume = 0;
  double union_volume = 0, intersection_volume = 0, first_minus_second = 0, second_minus_first = 0;
};

std::vector<ReferencePair> reference_pairs() {
  std::ifstream in(meshpro::testing::data_path("reference/manifold_boolean_volumes.tsv"));
  std::vector<ReferencePair> pairs;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("A\t", 0) == 0) continue;
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, '\t');) f.push_back(field);
    if (f.size() != 10) {
      ADD_FAILURE() << "a reference row without its 10 fields: " << line;
      continue;
    }
    pairs.push_back({f[0], f[1], f[2], f[3], std::stod(f[4]), std::stod(f[5]), std::stod(f[6]), std::stod(f[7]),
                     std::stod(f[8]), std::stod(f[9])});
  }
  return pairs;
}

// Every shipped boolean pair: A u B, A n B, A - B and B - A, each a clean solid once rounded, with
// vol(A u B) = vol(A - B) + vol(B - A) + vol(A n B) to 1e-9 of the larger operand's volume, and each
// volume Manifold's to 1e-6 of it where Manifold built the operands themselves to 1e-7. Manifold
// rounds its input to float32 and collapses faces it finds degenerate: Generic_Twin's CAD operands
// (coordinates near 2e4) come out 5e-6 and 1.2e-5 of the larger operand away from their volumes, so
// that pair is compared only with itself. (perturb3 survives float32 well enough to be compared.)
TEST(BooleanPairs, AllFourResultsOfEveryPairAreCleanAddUpAndAgreeWithManifold) {
  const std::vector<ReferencePair> pairs = reference_pairs();
  ASSERT_EQ(pairs.size(), 17u);
  size_t compared = 0;
  for (const ReferencePair& pair : pairs) {
    SCOPED_TRACE(pair.first + " with " + pair.second);
    const ExactMesh a = solid(read_mesh(mesh_path(pair.first))), b = solid(read_mesh(mesh_path(pair.second)));
    auto rounded_volume = [&](const ExactMesh& x, const ExactMesh& y, BooleanOp op) {
      const Mesh m = round_to_mesh(compute(x, y, op), "test");
      EXPECT_TRUE(is_clean_solid(m));
      return exact_volume(m);
    };
    const double u = rounded_volume(a, b, BooleanOp::Union), i = rounded_volume(a, b, BooleanOp::Intersection);
    const double ab = rounded_volume(a, b, BooleanOp::Difference), ba = rounded_volume(b, a, BooleanOp::Difference);
    const double larger = std::max(exact_volume(a).to_double(), exact_volume(b).to_double());
    EXPECT_NEAR(u, ab + ba + i, 1e-9 * larger);
    ASSERT_EQ(pair.status, "NoError");
    // The operands as solids (their own crossings resolved) are A - B plus A n B, and B - A plus A n B.
    if (std::abs(pair.first_volume - (ab + i)) > 1e-7 * larger ||
        std::abs(pair.second_volume - (ba + i)) > 1e-7 * larger) {
      EXPECT_NE(pair.first.find("Generic_Twin"), std::string::npos);
      continue;
    }
    ++compared;
    EXPECT_NEAR(u, pair.union_volume, 1e-6 * larger);
    EXPECT_NEAR(i, pair.intersection_volume, 1e-6 * larger);
    EXPECT_NEAR(ab, pair.first_minus_second, 1e-6 * larger);
    EXPECT_NEAR(ba, pair.second_minus_first, 1e-6 * larger);
  }
  EXPECT_EQ(compared, 16u);
}

}  // namespace
}  // namespace meshpro::exact
