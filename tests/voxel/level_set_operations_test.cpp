// The voxel path: volumes against the lens formula and the exact path, Hausdorff distance to the
// exact result, broken operands, offsets, and the memory ceiling.
#include <gtest/gtest.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Surface_mesh.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "approx/analysis.h"
#include "approx/errors.h"
#include "approx/io.h"
#include "approx/primitives.h"
#include "approx/transform.h"
#include "exact/boolean.h"
#include "exact/exact_mesh.h"
#include "exact/self_intersections.h"
#include "test_support.h"
#include "voxel/level_set_operations.h"

namespace meshpro {
namespace {

constexpr double kPi = 3.14159265358979323846;

double volume(const Mesh& m) { return report_mesh(m).volume; }

// Closed, manifold (the mesh's invariants, checked), outward and free of self-intersections by
// exact predicates: what every voxel output promises.
::testing::AssertionResult is_valid_solid(const Mesh& m) {
  if (::testing::AssertionResult valid = testing::is_valid(m); !valid) return valid;
  if (!m.is_closed()) return ::testing::AssertionFailure() << "not closed";
  if (m.num_faces() > 0 && !(volume(m) > 0)) return ::testing::AssertionFailure() << "not outward";
  if (const size_t n = exact::count_self_intersections(m)) return ::testing::AssertionFailure() << n << " self-intersections";
  return ::testing::AssertionSuccess();
}

voxel::VoxelSettings settings(double voxel_size) {
  voxel::VoxelSettings s;
  s.voxel_size = voxel_size;
  s.operation = "-test";
  return s;
}

// Two unit balls whose centres are d apart: union, intersection (the lens) and difference.
struct BallPair { double union_volume, lens, difference; };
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

// The command line's default voxel edge (Context::kDefaultVoxelSize) relative to the working mesh's radius.
constexpr double kDefaultRelativeVoxel = 0.01;
double default_voxel(const Mesh& working) { return kDefaultRelativeVoxel * bounding_box(working).radius(); }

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
    const double union_error = std::abs(volume(voxel::voxel_boolean(a, b, BooleanOp::Union, settings(h))) - expected.union_volume);
    const double lens_error = std::abs(volume(voxel::voxel_boolean(a, b, BooleanOp::Intersection, settings(h))) - expected.lens);
    EXPECT_LT(union_error, previous_union) << "h = " << h;
    EXPECT_LT(lens_error, previous_lens) << "h = " << h;
    previous_union = union_error;
    previous_lens = lens_error;
  }
}

// How many samples of `from` (its vertices and face centroids) lie farther than `bound` from the
// surface of `to`, by CGAL's exact ball-triangle test on a tree of `to`'s triangles. Exact results
// are cut into long slivers (EMBER 582's have thousands overlapping), whose boxes cover much more
// than the slivers do and make every query visit them: `to`'s triangles are first halved across
// their longest edge until no edge is longer than 4 x bound, which leaves the surface as it is.
struct FarSamples {
  size_t count = 0;
  Vec3 example;  // one of them
};
FarSamples samples_farther_than(const Mesh& from, const Mesh& to, double bound) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Triangles = std::vector<K::Triangle_3>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>>>;
  const double longest = 4 * bound;
  Triangles triangles;
  std::function<void(const K::Point_3&, const K::Point_3&, const K::Point_3&)> add = [&](const K::Point_3& p, const K::Point_3& q, const K::Point_3& r) {
    const double pq = CGAL::squared_distance(p, q), qr = CGAL::squared_distance(q, r), rp = CGAL::squared_distance(r, p);
    if (std::max({pq, qr, rp}) <= longest * longest) return triangles.emplace_back(p, q, r), void();
    if (pq >= qr && pq >= rp) return add(p, CGAL::midpoint(p, q), r), add(CGAL::midpoint(p, q), q, r);
    if (qr >= rp) return add(q, CGAL::midpoint(q, r), p), add(CGAL::midpoint(q, r), r, p);
    add(r, CGAL::midpoint(r, p), q), add(CGAL::midpoint(r, p), p, q);
  };
  auto point = [&](Index v) { return K::Point_3(to.position(v).x, to.position(v).y, to.position(v).z); };
  for (Index f = 0; f < to.num_faces(); ++f) to.for_each_fan_triangle(f, [&](Index a, Index b, Index c) { add(point(a), point(b), point(c)); });
  const Tree tree(triangles.begin(), triangles.end());
  std::vector<Vec3> samples;
  for (Index i = 0; i < from.num_vertices(); ++i) samples.push_back(from.position(i));
  for (Index f = 0; f < from.num_faces(); ++f) samples.push_back(face_centroid(from, f));
  std::vector<char> far(samples.size());
  tbb::parallel_for(size_t(0), samples.size(), [&](size_t i) {
    const Vec3& p = samples[i];
    far[i] = !tree.do_intersect(K::Sphere_3({p.x, p.y, p.z}, bound * bound));
  });
  FarSamples result;
  for (size_t i = 0; i < samples.size(); ++i)
    if (far[i]) result.example = samples[i], ++result.count;
  return result;
}

