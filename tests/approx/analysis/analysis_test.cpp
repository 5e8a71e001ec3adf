// Normals, curvature and the mesh report, against known geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "approx/analysis/mesh_report.h"
#include "approx/analysis/normals_curvature.h"
#include "approx/analysis/reversed_copies.h"
#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "test_support.h"

namespace meshpro {
namespace {

constexpr double kPi = 3.14159265358979323846;
using testing::mesh_path;

double total_defect(const Mesh& m) {
  const std::vector<double> d = vertex_angle_defects(m);
  return std::accumulate(d.begin(), d.end(), 0.0);
}

// A slab of unit voxels with `holes` square holes through it: a closed surface of genus `holes`.
Mesh slab_with_holes(int holes) {
  std::vector<std::array<int, 3>> cells;
  const int length = 2 * holes + 1;
  for (int x = 0; x < length; ++x)
    for (int y = 0; y < 3; ++y) {
      const bool hole = y == 1 && x % 2 == 1;
      if (!hole) cells.push_back({x, y, 0});
    }
  return voxel_surface(cells);
}

TEST(Normals, CubeFaceNormalsPointOutwardAlongTheAxes) {
  const Mesh m = read_mesh(mesh_path("cos426/cube.off"));
  const std::vector<Vec3> n = face_normals(m);
  ASSERT_EQ(n.size(), 6u);
  for (Index f = 0; f < 6; ++f) {
    // The face centre lies along its normal from the cube centre.
    Vec3 c;
    m.for_each_face_halfedge(f, [&](Index h) { c += m.position(m.to_vertex(h)) * 0.25; });
    EXPECT_NEAR(dot(n[f], c), 0.5, 1e-15);
    EXPECT_NEAR(norm(n[f]), 1.0, 1e-15);
  }
}

TEST(Normals, CubeVertexNormalsAreTheCornerDiagonals) {
  const Mesh m = read_mesh(mesh_path("cos426/cube.off"));
  const std::vector<Vec3> n = vertex_normals(m);
  for (Index v = 0; v < m.num_vertices(); ++v) {
    const Vec3 expected = normalized(m.position(v));
    EXPECT_NEAR(distance(n[v], expected), 0.0, 1e-15);
  }
}

TEST(Normals, SphereVertexNormalsAreRadial) {
  const Mesh m = geodesic_sphere(16, 2.0);
  const std::vector<Vec3> n = vertex_normals(m);
  for (Index v = 0; v < m.num_vertices(); ++v) EXPECT_GT(dot(n[v], normalized(m.position(v))), 0.9999);
}

TEST(GaussBonnet, AngleDefectsSumToTwoPiChiForGenusZeroOneTwo) {
  const Mesh sphere = geodesic_sphere(8);
  const Mesh cube = read_mesh(mesh_path("cos426/cube.off"));
  const Mesh torus_mesh = torus(24, 12, 2.0, 0.5, true);
  const Mesh genus_one = slab_with_holes(1);
  const Mesh genus_two = slab_with_holes(2);
  const Mesh bob = read_mesh(mesh_path("real/clean/bob_small.ply"));
  struct Case {
    const Mesh* mesh;
    long long genus;
  } cases[] = {{&sphere, 0}, {&cube, 0}, {&torus_mesh, 1}, {&genus_one, 1}, {&genus_two, 2}, {&bob, 1}};
  for (const Case& c : cases) {
    const MeshReport r = report_mesh(*c.mesh);
    EXPECT_TRUE(r.closed);
    EXPECT_EQ(r.genus, c.genus);
    EXPECT_EQ(r.euler_characteristic, 2 - 2 * c.genus);
    EXPECT_NEAR(total_defect(*c.mesh), 2 * kPi * (2 - 2 * c.genus), 1e-9);
  }
}

TEST(GaussBonnet, HoldsWithBoundaryToo) {
  // A sphere with two holes cut into it (chi = 0), and a flat square disk (chi = 1).
  PolygonSoup soup = geodesic_sphere(6).to_soup();
  PolygonSoup holed;
  holed.points = soup.points;
  for (size_t f = 0; f < soup.num_faces(); ++f) {
    if (f == 3 || f == 400) continue;
    holed.face_vertices.insert(holed.face_vertices.end(), soup.face_vertices.begin() + soup.face_offsets[f],
                               soup.face_vertices.begin() + soup.face_offsets[f + 1]);
    holed.close_face();
  }
  const Mesh two_holes = Mesh::from_soup(holed);
  EXPECT_EQ(report_mesh(two_holes).boundary_loops, 2u);
  EXPECT_EQ(report_mesh(two_holes).euler_characteristic, 0);
  EXPECT_NEAR(total_defect(two_holes), 0.0, 1e-9);
  PolygonSoup square;
  square.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.4, 0.6, 0}};
  for (auto f : {std::array<uint32_t, 3>{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}}) {
    square.face_vertices.insert(square.face_vertices.end(), f.begin(), f.end());
    square.close_face();
  }
  EXPECT_NEAR(total_defect(Mesh::from_soup(square)), 2 * kPi, 1e-12);
}

