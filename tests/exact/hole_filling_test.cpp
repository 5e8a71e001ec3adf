// Hole filling: holes of 3 to 1000 boundary vertices, planar and not, with islands, on triangle
// and quad meshes, come back closed with well-shaped patches.
#include "exact/hole_filling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "approx/analysis/normals_curvature.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "exact/self_intersections.h"
#include "exact/volume.h"
#include "test_support.h"

namespace meshpro::exact {
namespace {
using meshpro::testing::is_valid;
using meshpro::testing::mesh_path;

// The mesh without the faces `remove` selects (by centroid).
template <class Predicate>
Mesh without(const Mesh& m, Predicate remove) {
  PolygonSoup soup;
  soup.points = m.positions();
  for (Index f = 0; f < m.num_faces(); ++f) {
    if (remove(face_centroid(m, f))) continue;
    m.for_each_face_halfedge(f, [&](Index h) { soup.face_vertices.push_back(m.to_vertex(h)); });
    soup.close_face();
  }
  return Mesh::from_soup(soup);
}

size_t boundary_vertex_count(const Mesh& m) {
  size_t n = 0;
  for (Index v = 0; v < m.num_vertices(); ++v) n += !m.is_isolated(v) && m.is_boundary_vertex(v);
  return n;
}

// The smallest corner angle (degrees) among the faces using a vertex added by the filling. The
// bound asserted is 5 degrees (the smallest measured here, on the saddle or band patches, is 5.8).
double min_patch_angle(const Mesh& m, size_t original_vertices) {
  double smallest = 180;
  for (Index f = 0; f < m.num_faces(); ++f) {
    bool patch = false;
    m.for_each_face_halfedge(f, [&](Index h) { patch |= m.to_vertex(h) >= original_vertices; });
    if (!patch) continue;
    m.for_each_face_halfedge(f, [&](Index h) {
      const Vec3& p = m.position(m.from_vertex(h));
      const Vec3& q = m.position(m.to_vertex(h));
      const Vec3& r = m.position(m.to_vertex(m.next(h)));
      const Vec3 a = p - q, b = r - q;
      smallest = std::min(smallest, std::acos(std::clamp(dot(a, b) / (norm(a) * norm(b)), -1.0, 1.0)) * 180 / M_PI);
    });
  }
  return smallest;
}

// An open cylinder of n segments: bottom closed by a fan, top rim a planar hole of n vertices.
Mesh open_cylinder(int n) {
  PolygonSoup s;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    s.points.push_back({std::cos(a), std::sin(a), 0});
    s.points.push_back({std::cos(a), std::sin(a), 1});
  }
  s.points.push_back({0, 0, 0});
  for (int i = 0; i < n; ++i) {
    const uint32_t j = (i + 1) % n;
    s.face_vertices.insert(s.face_vertices.end(),
                           {uint32_t(2 * i), uint32_t(2 * j), uint32_t(2 * j + 1), uint32_t(2 * i + 1)});
    s.close_face();
    s.face_vertices.insert(s.face_vertices.end(), {uint32_t(2 * n), uint32_t(2 * j), uint32_t(2 * i)});
    s.close_face();
  }
  return Mesh::from_soup(s);
}

void expect_filled(Mesh m, size_t expected_holes, double min_angle_bound) {
  const size_t original = m.num_vertices();
  const HoleFillingReport r = fill_holes(m);
  EXPECT_EQ(r.holes, expected_holes);
  EXPECT_TRUE(is_valid(m));
  EXPECT_TRUE(m.is_closed());
  EXPECT_EQ(count_self_intersections(m), 0u);
  if (r.vertices_added > 0) {
    EXPECT_GT(min_patch_angle(m, original), min_angle_bound);
  }
}

TEST(FillHoles, HolesOfThreeToAThousandBoundaryVertices) {
  const Mesh sphere = geodesic_sphere(16);
  double top = -1;
  for (Index f = 0; f < sphere.num_faces(); ++f) top = std::max(top, face_centroid(sphere, f).z);
  size_t at_top = 0;
  const Mesh one_triangle = without(sphere, [&](const Vec3& c) { return c.z == top && at_top++ == 0; });
  ASSERT_EQ(boundary_vertex_count(one_triangle), 3u);
  expect_filled(one_triangle, 1, 0);
  for (double z : {0.9, 0.5, 0.0}) {
    SCOPED_TRACE(z);
    expect_filled(without(sphere, [z](const Vec3& c) { return c.z > z; }), 1, 5);
  }
  const Mesh cylinder = open_cylinder(1000);
  ASSERT_EQ(boundary_vertex_count(cylinder), 1000u);
  expect_filled(cylinder, 1, 5);
}

TEST(FillHoles, APlanarHolesPatchIsPlanar) {
  Mesh m = open_cylinder(200);
  const size_t original = m.num_vertices();
  fill_holes(m);
  ASSERT_GT(m.num_vertices(), original);
  for (Index v = original; v < m.num_vertices(); ++v) EXPECT_NEAR(m.position(v).z, 1.0, 1e-9);
}

TEST(FillHoles, NonPlanarRimsAndIslands) {
  const Mesh sphere = geodesic_sphere(16);
  // A saddle-shaped rim.
  expect_filled(without(sphere, [](const Vec3& c) { return c.z > 0.4 + 0.4 * c.x * c.y; }), 1, 5);
  // A band removed: the cap above it is an island inside the hole; each loop fills.
  expect_filled(without(sphere, [](const Vec3& c) { return c.z > 0.2 && c.z < 0.5; }), 2, 5);
}

// The patches are added in place: every face and vertex of the input is kept as it was, with its
// index, and only faces and vertices after them are new.
TEST(FillHoles, KeepsEveryInputFaceAndVertexWithItsIndex) {
  const Mesh holed = without(geodesic_sphere(16), [](const Vec3& c) { return c.z > 0.5 || c.z < -0.7; });
  Mesh m = holed;
  const HoleFillingReport r = fill_holes(m);
  EXPECT_EQ(r.holes, 2u);
  EXPECT_TRUE(is_valid(m));
  EXPECT_TRUE(m.is_closed());
  EXPECT_EQ(m.num_faces(), holed.num_faces() + r.faces_added);
  EXPECT_EQ(m.num_vertices(), holed.num_vertices() + r.vertices_added);
  for (Index v = 0; v < holed.num_vertices(); ++v) ASSERT_EQ(m.position(v), holed.position(v));
  const PolygonSoup before = holed.to_soup(), after = m.to_soup();
  ASSERT_GE(after.face_vertices.size(), before.face_vertices.size());
  EXPECT_TRUE(std::equal(before.face_vertices.begin(), before.face_vertices.end(), after.face_vertices.begin()));
  EXPECT_EQ(count_self_intersections(m), 0u);
}

// The unit cube without its top face (open at z = 1), in quads, outward.
Mesh open_top_cube() {
  return Mesh::from_soup(
      testing::soup_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
                       {{0, 3, 2, 1}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}));
}

