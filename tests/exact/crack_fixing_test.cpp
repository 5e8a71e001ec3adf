// Stitching cracks: seams with duplicated, jittered vertices and T-junctions close up, and which
// vertex is within eps of which is decided exactly.
#include "exact/crack_fixing.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "approx/analysis/components.h"
#include "approx/analysis/normals_curvature.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/mesh/bounding_box.h"
#include "approx/surfaces/primitive_shapes.h"
#include "exact/self_intersections.h"
#include "test_support.h"

namespace meshpro::exact {
namespace {
using meshpro::testing::is_valid;
using meshpro::testing::mesh_path;
using meshpro::testing::soup_of;

// The sphere cut into its 8 octants (by face centroid); each piece gets its own copies of the
// seam vertices, moved randomly by at most `jitter`.
Mesh cut_into_octants(const Mesh& sphere, double jitter) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> offset(-jitter / 2, jitter / 2);  // per axis: |move| < jitter
  PolygonSoup soup;
  std::vector<std::array<uint32_t, 8>> copy(sphere.num_vertices());
  for (auto& c : copy) c.fill(UINT32_MAX);
  for (Index f = 0; f < sphere.num_faces(); ++f) {
    const Vec3 c = face_centroid(sphere, f);
    const int piece = (c.x > 0) + 2 * (c.y > 0) + 4 * (c.z > 0);
    sphere.for_each_face_halfedge(f, [&](Index h) {
      const Index v = sphere.to_vertex(h);
      if (copy[v][piece] == UINT32_MAX) {
        copy[v][piece] = static_cast<uint32_t>(soup.points.size());
        soup.points.push_back(sphere.position(v) + Vec3{offset(rng), offset(rng), offset(rng)});
      }
      soup.face_vertices.push_back(copy[v][piece]);
    });
    soup.close_face();
  }
  return Mesh::from_soup(soup);
}

TEST(FixCracks, SphereCutAlongSeamsComesBackClosed) {
  const Mesh sphere = geodesic_sphere(8);
  for (double jitter : {1e-9, 1e-6, 1e-4}) {
    SCOPED_TRACE(jitter);
    Mesh pieces = cut_into_octants(sphere, jitter);
    ASSERT_GT(count_boundary_loops(pieces), 1u);
    const CrackReport r = fix_cracks(pieces, 1e-3);
    EXPECT_TRUE(is_valid(pieces));
    EXPECT_TRUE(pieces.is_closed());
    EXPECT_EQ(r.boundary_loops_after, 0u);
    EXPECT_EQ(pieces.num_vertices(), sphere.num_vertices());
    EXPECT_EQ(static_cast<long>(pieces.num_vertices()) - static_cast<long>(pieces.num_edges()) +
                  static_cast<long>(pieces.num_faces()),
              2);
  }
}

TEST(FixCracks, TJunctionIsStitched) {
  // One quad above the x axis; below it, two quads whose shared corner (0.5, 0) lies on the
  // upper quad's edge: a T-junction, with a gap of 1e-7.
  Mesh m = Mesh::from_soup(soup_of({{0, 0, 0},
                                    {1, 0, 0},
                                    {1, 1, 0},
                                    {0, 1, 0},
                                    {0, -1e-7, 0},
                                    {0.5, -1e-7, 0},
                                    {1, -1e-7, 0},
                                    {0, -1, 0},
                                    {0.5, -1, 0},
                                    {1, -1, 0}},
                                   {{0, 1, 2, 3}, {7, 8, 5, 4}, {8, 9, 6, 5}}));
  ASSERT_EQ(count_boundary_loops(m), 2u);
  const CrackReport r = fix_cracks(m, 1e-6);
  EXPECT_EQ(r.t_junctions, 1u);
  EXPECT_EQ(r.merged_vertices, 2u);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(count_boundary_loops(m), 1u);
  EXPECT_EQ(m.num_vertices(), 8u);
  EXPECT_EQ(m.num_edges(), 10u);  // the upper quad became a pentagon sharing both lower edges
}

TEST(FixCracks, ToleranceBelowTheGapLeavesItOpen) {
  const Mesh sphere = geodesic_sphere(6);
  Mesh pieces = cut_into_octants(sphere, 1e-3);
  const size_t loops = count_boundary_loops(pieces);
  fix_cracks(pieces, 1e-6);
  EXPECT_EQ(count_boundary_loops(pieces), loops);
  EXPECT_THROW(fix_cracks(pieces, 0), std::invalid_argument);
}

TEST(FixCracks, ShippedCrackMeshesStayValidAndDoNotOpen) {
  for (const char* path : {"real/cracks/cgal_incidence_3.off", "real/cracks/cgal_deg_border.off",
                           "real/cracks/cgal_nm_cubes.off", "real/cracks/cubevt.obj"}) {
    SCOPED_TRACE(path);
    Mesh m = read_mesh(mesh_path(path));
    const size_t before = count_boundary_loops(m);
    fix_cracks(m, 1e-6 * bounding_box(m).radius());
    EXPECT_TRUE(is_valid(m));
    EXPECT_LE(count_boundary_loops(m), before);
  }
}

// Which vertex is within eps of which, decided exactly. eps = 1/8: a vertex exactly eps from
// another is merged and the next double is not. And across a long, slightly slanted edge (from
// x = -1000 to 1000), a point at x = 0.3 at the largest y within eps of it (found here with CGAL's
// exact kernel) is inserted, and at the next double it is not: in doubles the foot of the
// perpendicular is rounded at the edge's scale, 1e-13, and the point is called outside.
TEST(FixCracks, DistancesAtEpsAreDecidedExactly) {
  const double eps = 0.125;
  auto merged = [&](double gap) {
    Mesh m = Mesh::from_soup(soup_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -gap, 0}, {1, -gap - 1, 0}, {1, -gap, 0}},
                                     {{0, 1, 2}, {3, 4, 5}}));
    return fix_cracks(m, eps).merged_vertices;
  };
  EXPECT_EQ(merged(eps), 2u);  // (0, 0) with (0, -eps), and (1, 0) with (1, -eps)
  EXPECT_EQ(merged(std::nextafter(eps, 1.0)), 0u);

  using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
  const Vec3 from{-1000, -2.1938145353255925, 0}, to{1000, 2.084602421623396, 0};
  const Epeck::Segment_2 edge({from.x, from.y}, {to.x, to.y});
  auto inside = [&](double y) { return CGAL::squared_distance(edge, Epeck::Point_2(0.3, y)) <= eps * eps; };
  double y = 0.07103599170542407;  // the largest inside, as a search over the doubles near it found
  ASSERT_TRUE(inside(y));
  ASSERT_FALSE(inside(std::nextafter(y, 1.0)));
  auto inserted = [&](double at) {
    Mesh m = Mesh::from_soup(
        soup_of({from, {1000, -1000, 0}, to, {0.3, at, 0}, {0, 1, 0}, {0.7, 5, 0}}, {{0, 1, 2}, {3, 5, 4}}));
    return fix_cracks(m, eps).t_junctions;
  };
  EXPECT_EQ(inserted(y), 1u);
  EXPECT_EQ(inserted(std::nextafter(y, 1.0)), 0u);
}