TEST(Curvature, FineSphereHasCurvatureOneOverRSquaredWithinTwoPercent) {
  const double r = 3.0;
  const Mesh m = geodesic_sphere(40, r);
  const std::vector<double> k = vertex_gaussian_curvature(m);
  for (double kv : k) EXPECT_NEAR(kv, 1.0 / (r * r), 0.02 / (r * r));
}

TEST(Curvature, TorusHasBothSigns) {
  const Mesh m = torus(64, 32, 2.0, 0.5, true);
  const std::vector<double> k = vertex_gaussian_curvature(m);
  // Outer equator: 1 / (r (R + r)) > 0; inner equator: -1 / (r (R - r)) < 0.
  const double outer = k[0], inner = k[16];
  EXPECT_NEAR(outer, 1.0 / (0.5 * 2.5), 0.05 * 1.0 / (0.5 * 2.5));
  EXPECT_NEAR(inner, -1.0 / (0.5 * 1.5), 0.05 * 1.0 / (0.5 * 1.5));
}

TEST(Analysis, AverageEdgeLengthsOfTheCubeAreOne) {
  const Mesh m = read_mesh(mesh_path("cos426/cube.off"));
  for (double l : vertex_average_edge_lengths(m)) EXPECT_DOUBLE_EQ(l, 1.0);
}

TEST(Report, CubeFacts) {
  const MeshReport r = report_mesh(read_mesh(mesh_path("cos426/cube.off")));
  EXPECT_EQ(r.vertices, 8u);
  EXPECT_EQ(r.edges, 12u);
  EXPECT_EQ(r.faces, 6u);
  EXPECT_EQ(r.faces_by_degree.at(4), 6u);
  EXPECT_DOUBLE_EQ(r.area, 6.0);
  EXPECT_DOUBLE_EQ(r.volume, 1.0);
  EXPECT_DOUBLE_EQ(r.box.radius(), std::sqrt(3.0) / 2);
  EXPECT_EQ(r.components, 1u);
}

TEST(Report, SphereVolumeAndArea) {
  const MeshReport r = report_mesh(geodesic_sphere(64, 1.0));
  EXPECT_NEAR(r.volume, 4.0 / 3.0 * kPi, 4e-3);
  EXPECT_NEAR(r.area, 4.0 * kPi, 4e-3);
}

TEST(Report, OpenMeshCountsItsBoundary) {
  const MeshReport r = report_mesh(read_mesh(mesh_path("real/holes/hole_capsule.off")));
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.boundary_edges, 28u);
  EXPECT_EQ(r.faces, 76u);
}

// A double-sided export cancels face by face, whatever the corners' indices (positions count) and
// the cycle's starting corner; a face twice the same way is not cancelled by one reversed copy.
TEST(ReversedCopies, EveryFaceOfADoubleSidedSoupHasOne) {
  const PolygonSoup cube = read_soup(mesh_path("cos426/cube.off"));
  EXPECT_FALSE(every_face_has_reversed_copy(cube));
  PolygonSoup two_sided = cube;
  for (size_t f = 0; f < cube.num_faces(); ++f) {
    // Each copy on fresh vertices at the same points, its cycle reversed and rotated by one.
    std::vector<uint32_t> face(cube.face_vertices.begin() + cube.face_offsets[f],
                               cube.face_vertices.begin() + cube.face_offsets[f + 1]);
    std::reverse(face.begin(), face.end());
    std::rotate(face.begin(), face.begin() + 1, face.end());
    for (uint32_t v : face) {
      two_sided.points.push_back(cube.points[v]);
      two_sided.face_vertices.push_back(static_cast<uint32_t>(two_sided.points.size() - 1));
    }
    two_sided.face_offsets.push_back(static_cast<uint32_t>(two_sided.face_vertices.size()));
  }
  EXPECT_TRUE(every_face_has_reversed_copy(two_sided));
  PolygonSoup once_more = two_sided;  // the first face a third time, the same way as at first
  once_more.face_vertices.insert(once_more.face_vertices.end(), cube.face_vertices.begin(),
                                 cube.face_vertices.begin() + cube.face_offsets[1]);
  once_more.face_offsets.push_back(static_cast<uint32_t>(once_more.face_vertices.size()));
  EXPECT_FALSE(every_face_has_reversed_copy(once_more));
  EXPECT_FALSE(every_face_has_reversed_copy(PolygonSoup{}));
}

}  // namespace
}  // namespace meshpro
