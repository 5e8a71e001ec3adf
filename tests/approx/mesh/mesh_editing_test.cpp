// The mesh's Euler operations: split_edge, insert_edge, collapse_edge with its link condition,
// garbage collection, and close_borders / reopen_borders, checked by exact counts, positions and
// the full structural check.
#include <gtest/gtest.h>

#include <algorithm>

#include "approx/analysis/mesh_report.h"
#include "approx/mesh/mesh.h"
#include "approx/surfaces/primitive_shapes.h"
#include "test_support.h"

namespace meshpro {
namespace {

using testing::is_valid;
using testing::soup_of;

Mesh tetrahedron() {
  return Mesh::from_soup(
      soup_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}));
}

Mesh octahedron() {
  return Mesh::from_soup(
      soup_of({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
              {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}}));
}

std::vector<Index> corners(const Mesh& m, Index f) {
  std::vector<Index> out;
  m.for_each_face_halfedge(f, [&](Index h) { out.push_back(m.to_vertex(h)); });
  return out;
}

TEST(MeshEditing, SplitEdgeOfAnOpenTriangleGivesAQuadWithTheNewCorner) {
  Mesh m = Mesh::from_soup(soup_of({{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}, {{0, 1, 2}}));
  const Index h = m.find_halfedge(0, 1);
  ASSERT_NE(h, kInvalid);
  const Index v = m.split_edge(h, {1, 0, 0});
  EXPECT_EQ(v, 3u);
  EXPECT_EQ(m.to_vertex(h), v);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(m.num_faces(), 1u);
  EXPECT_EQ(corners(m, 0), (std::vector<Index>{0, 3, 1, 2}));
  EXPECT_TRUE(m.is_boundary_vertex(v));
  EXPECT_EQ(m.position(v), (Vec3{1, 0, 0}));
  EXPECT_EQ(m.valence(v), 2u);
}

TEST(MeshEditing, SplittingATetrahedronEdgeAndBothItsTrianglesKeepsTheSolid) {
  Mesh m = tetrahedron();
  const double volume = report_mesh(m).volume;
  const Index h = m.find_halfedge(1, 2);
  const Index v = m.split_edge(h, (m.position(1) + m.position(2)) * 0.5);
  for (const Index into_v : {h, m.prev(Mesh::opposite(h))}) m.insert_edge(into_v, m.next(m.next(into_v)));
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(m.num_vertices(), 5u);
  EXPECT_EQ(m.num_edges(), 9u);
  EXPECT_EQ(m.num_faces(), 6u);
  EXPECT_EQ(m.valence(v), 4u);
  const MeshReport r = report_mesh(m);
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(r.euler_characteristic, 2);
  EXPECT_DOUBLE_EQ(r.volume, volume);
  for (Index f = 0; f < m.num_faces(); ++f) EXPECT_EQ(m.face_degree(f), 3u);
}

TEST(MeshEditing, NoEdgeOfATetrahedronMayCollapse) {
  const Mesh m = tetrahedron();
  for (Index h = 0; h < m.num_halfedges(); ++h) EXPECT_FALSE(m.is_collapse_ok(h)) << h;
}

TEST(MeshEditing, CollapsingAnOctahedronEdgeLeavesFiveVerticesInOrder) {
  Mesh m = octahedron();
  const Index h = m.find_halfedge(4, 0);  // vertex 4 (the top) into vertex 0
  ASSERT_TRUE(m.is_collapse_ok(h));
  m.collapse_edge(h);
  EXPECT_TRUE(m.has_garbage());
  EXPECT_TRUE(m.is_deleted_vertex(4));
  m.garbage_collection();
  EXPECT_FALSE(m.has_garbage());
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(m.num_vertices(), 5u);
  EXPECT_EQ(m.num_edges(), 9u);
  EXPECT_EQ(m.num_faces(), 6u);
  // The survivors keep their order: 0 1 2 3 5 become 0 1 2 3 4.
  const std::vector<Vec3> expected = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, -1}};
  EXPECT_EQ(m.positions(), expected);
  EXPECT_EQ(m.valence(0), 4u);
  EXPECT_EQ(report_mesh(m).euler_characteristic, 2);
  EXPECT_TRUE(m.is_closed());
}

TEST(MeshEditing, AnInteriorEdgeBetweenTwoBoundaryVerticesMayNotCollapse) {
  // Two triangles on a square: the diagonal joins two boundary vertices.
  const Mesh m = Mesh::from_soup(soup_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}));
  EXPECT_FALSE(m.is_collapse_ok(m.find_halfedge(0, 2)));
  EXPECT_TRUE(m.is_collapse_ok(m.find_halfedge(0, 1)));
}

TEST(MeshEditing, CollapsingAQuadEdgeLeavesATriangle) {
  Mesh m = box_grid(1);
  const Index h = m.find_halfedge(m.to_vertex(m.face_halfedge(0)), m.to_vertex(m.next(m.face_halfedge(0))));
  ASSERT_NE(h, kInvalid);
  ASSERT_TRUE(m.is_collapse_ok(Mesh::opposite(h)));
  m.collapse_edge(Mesh::opposite(h));
  m.garbage_collection();
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(m.num_vertices(), 7u);
  EXPECT_EQ(m.num_faces(), 6u);
  std::vector<size_t> degrees;
  for (Index f = 0; f < m.num_faces(); ++f) degrees.push_back(m.face_degree(f));
  EXPECT_EQ(std::count(degrees.begin(), degrees.end(), 3u), 2);
  EXPECT_EQ(report_mesh(m).euler_characteristic, 2);
}