// What the voxel path must show against an exact result: a valid solid; for a result of some
// volume, that volume within 1% and every sample of the voxel surface within 2 voxels of the exact
// one, and (unless the exact result has fins thinner than a voxel) the other way round.
void expect_agreement(const Mesh& voxel_result, const Mesh& exact_result, double h, double smaller_operand,
                      bool sub_voxel_fins, const std::string& what) {
  EXPECT_TRUE(is_valid_solid(voxel_result)) << what;
  const double expected = volume(exact_result);
  if (expected < 1e-3 * smaller_operand) {
    // An empty or sliver result (mcut_057's solids touch along faces; mcut_042's coincide to
    // 1e-7): thinner than any voxel, so relative volume and surface distance say nothing. The
    // voxel path may drop it or keep a film; either way it adds or loses almost no volume.
    EXPECT_LT(std::abs(volume(voxel_result) - expected), 1e-3 * smaller_operand) << what;
    return;
  }
  EXPECT_LT(std::abs(volume(voxel_result) - expected), 0.01 * expected) << what;
  for (bool from_voxel : {true, false}) {
    if (!from_voxel && sub_voxel_fins) continue;
    const FarSamples far = from_voxel ? samples_farther_than(voxel_result, exact_result, 2 * h)
                                      : samples_farther_than(exact_result, voxel_result, 2 * h);
    EXPECT_EQ(far.count, 0u) << what << (from_voxel ? ": voxel" : ": exact") << " samples more than 2 voxels from the "
                             << (from_voxel ? "exact" : "voxel") << " result, e.g. at " << far.example.x << " "
                             << far.example.y << " " << far.example.z;
  }
}

struct ShippedPair {
  const char* first;
  const char* second;
  double voxel_size;  // x radius
  // The exact results have fins far thinner than a voxel: the distance from them to the voxel
  // result is the fins' width, which no grid can hold, so only the other direction is measured.
  bool sub_voxel_fins = false;
  std::vector<BooleanOp> ops = {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Difference};
};

TEST(VoxelBoolean, AgreesWithTheExactPathOnShippedPairs) {
  // The pairs of ../shared/meshes the exact path accepts, but EMBER 582 (below) and Havocglass8's
  // intersection. That result has a fin along one edge 0.13 to 0.2 thick (0.0002 to 0.0003 x
  // radius), 6.3 wide and about 470 long. A grid of 0.002 x radius drops it (its far end is 479
  // from the voxel result), and the result loses 2.3% of its volume (1.7% at 0.001, 1.2% at
  // 0.0005). Remeshing the exact intersection alone loses 2.0%, 1.6%, 0.6% and 0.035% at 0.002,
  // 0.001, 0.0005 and 0.00025 x its own radius: only voxels near the fin's thickness hold it, and
  // the whole glass at such a voxel needs more than 3 GB. Its difference keeps a fin too, so only
  // the distance from the voxel result is measured.
  const ShippedPair pairs[] = {
      {"real/booleans/ballA_ballB/ballA.off", "real/booleans/ballA_ballB/ballB.off", 0.01},
      {"real/booleans/manifold_offset34/Offset3.obj", "real/booleans/manifold_offset34/Offset4.obj", 0.01},
      {"real/booleans/cgal_coplanar_cube/cube.off", "real/booleans/cgal_coplanar_cube/coplanar_with_cube.off", 0.01},
      {"real/booleans/mcut_052/src-mesh052.off", "real/booleans/mcut_052/cut-mesh052.off", 0.01},
      {"real/booleans/mcut_057/src-mesh057.off", "real/booleans/mcut_057/cut-mesh057.off", 0.01},
      // Its operands coincide to 1e-7 over a face: the intersection keeps a fin that thin and 0.31 wide.
      {"real/booleans/mcut_042/src-mesh042.off", "real/booleans/mcut_042/cut-mesh042.off", 0.01, true},
      {"real/booleans/manifold_havocglass8/Havocglass8_left.obj", "real/booleans/manifold_havocglass8/Havocglass8_right.obj",
       0.002, true, {BooleanOp::Union, BooleanOp::Difference}},
  };
  for (const ShippedPair& pair : pairs) {
    const Mesh a = read_mesh(testing::mesh_path(pair.first)), b = read_mesh(testing::mesh_path(pair.second));
    const double h = pair.voxel_size * bounding_box(a).radius();
    exact::ExactMesh first(a), second(b);
    exact::prepare_solid(first, "-test", pair.first, nullptr, &a);
    exact::prepare_solid(second, "-test", pair.second, nullptr, &b);
    for (BooleanOp op : pair.ops) {
      exact::ExactMesh x = first;
      exact::boolean(x, second, op);
      expect_agreement(voxel::voxel_boolean(a, b, op, settings(h)), exact::round_to_mesh(x, "test"), h,
                       std::min(volume(a), volume(b)), pair.sub_voxel_fins,
                       std::string(pair.first) + " op " + std::to_string(static_cast<int>(op)));
    }
  }
}

