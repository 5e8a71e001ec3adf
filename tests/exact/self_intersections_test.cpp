// The exact self-intersection count, against the counts the shared MANIFEST records (computed by
// an independent exact-predicate checker on the files' own indices).
#include "exact/self_intersections.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "approx/analysis/normals_curvature.h"
#include "approx/io/mesh_io.h"
#include "approx/mesh/overlapping_boxes.h"
#include "approx/surfaces/primitive_shapes.h"
#include "approx/warps/translate_scale_rotate.h"
#include "test_support.h"

namespace meshpro {
namespace {

using testing::mesh_path;

TEST(SelfIntersections, CleanMeshesHaveNone) {
  EXPECT_EQ(exact::count_self_intersections(read_mesh(mesh_path("cos426/cube.off"))), 0u);
  EXPECT_EQ(exact::count_self_intersections(read_mesh(mesh_path("cos426/dodeca.off"))), 0u);
  EXPECT_EQ(exact::count_self_intersections(read_mesh(mesh_path("real/clean/spot.obj"))), 0u);
  EXPECT_EQ(exact::count_self_intersections(geodesic_sphere(20)), 0u);
}

TEST(SelfIntersections, MatchTheManifestCounts) {
  EXPECT_EQ(exact::count_self_intersections(read_mesh(mesh_path("real/selfintersect/bad-stl-wing.stl"))), 53u);
  EXPECT_EQ(exact::count_self_intersections(
                read_mesh(mesh_path("real/booleans/manifold_self_intersect/self_intersectA.obj"))),
            338u);
  EXPECT_EQ(exact::count_self_intersections(read_mesh(mesh_path("real/degenerate/issue1580-zero-area-triangle.stl"))),
            3u);
  EXPECT_EQ(exact::count_self_intersections(read_mesh(mesh_path("real/degenerate/cgal_overlapping_triangles.off"))),
            1u);
  EXPECT_EQ(exact::count_self_intersections(read_mesh(mesh_path("real/degenerate/adns2610_dev_circuit_inv.stl"))), 34u);
}

TEST(SelfIntersections, FacesMeetingAtASplitNonManifoldVertexDoNotCount) {
  // Two icospheres touching at one vertex: the build splits the vertex, but the faces still only
  // touch there.
  EXPECT_EQ(exact::count_self_intersections(read_mesh(mesh_path("real/nonmanifold/hourglass_ico.obj"))), 0u);
  EXPECT_EQ(exact::count_self_intersections(read_mesh(mesh_path("real/nonmanifold/fan3.obj"))), 0u);
}

// A unit geodesic sphere and a copy moved by `offset`, in one mesh.
Mesh overlapping_spheres(int frequency, const Vec3& offset) {
  PolygonSoup a = geodesic_sphere(frequency).to_soup();
  const PolygonSoup b = geodesic_sphere(frequency, 1.0, offset).to_soup();
  const uint32_t base = static_cast<uint32_t>(a.points.size());
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (size_t f = 0; f < b.num_faces(); ++f) {
    for (uint32_t i = b.face_offsets[f]; i < b.face_offsets[f + 1]; ++i)
      a.face_vertices.push_back(b.face_vertices[i] + base);
    a.close_face();
  }
  return Mesh::from_soup(a);
}

TEST(SelfIntersections, TwoOverlappingSpheresInOneMesh) {
  EXPECT_GT(exact::count_self_intersections(overlapping_spheres(6, {0.5, 0.1, 0.05})), 20u);
}

TEST(SelfIntersections, TheTwoThreadSearchOfALargeMeshFindsExactlyTheSequentialPairs) {
  // 2 x 51,200 triangles, past the size where the box search runs on two threads (the whole-mesh
  // search, and a suspect search with every face suspect). The crossing curve runs across the
  // split. The reference: suspect searches of thin slabs of faces across x, each a few thousand
  // faces (with the faces near them), searched on one thread; every pair has its faces in a slab.
  const Mesh mesh = overlapping_spheres(40, {0.37, 0.1, 0.05});
  const auto pairs = exact::self_intersecting_face_pairs(mesh);
  EXPECT_GT(pairs.size(), 400u);
  EXPECT_EQ(pairs, exact::self_intersecting_face_pairs(mesh, std::vector<char>(mesh.num_faces(), 1)));
  constexpr int kSlabs = 40;
  std::vector<std::vector<Index>> slabs(kSlabs);
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    const double x = face_centroid(mesh, f).x;  // in [-1, 1.37]
    slabs[std::clamp(static_cast<int>((x + 1) / 2.37 * kSlabs), 0, kSlabs - 1)].push_back(f);
  }
  std::vector<std::pair<Index, Index>> from_slabs;
  for (const auto& slab : slabs) {
    ASSERT_LT(slab.size(), kTwoThreadBoxes / 8);
    const auto found = exact::self_intersecting_face_pairs(mesh, slab);
    from_slabs.insert(from_slabs.end(), found.begin(), found.end());
  }
  std::sort(from_slabs.begin(), from_slabs.end());
  from_slabs.erase(std::unique(from_slabs.begin(), from_slabs.end()), from_slabs.end());
  EXPECT_EQ(pairs, from_slabs);
}

TEST(SelfIntersections, TheSuspectSearchFindsExactlyThePairsWithASuspectFace) {
  // 338 crossing pairs. The suspect search looks only at faces near the suspect ones: suspects
  // spread everywhere, a few on the crossing curve (whose partners lie only in their cells), the
  // faces on one side of a plane, none, and all.
  const Mesh mesh = read_mesh(mesh_path("real/booleans/manifold_self_intersect/self_intersectA.obj"));
  const auto all = exact::self_intersecting_face_pairs(mesh);
  ASSERT_EQ(all.size(), 338u);
  auto expect_pairs_with_a_suspect = [&](const std::vector<char>& suspect, const char* what) {
    std::vector<std::pair<Index, Index>> expected;
    for (const auto& pair : all)
      if (suspect[pair.first] || suspect[pair.second]) expected.push_back(pair);
    ASSERT_GT(expected.size(), 0u) << what;
    ASSERT_LT(expected.size(), all.size()) << what;
    EXPECT_EQ(exact::self_intersecting_face_pairs(mesh, suspect), expected) << what;
  };
  std::vector<char> every_third(mesh.num_faces(), 0);
  for (Index f = 0; f < mesh.num_faces(); f += 3) every_third[f] = 1;
  expect_pairs_with_a_suspect(every_third, "every third face");
  std::vector<char> on_the_curve(mesh.num_faces(), 0);
  for (size_t k = 0; k < all.size(); k += 10) on_the_curve[all[k].second] = 1;
  expect_pairs_with_a_suspect(on_the_curve, "a few faces on the crossing curve");
  std::vector<char> one_side(mesh.num_faces(), 0);
  std::vector<double> crossing_x;  // a plane through the middle of the crossings
  for (const auto& pair : all) crossing_x.push_back(face_centroid(mesh, pair.first).x);
  std::sort(crossing_x.begin(), crossing_x.end());
  const double middle = crossing_x[crossing_x.size() / 2];
  for (Index f = 0; f < mesh.num_faces(); ++f) one_side[f] = face_centroid(mesh, f).x > middle;
  expect_pairs_with_a_suspect(one_side, "the faces on one side of a plane");
  EXPECT_TRUE(exact::self_intersecting_face_pairs(mesh, std::vector<char>(mesh.num_faces(), 0)).empty());
  EXPECT_EQ(exact::self_intersecting_face_pairs(mesh, std::vector<char>(mesh.num_faces(), 1)), all);
}

TEST(SelfIntersections, TheSuspectSearchFindsFacesMeetingALargeFlatSuspectAnywhereOnIt) {
  // A large suspect triangle in the plane x + 2y + 3z = 0 (a cap's), many small suspects far
  // from it, so the large one is searched by its plane: a small face piercing it far from every
  // other suspect is found, one hovering a hair above it is not, and the result is the full
  // search's pairs that have a suspect.
  PolygonSoup s;
  auto add = [&](std::vector<Vec3> corners) {
    for (const Vec3& p : corners) {
      s.face_vertices.push_back(static_cast<uint32_t>(s.points.size()));
      s.points.push_back(p);
    }
    s.close_face();
  };
  const Vec3 normal = normalized(Vec3{1, 2, 3});
  const Vec3 u = normalized(Vec3{2, -1, 0}), w = cross(normal, u);
  add({-10 * u - 10 * w, 10 * u - 10 * w, 10 * w});  // face 0: the large one
  for (int k = 0; k < 20; ++k) {
    const Vec3 base{30.0 + k, 30, 30};
    add({base, base + Vec3{0.01, 0, 0}, base + Vec3{0, 0.01, 0}});
  }
  const Vec3 pierced = 3 * u - 2 * w, above = -4 * u - 3 * w + 1e-9 * normal;
  add({pierced - 0.01 * normal, pierced + 0.01 * normal + 0.01 * u, pierced + 0.01 * normal - 0.01 * u});
  add({above, above + 0.01 * u, above + 0.01 * w});  // parallel to the plane, just above it
  const Mesh mesh = Mesh::from_soup(s);
  ASSERT_EQ(mesh.num_faces(), 23u);
  std::vector<char> suspect(mesh.num_faces(), 1);
  suspect[21] = suspect[22] = 0;
  const std::vector<std::pair<Index, Index>> found = exact::self_intersecting_face_pairs(mesh, suspect);
  EXPECT_EQ(found, (std::vector<std::pair<Index, Index>>{{0, 21}}));
  EXPECT_EQ(found, exact::self_intersecting_face_pairs(mesh));
}

TEST(SelfIntersections, TinyPenetrationIsFoundExactly) {
  // A triangle whose tip pierces a square by 1e-300: only exact predicates see it.
  PolygonSoup s;
  s.points = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, -1e-300}, {0.5, 0, 5}, {-0.5, 0, 5}};
  for (uint32_t v : {0, 1, 2, 3}) s.face_vertices.push_back(v);
  s.close_face();
  for (uint32_t v : {4, 5, 6}) s.face_vertices.push_back(v);
  s.close_face();
  EXPECT_EQ(exact::count_self_intersections(Mesh::from_soup(s)), 1u);
  s.points[4].z = 1e-300;  // now it stops just above
  EXPECT_EQ(exact::count_self_intersections(Mesh::from_soup(s)), 0u);
}

}  // namespace
}  // namespace meshpro
