// The mesh's edge collapse against OpenMesh's (the reference, linked only here and in benchmarks/):
// the same verdict of the link condition on every halfedge of closed meshes, and the same surface
// after a third of the vertices are collapsed away in both.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "approx/mesh/mesh.h"
#include "approx/surfaces/primitive_shapes.h"
#include "benchmarks/peers.h"
#include "test_support.h"

namespace meshpro {
namespace {

using bench::OpenMeshTri;
using bench::to_openmesh;
using testing::is_valid;

using Triangle = std::array<std::array<double, 3>, 3>;

// Each face as its three corner positions, rotated to start at the smallest: the surface, whatever
// the numbering.
std::vector<Triangle> triangles_of(const Mesh& m) {
  std::vector<Triangle> out;
  for (Index f = 0; f < m.num_faces(); ++f) {
    Triangle t;
    int k = 0;
    m.for_each_face_halfedge(f, [&](Index h) {
      const Vec3& p = m.position(m.to_vertex(h));
      t[k++] = {p.x, p.y, p.z};
    });
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Triangle> triangles_of(const OpenMeshTri& o) {
  std::vector<Triangle> out;
  for (auto f : o.faces()) {
    Triangle t;
    int k = 0;
    for (auto v : o.fv_range(f)) t[k++] = {o.point(v)[0], o.point(v)[1], o.point(v)[2]};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Whether a third corner of a triangle on h has valence 3: there OpenMesh allows a collapse that
// makes two faces equal (the inside of a tetrahedral bubble), and ours refuses it.
bool next_to_a_valence_three_corner(const Mesh& m, Index h) {
  for (Index side : {h, Mesh::opposite(h)}) {
    if (m.is_boundary_halfedge(side)) continue;
    if (m.valence(m.to_vertex(m.next(side))) == 3) return true;
  }
  return false;
}

OpenMeshTri::HalfedgeHandle their_halfedge(const OpenMeshTri& o, Index from, Index to) {
  return o.find_halfedge(o.vertex_handle(from), o.vertex_handle(to));
}

TEST(MeshEditingReference, TheLinkConditionAgreesWithOpenMeshOnEveryHalfedge) {
  for (const Mesh& m : {geodesic_sphere(6), torus(12, 8, 2, 0.5, true)}) {
    OpenMeshTri o = to_openmesh<OpenMeshTri>(m);  // is_collapse_ok tags vertices as it goes
    o.request_vertex_status();
    o.request_edge_status();
    size_t allowed = 0;
    for (Index h = 0; h < m.num_halfedges(); ++h) {
      const auto theirs = their_halfedge(o, m.from_vertex(h), m.to_vertex(h));
      ASSERT_TRUE(theirs.is_valid());
      EXPECT_EQ(m.is_collapse_ok(h), o.is_collapse_ok(theirs)) << "halfedge " << h;
      allowed += m.is_collapse_ok(h);
    }
    EXPECT_GT(allowed, m.num_halfedges() / 2);
  }
}

TEST(MeshEditingReference, CollapsingAThirdOfTheVerticesGivesOpenMeshsSurface) {
  for (const Mesh& start : {geodesic_sphere(10), torus(24, 12, 2, 0.5, true)}) {
    Mesh ours = start;
    OpenMeshTri theirs = to_openmesh<OpenMeshTri>(start);
    theirs.request_vertex_status();
    theirs.request_edge_status();
    theirs.request_face_status();
    const size_t target = start.num_vertices() / 3;
    size_t collapsed = 0;
    for (Index h = 0; h < ours.num_halfedges() && collapsed < target; h += 5) {
      if (ours.is_deleted_edge(Mesh::edge(h))) continue;
      const auto other = their_halfedge(theirs, ours.from_vertex(h), ours.to_vertex(h));
      ASSERT_TRUE(other.is_valid());
      const bool ok = ours.is_collapse_ok(h);
      if (ok != theirs.is_collapse_ok(other)) {
        EXPECT_TRUE(!ok && next_to_a_valence_three_corner(ours, h)) << "halfedge " << h;
        continue;
      }
      if (!ok) continue;
      ours.collapse_edge(h);
      theirs.collapse(other);
      ++collapsed;
    }
    EXPECT_EQ(collapsed, target);
    ours.garbage_collection();
    theirs.garbage_collection();
    EXPECT_TRUE(is_valid(ours));
    EXPECT_EQ(ours.num_vertices(), theirs.n_vertices());
    EXPECT_EQ(ours.num_faces(), theirs.n_faces());
    EXPECT_EQ(triangles_of(ours), triangles_of(theirs));
  }
}

}  // namespace
}  // namespace meshpro
