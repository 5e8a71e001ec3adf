// Loop and Catmull-Clark against the reference implementations: CGAL's Subdivision_method_3 and
// OpenMesh's subdividers (linked only here and in benchmarks/), on closed meshes, to 1e-12.
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "approx/io/mesh_io.h"
#include "approx/subdivision/loop_catmull_clark.h"
#include "approx/surfaces/primitive_shapes.h"
#include "benchmarks/peers.h"
#include "test_support.h"

namespace meshpro {
namespace {

using bench::CgalMesh;
using bench::OpenMeshPoly;
using bench::OpenMeshTri;
using bench::to_cgal;
using bench::to_openmesh;

// Every point of `ours` has a partner in `theirs` within tol, and the counts agree. Matched
// through a grid of cell 1e-6, so vertex order does not matter.
void expect_same_points(const std::vector<Vec3>& ours, const std::vector<Vec3>& theirs, double tol) {
  ASSERT_EQ(ours.size(), theirs.size());
  std::multimap<std::array<long long, 3>, Vec3> grid;
  auto cell = [](const Vec3& p) {
    return std::array<long long, 3>{std::llround(p.x * 1e6), std::llround(p.y * 1e6), std::llround(p.z * 1e6)};
  };
  for (const Vec3& p : theirs) grid.emplace(cell(p), p);
  double worst = 0;
  for (const Vec3& p : ours) {
    const auto c = cell(p);
    double best = 1e300;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          auto range = grid.equal_range({c[0] + dx, c[1] + dy, c[2] + dz});
          for (auto it = range.first; it != range.second; ++it) best = std::min(best, distance(p, it->second));
        }
    worst = std::max(worst, best);
  }
  EXPECT_LT(worst, tol) << "worst distance to the reference";
}

std::vector<Vec3> points_of(const CgalMesh& c) {
  std::vector<Vec3> out;
  for (auto v : c.vertices()) out.push_back({c.point(v).x(), c.point(v).y(), c.point(v).z()});
  return out;
}

template <class OM>
std::vector<Vec3> points_of(const OM& o) {
  std::vector<Vec3> out;
  for (auto v : o.vertices()) out.push_back({o.point(v)[0], o.point(v)[1], o.point(v)[2]});
  return out;
}

// Two steps of ours, CGAL's and OpenMesh's on each input: the points agree to 1e-12.
template <template <class, class> class Subdivider, class OM, class Ours, class Cgal>
void expect_matches_references(const std::vector<Mesh>& inputs, Ours ours_step, Cgal cgal_steps) {
  for (const Mesh& input : inputs) {
    Mesh ours = input;
    ours_step(ours);
    ours_step(ours);
    CgalMesh c = to_cgal(input);
    cgal_steps(c);
    expect_same_points(ours.positions(), points_of(c), 1e-12);
    EXPECT_EQ(ours.num_faces(), c.number_of_faces());
    OM o = to_openmesh<OM>(input);
    bench::openmesh_subdivide<Subdivider>(o, 2);
    expect_same_points(ours.positions(), points_of(o), 1e-12);
  }
}

TEST(SubdivisionReference, LoopMatchesCgalAndOpenMesh) {
  expect_matches_references<OpenMesh::Subdivider::Uniform::LoopT, OpenMeshTri>(
      {read_mesh(testing::mesh_path("cos426/ico.off")), geodesic_sphere(5, 2.0), torus(10, 7, 2, 0.7, true),
       read_mesh(testing::mesh_path("real/clean/bob_small.ply"))},
      loop_subdivision,
      [](CgalMesh& c) { CGAL::Subdivision_method_3::Loop_subdivision(c, CGAL::parameters::number_of_iterations(2)); });
}

// Open meshes: the boundary rules (edge midpoints; boundary vertices 3/4 and 1/8 of their two
// boundary neighbours).
Mesh bumpy_grid(int n) {
  PolygonSoup soup;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) soup.points.push_back({double(i), double(j), 0.3 * std::sin(i) * std::cos(0.7 * j)});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      soup.face_vertices.insert(soup.face_vertices.end(), {a, b, c});
      soup.close_face();
      soup.face_vertices.insert(soup.face_vertices.end(), {a, c, d});
      soup.close_face();
    }
  return Mesh::from_soup(soup);
}

// OpenMesh only: CGAL 5.5's Loop_mask_3 reads past the border of an open mesh (a segmentation
// fault on the grid below).
TEST(SubdivisionReference, LoopOnOpenMeshesMatchesOpenMesh) {
  // The sphere without its northern cap, less the vertices the cap left isolated (OpenMesh moves
  // an isolated vertex, ours keeps it: not a boundary rule).
  const PolygonSoup holed = testing::sphere_with_hole(4, 2.2).to_soup();
  PolygonSoup kept;
  std::vector<uint32_t> index(holed.points.size(), UINT32_MAX);
  for (const uint32_t v : holed.face_vertices)
    if (index[v] == UINT32_MAX)
      index[v] = static_cast<uint32_t>(kept.points.size()), kept.points.push_back(holed.points[v]);
  for (const uint32_t v : holed.face_vertices) kept.face_vertices.push_back(index[v]);
  kept.face_offsets = holed.face_offsets;
  const Mesh hemisphere = Mesh::from_soup(kept);
  ASSERT_FALSE(hemisphere.is_closed());
  for (const Mesh& input : {bumpy_grid(6), hemisphere}) {
    Mesh ours = input;
    loop_subdivision(ours);
    loop_subdivision(ours);
    OpenMeshTri o = to_openmesh<OpenMeshTri>(input);
    bench::openmesh_subdivide<OpenMesh::Subdivider::Uniform::LoopT>(o, 2);
    expect_same_points(ours.positions(), points_of(o), 1e-12);
    EXPECT_EQ(ours.num_faces(), o.n_faces());
    EXPECT_FALSE(ours.is_closed());
  }
}

TEST(SubdivisionReference, CatmullClarkMatchesCgalAndOpenMesh) {
  expect_matches_references<OpenMesh::Subdivider::Uniform::CatmullClarkT, OpenMeshPoly>(
      {read_mesh(testing::mesh_path("cos426/cube.off")),
       read_mesh(testing::mesh_path("real/polygon/fandisk_quads.off")), torus(9, 6, 2, 0.6, false),
       read_mesh(testing::mesh_path("cos426/dodeca.off"))},
      catmull_clark_subdivision, [](CgalMesh& c) {
        CGAL::Subdivision_method_3::CatmullClark_subdivision(c, CGAL::parameters::number_of_iterations(2));
      });
}

}  // namespace
}  // namespace meshpro