TEST(MeshEditing, CollapsingTheLastTriangleOfASheetLeavesItsVerticesAlone) {
  Mesh m = Mesh::from_soup(soup_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}));
  const Index h = m.find_halfedge(1, 0);
  ASSERT_TRUE(m.is_collapse_ok(h));
  m.collapse_edge(h);
  m.garbage_collection();
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(m.num_faces(), 0u);
  EXPECT_EQ(m.num_edges(), 0u);
  EXPECT_EQ(m.num_vertices(), 2u);
  EXPECT_TRUE(m.is_isolated(0) && m.is_isolated(1));
}

TEST(MeshEditing, ManyCollapsesOnASphereKeepItAClosedManifoldSphere) {
  Mesh m = geodesic_sphere(8);
  size_t collapsed = 0;
  for (Index h = 0; h < m.num_halfedges() && collapsed < 200; h += 7) {
    if (m.is_deleted_edge(Mesh::edge(h)) || !m.is_collapse_ok(h)) continue;
    m.collapse_edge(h);
    ++collapsed;
  }
  EXPECT_EQ(collapsed, 200u);
  m.garbage_collection();
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(m.num_vertices(), 642u - 200u);
  EXPECT_EQ(m.num_faces(), 1280u - 400u);
  EXPECT_TRUE(m.is_closed());
  EXPECT_EQ(report_mesh(m).euler_characteristic, 2);
}

// The octahedron without its two faces at vertex 5's side 0-2 and 2-1: an open mesh with one
// border loop 2 -> 0 -> 5 -> 1 -> 2 (face order kept).
Mesh octahedron_without_two_faces() {
  return Mesh::from_soup(soup_of({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
                                 {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {3, 1, 5}, {0, 3, 5}}));
}

TEST(MeshEditing, CloseBordersWithTheMissingFacesGivesTheClosedOctahedron) {
  Mesh m = octahedron_without_two_faces();
  ASSERT_FALSE(m.is_closed());
  const auto closing = m.close_borders({}, {{2, 0, 5}, {1, 2, 5}});
  ASSERT_TRUE(closing.has_value());
  EXPECT_TRUE(is_valid(m));
  EXPECT_TRUE(m.is_closed());
  EXPECT_EQ(m.num_faces(), 8u);
  EXPECT_EQ(m.num_edges(), 12u);
  EXPECT_EQ(corners(m, 6), (std::vector<Index>{0, 5, 2}));
  EXPECT_EQ(report_mesh(m).euler_characteristic, 2);
}

TEST(MeshEditing, CloseBordersWithANewCentreVertexAndReopenRestoresTheMesh) {
  Mesh m = octahedron_without_two_faces();
  const Mesh before = m;
  // A new vertex 6 in the hole, fanned to the four rim vertices.
  const auto closing = m.close_borders({{0.2, 0.2, -0.6}}, {{2, 0, 6}, {0, 5, 6}, {5, 1, 6}, {1, 2, 6}});
  ASSERT_TRUE(closing.has_value());
  EXPECT_TRUE(is_valid(m));
  EXPECT_TRUE(m.is_closed());
  EXPECT_EQ(m.num_vertices(), 7u);
  EXPECT_EQ(m.num_faces(), 10u);
  EXPECT_EQ(m.position(6), (Vec3{0.2, 0.2, -0.6}));
  EXPECT_EQ(report_mesh(m).euler_characteristic, 2);
  m.reopen_borders(*closing);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(m.to_soup().face_vertices, before.to_soup().face_vertices);
  EXPECT_EQ(m.num_halfedges(), before.num_halfedges());
  for (Index h = 0; h < m.num_halfedges(); ++h) {
    EXPECT_EQ(m.next(h), before.next(h));
    EXPECT_EQ(m.face(h), before.face(h));
  }
}

TEST(MeshEditing, CloseBordersRefusesFacesThatDoNotFitTheBorder) {
  Mesh m = octahedron_without_two_faces();
  const Mesh before = m;
  // Against the border's direction (the loop reversed).
  EXPECT_FALSE(m.close_borders({}, {{0, 2, 5}, {2, 1, 5}}).has_value());
  // Only part of the loop: the border would be cut in two.
  EXPECT_FALSE(m.close_borders({}, {{2, 0, 5}}).has_value());
  // On a side that already has a face.
  EXPECT_FALSE(m.close_borders({}, {{2, 0, 4}}).has_value());
  // A new point no triangle uses, and a corner out of range.
  EXPECT_FALSE(m.close_borders({{0, 0, 0}}, {{2, 0, 5}, {1, 2, 5}}).has_value());
  EXPECT_FALSE(m.close_borders({}, {{2, 0, 9}}).has_value());
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(m.num_faces(), before.num_faces());
  EXPECT_FALSE(m.is_closed());
}

TEST(MeshEditing, CloseBordersRefusesToDoubleALoneTriangle) {
  Mesh m = Mesh::from_soup(soup_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}));
  EXPECT_FALSE(m.close_borders({}, {{0, 2, 1}}).has_value());
  EXPECT_EQ(m.num_faces(), 1u);
}

}  // namespace
}  // namespace meshpro