// Stitching that would flatten a face is refused, and the mesh is kept as it was: a sliver whose
// apex, 1e-7 above its base (an edge it shares), is merged into a vertex of another piece lying on
// the base's line.
TEST(FixCracks, StitchingThatFlattensAFaceIsRefused) {
  Mesh m = Mesh::from_soup(
      soup_of({{0.5, 0, 0}, {0.6, 1, 0}, {0.4, 1, 0}, {0, 0, 0}, {1, 0, 0}, {0.5, 1e-7, 0}, {0.5, -1, 0}},
              {{0, 1, 2}, {3, 4, 5}, {3, 6, 4}}));
  const size_t faces = m.num_faces(), vertices = m.num_vertices();
  EXPECT_THROW(fix_cracks(m, 1.5e-7), PreconditionError);
  EXPECT_EQ(m.num_faces(), faces);
  EXPECT_EQ(m.num_vertices(), vertices);
  EXPECT_NO_THROW(fix_cracks(m, 0.5e-7));  // within a smaller eps nothing merges
}

// Two squares with a crack of 0.01 between them, and a small upright triangle standing in the
// crack, apart from both. Merging the right square's rim onto the left's carries its faces over
// the triangle: a crossing the input did not have, refused; with the triangle away, it stitches.
TEST(FixCracks, StitchingThatMakesFacesCrossIsRefused) {
  const std::vector<Vec3> squares = {{0, 0, 0},    {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                     {1.01, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1.01, 1, 0}};
  const std::vector<std::vector<uint32_t>> faces = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}, {8, 9, 10}};
  auto with_triangle = [&](double x) {
    std::vector<Vec3> points = squares;
    points.insert(points.end(), {{x, 0.4, -0.5}, {x, 0.6, -0.5}, {x, 0.5, 0.5}});
    return Mesh::from_soup(soup_of(points, faces));
  };
  Mesh m = with_triangle(1.005);
  ASSERT_EQ(count_self_intersections(m), 0u);
  const size_t vertices = m.num_vertices();
  try {
    fix_cracks(m, 0.02);
    ADD_FAILURE() << "stitched across the triangle";
  } catch (const PreconditionError& e) {
    EXPECT_NE(std::string(e.what()).find("more face pairs cross"), std::string::npos) << e.what();
  }
  EXPECT_EQ(m.num_vertices(), vertices);
  Mesh away = with_triangle(3);
  const CrackReport r = fix_cracks(away, 0.02);
  EXPECT_EQ(r.merged_vertices, 2u);
  EXPECT_EQ(count_self_intersections(away), 0u);
}

}  // namespace
}  // namespace meshpro::exact
