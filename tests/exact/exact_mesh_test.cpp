// The exact mesh's conversions: the connectivity copied from a double mesh, and the results the
// arrangement builds, must be valid CGAL halfedge meshes (CGAL's own check), with the same counts.
#include "exact/exact_mesh.h"

#include <CGAL/boost/graph/helpers.h>
#include <gtest/gtest.h>

#include "approx/surfaces/primitive_shapes.h"
#include "approx/warps/translate_scale_rotate.h"
#include "exact/boolean.h"
#include "exact/crop.h"
#include "exact/exact_mesh_impl.h"
#include "test_support.h"

namespace meshpro::exact {
namespace {

size_t border_halfedges(const SurfaceMesh& m) {
  size_t n = 0;
  for (auto h : m.halfedges()) n += m.is_border(h);
  return n;
}

void expect_same_counts_and_valid(const Mesh& mesh) {
  const ExactMesh exact(mesh);
  const SurfaceMesh& m = exact.impl().surface();
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
  EXPECT_EQ(m.number_of_vertices(), mesh.num_vertices());
  EXPECT_EQ(m.number_of_edges(), mesh.num_edges());
  EXPECT_EQ(m.number_of_faces(), mesh.num_faces());
  size_t boundary = 0;
  for (Index h = 0; h < mesh.num_halfedges(); ++h) boundary += mesh.is_boundary_halfedge(h);
  EXPECT_EQ(border_halfedges(m), boundary);
  for (auto v : m.vertices()) {
    const auto h = m.halfedge(v);
    EXPECT_EQ(m.target(h), v);  // incoming
    bool on_border = false;
    for (auto g : CGAL::halfedges_around_target(h, m)) on_border |= m.is_border(g);
    if (on_border) {
      EXPECT_TRUE(m.is_border(h)) << "a border vertex's halfedge must be a border one";
    }
  }
  EXPECT_TRUE(exact_volume(exact) == exact_volume(ExactMesh(mesh, true)) || !mesh.is_closed());
}

TEST(ExactMesh, CopiedConnectivityIsValid) {
  expect_same_counts_and_valid(axis_box({0, 0, 0}, {1, 2, 3}));  // quads
  expect_same_counts_and_valid(geodesic_sphere(4));
  expect_same_counts_and_valid(torus(12, 8, 2, 0.5, false));
  PolygonSoup open = axis_box({0, 0, 0}, {1, 1, 1}).to_soup();
  open.face_offsets.pop_back();  // one face missing: a border loop of four
  open.face_vertices.resize(open.face_offsets.back());
  expect_same_counts_and_valid(Mesh::from_soup(open));
}

TEST(ExactMesh, ArrangementResultsAreValidMeshes) {
  const Mesh cube = axis_box({0, 0, 0}, {1, 1, 1});
  for (const Vec3& offset : {Vec3{0.5, 0.3, 0.2}, Vec3{1, 1, 0}, Vec3{1, 1, 1}}) {  // crossing, edge, corner
    SCOPED_TRACE(offset.x + offset.y + offset.z);
    Mesh moved = cube;
    translate(moved, offset);
    ExactMesh a(cube), b(moved);
    prepare_solid(a, "-test", "a");
    prepare_solid(b, "-test", "b");
    boolean(a, b, BooleanOp::Union);
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(a.impl().surface()));
    EXPECT_TRUE(a.is_closed());
    EXPECT_EQ(exact_volume(a).to_double(), offset.x == 0.5 ? 2 - 0.5 * 0.7 * 0.8 : 2.0);
  }
}

TEST(ExactMesh, CropResultsBuiltDirectlyAreValidMeshes) {
  // Open (a border loop where the plane cuts), capped, and cut through vertices and edges.
  const Mesh sphere = geodesic_sphere(6);
  for (const bool cap : {false, true})
    for (const double d : {0.1, 0.0}) {
      SCOPED_TRACE(std::to_string(cap) + " " + std::to_string(d));
      ExactMesh e(sphere);
      crop(e, 0, 0, 1, d, cap);
      const SurfaceMesh& m = e.impl().surface();
      EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
      EXPECT_EQ(e.is_closed(), cap);
      EXPECT_GT(m.number_of_faces(), sphere.num_faces() / 3);
    }
}

}  // namespace
}  // namespace meshpro::exact