// A closed axis-aligned box, outward.
Mesh closed_box(const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> p;
  for (int k = 0; k < 8; ++k) p.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
  return Mesh::from_soup(
      testing::soup_of(p, {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}));
}

// A bar rising through the open top of a box: every patch over the top's rim crosses the bar (the
// rim links it), so the filled mesh is cut along the crossings: the union of the box and the bar.
TEST(FillHoles, APatchThatEveryShapeCrossesIsCutAlongTheCrossings) {
  Mesh m = testing::joined(open_top_cube(), closed_box({0.4, 0.4, 0.5}, {0.6, 0.6, 2}));
  std::vector<std::string> notes;
  const HoleFillingReport r = fill_holes(m, [&](const std::string& line) { notes.push_back(line); });
  EXPECT_EQ(r.cut_holes, 1u);
  EXPECT_TRUE(is_valid(m));
  EXPECT_TRUE(m.is_closed());
  EXPECT_EQ(count_self_intersections(m), 0u);
  EXPECT_NEAR(exact_volume(m), 1 + 0.2 * 0.2 * 1, 1e-12);
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes.back().find("every patch shape crosses the mesh"), std::string::npos) << notes.back();
}

// A small box inside the bulge a faired patch makes over a jagged (non-planar) hole in a sphere,
// above where a flat patch would pass: the smooth patch crosses it, and the hole is filled again
// in the next shape, which does not.
TEST(FillHoles, APatchThatCrossesIsMadeAgainInAnotherShape) {
  const Mesh sphere = testing::sphere_with_hole(8, 0.8);
  double rim_top = -1;
  for (Index v = 0; v < sphere.num_vertices(); ++v)
    if (sphere.is_boundary_vertex(v)) rim_top = std::max(rim_top, sphere.position(v).z);
  ASSERT_LT(rim_top, 0.95);
  Mesh m = testing::joined(sphere, closed_box({-0.05, -0.05, rim_top + 0.03}, {0.05, 0.05, 0.99}));
  const size_t input_faces = m.num_faces();
  const HoleFillingReport r = fill_holes(m);
  EXPECT_EQ(r.holes, 1u);
  EXPECT_GE(r.reshaped, 1u);
  EXPECT_EQ(r.cut_holes, 0u);
  EXPECT_TRUE(m.is_closed());
  EXPECT_EQ(count_self_intersections(m), 0u);
  EXPECT_GT(m.num_faces(), input_faces);
}

