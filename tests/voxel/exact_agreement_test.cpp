// The voxel booleans against exact results on the shipped pairs: volume within 1% and surfaces
// within 2 voxels of each other. Built only without the sanitizers: these tests spend their time
// in OpenVDB and CGAL at sizes the sanitizer run leaves out, and CGAL's corefinement here is the
// slowest file of the suite to compile.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Surface_mesh.h>
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "approx/analysis/normals_curvature.h"
#include "approx/io/mesh_io.h"
#include "approx/mesh/bounding_box.h"
#include "exact/boolean.h"
#include "exact/exact_mesh.h"
#include "exact/rounding.h"
#include "test_support.h"
#include "voxel/level_set_operations.h"
#include "voxel_test_support.h"

namespace meshpro {
namespace {

using namespace voxel_testing;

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
  std::function<void(const K::Point_3&, const K::Point_3&, const K::Point_3&)> add =
      [&](const K::Point_3& p, const K::Point_3& q, const K::Point_3& r) {
        const double pq = CGAL::squared_distance(p, q), qr = CGAL::squared_distance(q, r),
                     rp = CGAL::squared_distance(r, p);
        if (std::max({pq, qr, rp}) <= longest * longest) return triangles.emplace_back(p, q, r), void();
        if (pq >= qr && pq >= rp) return add(p, CGAL::midpoint(p, q), r), add(CGAL::midpoint(p, q), q, r);
        if (qr >= rp) return add(q, CGAL::midpoint(q, r), p), add(CGAL::midpoint(q, r), r, p);
        add(r, CGAL::midpoint(r, p), q), add(CGAL::midpoint(r, p), p, q);
      };
  auto point = [&](Index v) { return K::Point_3(to.position(v).x, to.position(v).y, to.position(v).z); };
  for (Index f = 0; f < to.num_faces(); ++f)
    to.for_each_fan_triangle(f, [&](Index a, Index b, Index c) { add(point(a), point(b), point(c)); });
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
      {"real/booleans/manifold_havocglass8/Havocglass8_left.obj",
       "real/booleans/manifold_havocglass8/Havocglass8_right.obj",
       0.002,
       true,
       {BooleanOp::Union, BooleanOp::Difference}},
  };
  for (const ShippedPair& pair : pairs) {
    const Mesh a = read_mesh(testing::mesh_path(pair.first)), b = read_mesh(testing::mesh_path(pair.second));
    const double h = pair.voxel_size * bounding_box(a).radius();
    exact::ExactMesh first(a), second(b);
    exact::prepare_solid(first, "-test", pair.first);
    exact::prepare_solid(second, "-test", pair.second);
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
    for (Index i = 0; i < m.num_vertices(); ++i)
      v.push_back(out.add_vertex({m.position(i).x, m.position(i).y, m.position(i).z}));
    for (Index f = 0; f < m.num_faces(); ++f)
      m.for_each_fan_triangle(f, [&](Index p, Index q, Index r) { out.add_face(v[p], v[q], v[r]); });
    return out;
  };
  SM x = to_cgal(a), y = to_cgal(b);
  std::array<SM, 3> results;
  const std::array<boost::optional<SM*>, 4> outputs = {&results[0], &results[1], &results[2], boost::none};
  const std::array<bool, 4> done =
      CGAL::Polygon_mesh_processing::corefine_and_compute_boolean_operations(x, y, outputs);
  std::array<Mesh, 3> meshes;
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_TRUE(done[k]) << "CGAL's operation " << k;
    PolygonSoup soup;
    for (SM::Vertex_index vertex : results[k].vertices()) {
      const K::Point_3& p = results[k].point(vertex);
      soup.points.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
    }
    for (SM::Face_index face : results[k].faces()) {
      for (SM::Vertex_index vertex : vertices_around_face(results[k].halfedge(face), results[k]))
        soup.face_vertices.push_back(vertex);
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

}  // namespace
}  // namespace meshpro