// The three exact results of a pair from one corefinement, by CGAL called directly: EMBER 582's
// take CGAL 28 s each apart and 38 s together (the exact path runs one corefinement per operation).
std::array<Mesh, 3> cgal_union_intersection_difference(const Mesh& a, const Mesh& b) {
  using K = CGAL::Exact_predicates_exact_constructions_kernel;
  using SM = CGAL::Surface_mesh<K::Point_3>;
  auto to_cgal = [](const Mesh& m) {
    SM out;
    std::vector<SM::Vertex_index> v;
    for (Index i = 0; i < m.num_vertices(); ++i) v.push_back(out.add_vertex({m.position(i).x, m.position(i).y, m.position(i).z}));
    for (Index f = 0; f < m.num_faces(); ++f) m.for_each_fan_triangle(f, [&](Index p, Index q, Index r) { out.add_face(v[p], v[q], v[r]); });
    return out;
  };
  SM x = to_cgal(a), y = to_cgal(b);
  std::array<SM, 3> results;
  const std::array<boost::optional<SM*>, 4> outputs = {&results[0], &results[1], &results[2], boost::none};
  const std::array<bool, 4> done = CGAL::Polygon_mesh_processing::corefine_and_compute_boolean_operations(x, y, outputs);
  std::array<Mesh, 3> meshes;
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_TRUE(done[k]) << "CGAL's operation " << k;
    PolygonSoup soup;
    for (SM::Vertex_index vertex : results[k].vertices()) {
      const K::Point_3& p = results[k].point(vertex);
      soup.points.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
    }
    for (SM::Face_index face : results[k].faces()) {
      for (SM::Vertex_index vertex : vertices_around_face(results[k].halfedge(face), results[k])) soup.face_vertices.push_back(vertex);
      soup.close_face();
    }
    meshes[k] = Mesh::from_soup(soup);
  }
  return meshes;
}

TEST(VoxelBoolean, AgreesWithCgalOnEmber582) {
  // Both operands have grooves narrower than two voxels, which OpenVDB's flood fill alone filled
  // (3.3 voxels from the exact union) and the winding number now keeps. The intersection is small
  // beside the working mesh (radius 0.30 against 0.66): at the default voxel it loses 7.6% of its
  // volume, at a quarter of it 0.5%.
  const std::string dir = "real/booleans/ember582/";
  const Mesh a = read_mesh(testing::mesh_path(dir + "ember582_A_thingi79741.obj"));
  const Mesh b = read_mesh(testing::mesh_path(dir + "ember582_B_thingi65004.obj"));
  const std::array<Mesh, 3> exact_results = cgal_union_intersection_difference(a, b);
  const BooleanOp ops[] = {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Difference};
  const double relative_voxel[] = {kDefaultRelativeVoxel, kDefaultRelativeVoxel / 4, kDefaultRelativeVoxel};
  for (size_t k = 0; k < 3; ++k) {
    const double h = relative_voxel[k] * bounding_box(a).radius();
    expect_agreement(voxel::voxel_boolean(a, b, ops[k], settings(h)), exact_results[k], h,
                     std::min(volume(a), volume(b)), false, "EMBER 582 op " + std::to_string(static_cast<int>(ops[k])));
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
  const std::string path_a = ::testing::TempDir() + "meshpro_peak_a.ply", path_b = ::testing::TempDir() + "meshpro_peak_b.ply";
  write_mesh(a, path_a);
  write_mesh(b, path_b);
  const auto union_peak = [&](double voxel_size) {
    return meshpro_peak_bytes({path_a, "/dev/null", "-boolean", "voxel", "-voxelsize", std::to_string(voxel_size), "-union", path_b});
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
    std::printf("voxel union of 2 x 200k faces at voxel size %g x radius: peak %.0f MB above reading, estimate %.0f MB\n",
                relative_size, peak / 1e6, estimated / 1e6);
    EXPECT_LT(peak, estimated);
    if (relative_size < kDefaultRelativeVoxel) {
      EXPECT_LT(estimated, 3 * peak);
    }
  }
}

}  // namespace
}  // namespace meshpro