// A flat sheet cannot be closed without a patch lying on it: refused, the mesh unchanged.
TEST(FillHoles, AFlatSheetIsRefusedUnchanged) {
  PolygonSoup sheet;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) sheet.points.push_back({i * 0.25, j * 0.25, 0});
  for (uint32_t j = 0; j < 4; ++j)
    for (uint32_t i = 0; i < 4; ++i) {
      const uint32_t a = j * 5 + i;
      sheet.face_vertices.insert(sheet.face_vertices.end(), {a, a + 1, a + 6, a + 5});
      sheet.close_face();
    }
  Mesh m = Mesh::from_soup(sheet);
  const size_t faces = m.num_faces();
  try {
    fill_holes(m);
    ADD_FAILURE() << "a flat sheet was closed";
  } catch (const PreconditionError& e) {
    EXPECT_NE(std::string(e.what()).find("is flat"), std::string::npos) << e.what();
  }
  EXPECT_EQ(m.num_faces(), faces);
  EXPECT_FALSE(m.is_closed());
}

// The scans the issue names, from ../shared/meshes when it is there (their sources give no licence
// to redistribute them, so they are not shipped): each filled closed with no crossing, or (the
// alligator, a flat sheet whose one loop is its outline) refused with the reason.
TEST(FillHoles, SharedScansAreFilledWithoutCrossings) {
  const std::filesystem::path shared = std::filesystem::path(MESHPRO_TEST_DATA) / "../../../shared/meshes/real/holes";
  if (!std::filesystem::exists(shared)) GTEST_SKIP() << "../shared/meshes is not here";
  for (const char* name : {"stanford-bunny.obj", "lion.off"}) {
    SCOPED_TRACE(name);
    Mesh m = read_mesh((shared / name).string());
    ASSERT_EQ(count_self_intersections(m), 0u);
    fill_holes(m);
    EXPECT_TRUE(m.is_closed());
    EXPECT_EQ(count_self_intersections(m), 0u);
  }
  Mesh alligator = read_mesh((shared / "alligator.obj").string());
  EXPECT_THROW(fill_holes(alligator), PreconditionError);
}

TEST(FillHoles, QuadMeshWithThreeHoles) { expect_filled(read_mesh(mesh_path("real/holes/hole_capsule.off")), 3, 5); }

}  // namespace
}  // namespace meshpro::exact
