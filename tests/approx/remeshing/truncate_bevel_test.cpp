#include "approx/remeshing/truncate_bevel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "approx/analysis/mesh_report.h"
#include "approx/analysis/normals_curvature.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "test_support.h"

namespace meshpro {
namespace {

using testing::is_valid;
using testing::mesh_path;

struct Counts {
  size_t v, e, f;
};

Counts counts(const Mesh& m) { return {m.num_vertices(), m.num_edges(), m.num_faces()}; }

// The largest distance of a face's corners from the plane through its centroid along its normal.
double worst_non_planarity(const Mesh& m) {
  double worst = 0;
  for (Index f = 0; f < m.num_faces(); ++f) {
    const Vec3 n = normalized(face_area_vector(m, f));
    Vec3 c;
    size_t k = 0;
    m.for_each_face_halfedge(f, [&](Index h) {
      c += m.position(m.to_vertex(h));
      ++k;
    });
    c = c / static_cast<double>(k);
    m.for_each_face_halfedge(
        f, [&](Index h) { worst = std::max(worst, std::abs(dot(m.position(m.to_vertex(h)) - c, n))); });
  }
  return worst;
}

// Closed, oriented like the input (the sample tetrahedron is listed inward), and planar to the
// precision of the input's coordinates: the dodecahedron and icosahedron files give 6 to 7
// significant digits, so their solids are regular only to about 1e-7.
void expect_solid(const Mesh& m, double input_volume, double planarity) {
  EXPECT_TRUE(is_valid(m));
  EXPECT_TRUE(m.is_closed());
  EXPECT_GT(report_mesh(m).volume * input_volume, 0);
  EXPECT_LT(worst_non_planarity(m), planarity);
}

double planarity_for(const char* file) {
  return std::string(file).find("dodeca") != std::string::npos || std::string(file).find("ico") != std::string::npos
             ? 1e-7
             : 1e-12;
}

TEST(Truncate, PlatonicSolidsGiveTheArchimedeanCounts) {
  const struct {
    const char* file;
    Counts expected;
  } cases[] = {
      {"cos426/tetra.off", {12, 18, 8}},    // truncated tetrahedron
      {"cos426/cube.off", {24, 36, 14}},    // truncated cube
      {"cos426/octa.off", {24, 36, 14}},    // truncated octahedron
      {"cos426/dodeca.off", {60, 90, 32}},  // truncated dodecahedron
      {"cos426/ico.off", {60, 90, 32}},     // truncated icosahedron
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    Mesh m = read_mesh(mesh_path(c.file));
    const double volume = report_mesh(m).volume;
    truncate(m, 0.3);
    const Counts got = counts(m);
    EXPECT_EQ(got.v, c.expected.v);
    EXPECT_EQ(got.e, c.expected.e);
    EXPECT_EQ(got.f, c.expected.f);
    expect_solid(m, volume, planarity_for(c.file));
    EXPECT_LT(std::abs(report_mesh(m).volume), std::abs(volume));
  }
}

TEST(Truncate, AtOneHalfTheCutsMeet) {
  Mesh cube = read_mesh(mesh_path("cos426/cube.off"));
  truncate(cube, 0.5);  // cuboctahedron
  EXPECT_EQ(cube.num_vertices(), 12u);
  EXPECT_EQ(cube.num_edges(), 24u);
  EXPECT_EQ(cube.num_faces(), 14u);
  expect_solid(cube, 1.0, 1e-12);
  Mesh tetra = read_mesh(mesh_path("cos426/tetra.off"));
  truncate(tetra, 0.5);  // octahedron
  EXPECT_EQ(tetra.num_vertices(), 6u);
  EXPECT_EQ(tetra.num_faces(), 8u);
}

TEST(Truncate, CubeVolumeLosesEightCornerTetrahedra) {
  Mesh cube = read_mesh(mesh_path("cos426/cube.off"));
  truncate(cube, 0.25);
  // Each corner cut is a right tetrahedron with legs 0.25: volume 0.25^3 / 6.
  EXPECT_NEAR(report_mesh(cube).volume, 1.0 - 8 * std::pow(0.25, 3) / 6, 1e-12);
}

TEST(Truncate, RefusesTOutOfRangeAndOpenMeshes) {
  Mesh cube = read_mesh(mesh_path("cos426/cube.off"));
  EXPECT_THROW(truncate(cube, 0.7), std::invalid_argument);
  EXPECT_THROW(truncate(cube, -0.1), std::invalid_argument);
  Mesh open = read_mesh(mesh_path("real/holes/hole_capsule.off"));
  EXPECT_THROW(truncate(open, 0.2), PreconditionError);
}

TEST(Bevel, CubeGives48_72_26WithPlanarFaces) {
  Mesh m = read_mesh(mesh_path("cos426/cube.off"));
  bevel(m, 0.25);
  EXPECT_EQ(m.num_vertices(), 48u);
  EXPECT_EQ(m.num_edges(), 72u);
  EXPECT_EQ(m.num_faces(), 26u);
  expect_solid(m, 1.0, 1e-12);
  size_t by_degree[9] = {0};
  for (Index f = 0; f < m.num_faces(); ++f) ++by_degree[std::min<size_t>(m.face_degree(f), 8)];
  EXPECT_EQ(by_degree[8], 6u);   // the faces, two corners per original corner
  EXPECT_EQ(by_degree[4], 12u);  // edge quads
  EXPECT_EQ(by_degree[6], 8u);   // vertex caps: two corners per incident face
}

TEST(Bevel, EveryPlatonicSolidStaysAPlanarClosedSolid) {
  for (const char* f : {"cos426/tetra.off", "cos426/octa.off", "cos426/dodeca.off", "cos426/ico.off"}) {
    SCOPED_TRACE(f);
    Mesh m = read_mesh(mesh_path(f));
    const size_t v = m.num_vertices(), e = m.num_edges(), faces = m.num_faces();
    const double volume = report_mesh(m).volume;
    bevel(m, 0.2);
    EXPECT_EQ(m.num_vertices(), 4 * e);
    EXPECT_EQ(m.num_faces(), faces + e + v);
    expect_solid(m, volume, planarity_for(f));
  }
}

}  // namespace
}  // namespace meshpro
