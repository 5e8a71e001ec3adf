// Building the mesh from polygon soups: what is repaired, what is counted, and that the result
// always satisfies the structure's invariants.
#include "approx/mesh/mesh.h"

#include <gtest/gtest.h>

#include <limits>

#include "approx/analysis/components.h"
#include "approx/analysis/mesh_report.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "test_support.h"

namespace meshpro {
namespace {

using testing::is_valid;
using testing::mesh_path;
using testing::soup_of;

const std::vector<Vec3> kTetra = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

TEST(MeshBuild, TetrahedronIsClosedWithExactCounts) {
  BuildReport r;
  const Mesh m = Mesh::from_soup(soup_of(kTetra, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}), &r);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(m.num_vertices(), 4u);
  EXPECT_EQ(m.num_edges(), 6u);
  EXPECT_EQ(m.num_faces(), 4u);
  EXPECT_TRUE(m.is_closed());
  EXPECT_FALSE(r.any_repair());
  for (Index v = 0; v < 4; ++v) EXPECT_EQ(m.valence(v), 3u);
}

// The fast path builds exactly what the repairing builder builds when nothing needs repair.
TEST(ClosedManifoldBuild, AgreesWithTheRepairingBuilderOnCleanSoups) {
  for (const Mesh& reference :
       {Mesh::from_soup(soup_of(kTetra, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}})), geodesic_sphere(12),
        read_mesh(mesh_path("cos426/cube.off")), torus(12, 8, 1.0, 0.3, false)}) {
    const PolygonSoup soup = reference.to_soup();
    const std::optional<Mesh> fast = Mesh::from_closed_manifold_soup(soup);
    ASSERT_TRUE(fast.has_value());
    EXPECT_TRUE(is_valid(*fast));
    EXPECT_TRUE(fast->is_closed());
    EXPECT_EQ(fast->num_vertices(), reference.num_vertices());
    EXPECT_EQ(fast->num_edges(), reference.num_edges());
    EXPECT_EQ(fast->num_faces(), reference.num_faces());
    const PolygonSoup back = fast->to_soup();
    EXPECT_EQ(back.face_vertices, soup.face_vertices);  // faces and their vertex order kept
    EXPECT_EQ(back.points, soup.points);
    for (Index v = 0; v < fast->num_vertices(); ++v) EXPECT_EQ(fast->valence(v), reference.valence(v));
  }
}

// from_soup builds an oriented manifold of triangles, closed or open, directly (after welding); a
// soup that needs one repair takes every step. Both must make the same halfedges, numbered alike:
// operations that visit edges in index order give the same results either way.
TEST(ClosedManifoldBuild, FromSoupsDirectBuildEqualsItsRepairingSteps) {
  // Closed, and open: the sphere without a few faces (two holes), the torus cut along a band.
  auto without_faces = [](const Mesh& mesh, auto drop) {
    PolygonSoup soup = mesh.to_soup(), kept;
    kept.points = soup.points;
    for (size_t f = 0; f < soup.num_faces(); ++f) {
      if (drop(f)) continue;
      kept.face_vertices.insert(kept.face_vertices.end(), soup.face_vertices.begin() + soup.face_offsets[f],
                                soup.face_vertices.begin() + soup.face_offsets[f + 1]);
      kept.close_face();
    }
    return kept;
  };
  const Mesh sphere = geodesic_sphere(12), ring = torus(12, 8, 1.0, 0.3, true);
  for (const PolygonSoup& clean : {sphere.to_soup(), ring.to_soup(),
                                   without_faces(sphere, [](size_t f) { return f < 3 || (f >= 200 && f < 204); }),
                                   without_faces(ring, [](size_t f) { return f % 24 < 2; })}) {
    PolygonSoup soup = clean;
    std::vector<Vec3> points = soup.points;
    const std::optional<Mesh> built =
        Mesh::build_oriented_manifold(points, soup.face_offsets, soup.face_vertices, false);
    ASSERT_TRUE(built.has_value());
    const Mesh& direct = *built;
    soup.face_vertices.insert(soup.face_vertices.end(), {0, 0, 1});  // dropped on reading: the steps run
    soup.close_face();
    BuildReport report;
    const Mesh repaired = Mesh::from_soup(soup, &report);
    ASSERT_EQ(report.dropped_degenerate_faces, 1u);
    ASSERT_EQ(direct.num_halfedges(), repaired.num_halfedges());
    ASSERT_EQ(direct.num_vertices(), repaired.num_vertices());
    ASSERT_EQ(direct.num_faces(), repaired.num_faces());
    for (Index h = 0; h < direct.num_halfedges(); ++h) {
      ASSERT_EQ(direct.to_vertex(h), repaired.to_vertex(h)) << h;
      ASSERT_EQ(direct.next(h), repaired.next(h)) << h;
      ASSERT_EQ(direct.face(h), repaired.face(h)) << h;
    }
    for (Index v = 0; v < direct.num_vertices(); ++v) ASSERT_EQ(direct.vertex_halfedge(v), repaired.vertex_halfedge(v));
    for (Index f = 0; f < direct.num_faces(); ++f) ASSERT_EQ(direct.face_halfedge(f), repaired.face_halfedge(f));
  }
}

// Triangles may come without offsets, and their corners may be given up to the build: the same
// halfedges either way; given-up corners are freed only when the mesh is built.
TEST(ClosedManifoldBuild, TrianglesWithoutOffsetsAndGivenUpCornersBuildTheSameMesh) {
  const PolygonSoup closed = geodesic_sphere(12).to_soup();
  PolygonSoup open;
  open.points = closed.points;
  for (size_t c = 9; c < closed.face_vertices.size(); c += 3) {  // three faces fewer: a hole
    open.face_vertices.insert(open.face_vertices.end(), closed.face_vertices.begin() + c,
                              closed.face_vertices.begin() + c + 3);
    open.close_face();
  }
  for (const auto& [soup, is_closed] : {std::pair{closed, true}, std::pair{open, false}}) {
    std::vector<Vec3> points = soup.points;
    const std::optional<Mesh> reference =
        Mesh::build_oriented_manifold(points, soup.face_offsets, soup.face_vertices, is_closed);
    ASSERT_TRUE(reference.has_value());
    points = soup.points;
    std::vector<uint32_t> corners = soup.face_vertices;
    const std::optional<Mesh> lean = Mesh::build_oriented_manifold(points, {}, std::move(corners), is_closed);
    ASSERT_TRUE(lean.has_value());
    EXPECT_EQ(corners.capacity(), 0u);
    EXPECT_TRUE(is_valid(*lean));
    EXPECT_EQ(lean->is_closed(), is_closed);
    ASSERT_EQ(lean->num_halfedges(), reference->num_halfedges());
    for (Index h = 0; h < lean->num_halfedges(); ++h) {
      ASSERT_EQ(lean->to_vertex(h), reference->to_vertex(h)) << h;
      ASSERT_EQ(lean->next(h), reference->next(h)) << h;
      ASSERT_EQ(lean->face(h), reference->face(h)) << h;
    }
    for (Index f = 0; f < lean->num_faces(); ++f) ASSERT_EQ(lean->face_halfedge(f), reference->face_halfedge(f));
    for (Index v = 0; v < lean->num_vertices(); ++v) ASSERT_EQ(lean->vertex_halfedge(v), reference->vertex_halfedge(v));
  }
  // Refused (one face flipped, or not three corners a face): the corners and points stay.
  std::vector<Vec3> points = kTetra;
  std::vector<uint32_t> flipped = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 3, 2};
  EXPECT_FALSE(Mesh::build_oriented_manifold(points, {}, std::move(flipped), true).has_value());
  EXPECT_EQ(flipped.size(), 12u);
  EXPECT_EQ(points.size(), 4u);
  std::vector<uint32_t> ragged = {0, 2, 1, 0};
  EXPECT_FALSE(Mesh::build_oriented_manifold(points, {}, std::move(ragged), false).has_value());
  EXPECT_EQ(ragged.size(), 4u);
}

TEST(ClosedManifoldBuild, RefusesEverySoupThatNeedsRepair) {
  const auto refused = [](const PolygonSoup& soup) { return !Mesh::from_closed_manifold_soup(soup).has_value(); };
  EXPECT_TRUE(refused(soup_of(kTetra, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}})));                        // open
  EXPECT_TRUE(refused(soup_of(kTetra, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 3, 2}})));             // one face flipped
  EXPECT_TRUE(refused(soup_of(kTetra, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {1, 2, 3}})));  // a face twice
  EXPECT_TRUE(refused(soup_of(kTetra, {{0, 2, 1}, {0, 1, 3}, {0, 3, 3, 2}, {1, 2, 3}})));          // a repeated corner
  EXPECT_TRUE(refused(soup_of(kTetra, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 9}})));             // index out of range
  EXPECT_TRUE(refused(soup_of(kTetra, {})));
  // A triangle and its reversed copy (what filling the hole of a lone triangle makes): closed, but
  // the repairing build drops the copy as a duplicate face.
  EXPECT_TRUE(refused(soup_of(kTetra, {{0, 1, 2}, {0, 2, 1}})));
  EXPECT_TRUE(refused(soup_of(kTetra, {{0, 1, 2, 3}, {2, 1, 0, 3}})));  // a quad and its reversed copy
  // Two quads and two triangles on four points, each edge in two faces: closed, no copy.
  EXPECT_FALSE(refused(soup_of(kTetra, {{0, 1, 2, 3}, {1, 0, 3}, {3, 2, 1}})));
  // With borders allowed, from_soup's direct build still leaves to the repairing steps what they
  // repair: two fans at one vertex, an edge used twice one way.
  const auto refused_open = [](const PolygonSoup& soup) {
    std::vector<Vec3> points = soup.points;
    return !Mesh::build_oriented_manifold(points, soup.face_offsets, soup.face_vertices, false).has_value();
  };
  std::vector<Vec3> five = kTetra;
  five.push_back({2, 2, 2});
  EXPECT_FALSE(refused_open(soup_of(kTetra, {{0, 2, 1}, {0, 1, 3}})));
  EXPECT_TRUE(refused_open(soup_of(five, {{0, 2, 1}, {0, 3, 4}})));    // a bow tie at vertex 0
  EXPECT_TRUE(refused_open(soup_of(kTetra, {{0, 2, 1}, {0, 2, 3}})));  // 0 -> 2 twice
  // Two tetrahedra sharing one vertex: closed and oriented, but the vertex has two fans.
  std::vector<Vec3> two = kTetra;
  for (const Vec3& p : kTetra) two.push_back(p * -1.0);
  PolygonSoup pinched =
      soup_of(two, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 6, 5}, {0, 5, 7}, {0, 7, 6}, {5, 6, 7}});
  EXPECT_TRUE(Mesh::from_soup(pinched).num_vertices() == 8u);  // the repairing builder splits it
  EXPECT_TRUE(refused(pinched));
  PolygonSoup infinite = soup_of(kTetra, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  infinite.points[3].z = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(refused(infinite));
}

// The soup with a point of its own for every corner of every face, as STL stores it.
PolygonSoup with_points_per_corner(const PolygonSoup& soup) {
  PolygonSoup out;
  for (size_t f = 0; f < soup.num_faces(); ++f) {
    for (uint32_t c = soup.face_offsets[f]; c < soup.face_offsets[f + 1]; ++c) {
      out.face_vertices.push_back(static_cast<uint32_t>(out.points.size()));
      out.points.push_back(soup.points[soup.face_vertices[c]]);
    }
    out.close_face();
  }
  return out;
}

// Large soups weld their points on one thread while the other builds the mesh from the faces as
// given; that mesh is kept when no point merged (or, below, when it is closed as given).
TEST(MeshBuild, LargeSoupsKeepTheDirectBuildWhenNoPointMerges) {
  const Mesh sphere = geodesic_sphere(81);  // 65612 vertices: above the size that overlaps the two
  ASSERT_GE(sphere.num_vertices(), size_t{1} << 16);
  const PolygonSoup clean = sphere.to_soup();
  BuildReport report;
  const Mesh built = Mesh::from_soup(clean, &report);
  EXPECT_EQ(report.merged_duplicate_vertices, 0u);
  EXPECT_TRUE(is_valid(built));
  EXPECT_TRUE(built.is_closed());
  std::vector<Vec3> points = clean.points;
  const std::optional<Mesh> direct =
      Mesh::build_oriented_manifold(points, clean.face_offsets, clean.face_vertices, false);
  ASSERT_TRUE(direct.has_value());
  ASSERT_EQ(built.num_halfedges(), direct->num_halfedges());
  for (Index h = 0; h < built.num_halfedges(); ++h) ASSERT_EQ(built.next(h), direct->next(h)) << h;

  // Every face with points of its own, as STL stores them: the faces alone build an open mesh of
  // separate triangles, which welding must replace by the closed sphere.
  const PolygonSoup unwelded = with_points_per_corner(clean);
  BuildReport welded_report;
  const Mesh welded = Mesh::from_soup(unwelded, &welded_report);
  EXPECT_EQ(welded_report.merged_duplicate_vertices, unwelded.points.size() - sphere.num_vertices());
  EXPECT_EQ(welded.num_vertices(), sphere.num_vertices());
  EXPECT_TRUE(welded.is_closed());
  EXPECT_TRUE(is_valid(welded));
  // The same corners in the same places (welding numbers the points in the order they first occur).
  const PolygonSoup back = welded.to_soup();
  ASSERT_EQ(back.face_vertices.size(), clean.face_vertices.size());
  for (size_t c = 0; c < back.face_vertices.size(); ++c)
    ASSERT_EQ(back.points[back.face_vertices[c]], clean.points[clean.face_vertices[c]]) << c;
}

// A unit cube of triangles offset by `at`, its points appended to `soup`.
void add_triangulated_cube(PolygonSoup& soup, const Vec3& at) {
  const PolygonSoup quads = box_grid(1).to_soup();
  const uint32_t base = static_cast<uint32_t>(soup.points.size());
  for (const Vec3& p : quads.points) soup.points.push_back(p + at);
  for (size_t f = 0; f < quads.num_faces(); ++f) {
    const uint32_t* q = &quads.face_vertices[quads.face_offsets[f]];
    for (const uint32_t k : {1u, 2u}) {
      soup.face_vertices.insert(soup.face_vertices.end(), {base + q[0], base + q[k], base + q[k + 1]});
      soup.close_face();
    }
  }
}

// Builds `soup`, which must be a closed manifold as given with `copies` points coinciding with an
// earlier one, and checks it was kept as given: every point its own vertex, nothing repaired.
Mesh expect_kept_as_given(const PolygonSoup& soup, size_t copies) {
  BuildReport report;
  Mesh kept = Mesh::from_soup(soup, &report);
  EXPECT_TRUE(is_valid(kept));
  EXPECT_FALSE(report.any_repair()) << report.summary();
  EXPECT_EQ(report.kept_coincident_vertices, copies);
  EXPECT_EQ(kept.num_vertices(), soup.points.size());
  EXPECT_TRUE(kept.is_closed());
  return kept;
}

// `touching`, two unit cubes sharing one edge, each with points of its own, is kept as given. The
// same cubes with a point of their own for every corner of every face (as STL stores them) are not
// closed as given: they are welded, as before, and the shared edge is split.
Mesh expect_two_cubes_kept_apart_and_welded_when_unshared(const PolygonSoup& touching) {
  Mesh kept = expect_kept_as_given(touching, 2);
  EXPECT_EQ(count_components(kept), 2u);
  EXPECT_NEAR(report_mesh(kept).volume, 2.0, 1e-12);
  const PolygonSoup unwelded = with_points_per_corner(touching);
  BuildReport welded_report;
  const Mesh welded = Mesh::from_soup(unwelded, &welded_report);
  EXPECT_TRUE(is_valid(welded));
  EXPECT_EQ(welded_report.kept_coincident_vertices, 0u);
  EXPECT_EQ(welded_report.merged_duplicate_vertices, unwelded.points.size() - 14);
  EXPECT_EQ(welded_report.split_nonmanifold_edges, 1u);
  return kept;
}

// A solid touching itself, written as meshpro's booleans write it (a copy of each point for each
// fan of faces), is closed as the file gives it: merging the copies would make edges of four faces,
// whose splitting opens it. It is kept as given, and the copies are counted.
TEST(MeshBuild, KeepsASolidTouchingItselfAsGivenWhenItsFacesAreClosedApart) {
  PolygonSoup touching;  // two cubes sharing the edge x = y = 1
  add_triangulated_cube(touching, {0, 0, 0});
  add_triangulated_cube(touching, {1, 1, 0});
  expect_two_cubes_kept_apart_and_welded_when_unshared(touching);

  // A large soup takes the other path (the direct build beside the weld): a sphere and a cube
  // touching it at one of its points, outside it.
  const Mesh sphere = geodesic_sphere(81);
  ASSERT_GE(sphere.num_vertices(), size_t{1} << 16);
  PolygonSoup large = sphere.to_soup();
  Index corner = 0;
  while (sphere.position(corner).x <= 0 || sphere.position(corner).y <= 0 || sphere.position(corner).z <= 0) ++corner;
  add_triangulated_cube(large, sphere.position(corner));  // every point of it but that one is farther out
  expect_kept_as_given(large, 1);
}

// The same for a solid of polygons, as -fixholes writes one after splitting a non-manifold edge:
// two cubes of quads sharing an edge, kept as given with their normals, and welded when every
// corner has a point of its own (and the faces are open as given).
TEST(MeshBuild, KeepsAPolygonSolidTouchingItselfAsGivenWhenItsFacesAreClosedApart) {
  PolygonSoup touching = box_grid(1).to_soup();
  const size_t cube_points = touching.points.size();
  const PolygonSoup other = box_grid(1).to_soup();
  for (const Vec3& p : other.points) touching.points.push_back(p + Vec3{1, 1, 0});
  for (size_t f = 0; f < other.num_faces(); ++f) {
    for (uint32_t c = other.face_offsets[f]; c < other.face_offsets[f + 1]; ++c)
      touching.face_vertices.push_back(static_cast<uint32_t>(cube_points + other.face_vertices[c]));
    touching.close_face();
  }
  for (const Vec3& p : touching.points) touching.normals.push_back(normalized(p - Vec3{1, 1, 0.5}));
  const Mesh kept = expect_two_cubes_kept_apart_and_welded_when_unshared(touching);
  EXPECT_EQ(kept.num_faces(), 12u);
  ASSERT_TRUE(kept.has_normals());
  EXPECT_EQ(kept.attributes().normals, touching.normals);
}

TEST(MeshBuild, KeepsFaceVertexOrder) {
  const Mesh m = Mesh::from_soup(soup_of(kTetra, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}));
  const PolygonSoup back = m.to_soup();
  EXPECT_EQ(back.face_vertices, (std::vector<uint32_t>{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}));
}

TEST(MeshBuild, MergesExactDuplicateVerticesAndCountsThem) {
  // Two triangles of a square, each with its own copy of the shared diagonal.
  BuildReport r;
  const Mesh m = Mesh::from_soup(
      soup_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {3, 4, 5}}), &r);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(r.merged_duplicate_vertices, 2u);
  EXPECT_EQ(m.num_vertices(), 4u);
  EXPECT_EQ(m.num_edges(), 5u);
  EXPECT_EQ(count_boundary_loops(m), 1u);
}

TEST(MeshBuild, MinusZeroAndZeroAreOnePoint) {
  BuildReport r;
  Mesh::from_soup(soup_of({{0, 0, 0}, {-0.0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 2, 3}, {1, 3, 2}}), &r);
  EXPECT_EQ(r.merged_duplicate_vertices, 1u);
}

TEST(MeshBuild, DropsDegenerateFaces) {
  BuildReport r;
  const Mesh m = Mesh::from_soup(soup_of(kTetra, {{0, 1, 2}, {0, 0, 1}, {3, 3, 3}, {1, 2}}), &r);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(m.num_faces(), 1u);
  EXPECT_EQ(r.dropped_degenerate_faces, 3u);
}

TEST(MeshBuild, SplitsAPolygonThatVisitsAVertexTwice) {
  // 0 1 2 0 3 4: a bow tie through vertex 0.
  BuildReport r;
  const Mesh m =
      Mesh::from_soup(soup_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}}, {{0, 1, 2, 0, 3, 4}}), &r);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(r.split_pinched_faces, 1u);
  EXPECT_EQ(m.num_faces(), 2u);
}

TEST(MeshBuild, DropsDuplicateFaces) {
  BuildReport r;
  const Mesh m =
      Mesh::from_soup(soup_of(kTetra, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {2, 1, 0}, {3, 1, 2}}), &r);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(r.dropped_duplicate_faces, 2u);
  EXPECT_EQ(m.num_faces(), 4u);
  EXPECT_TRUE(m.is_closed());
}

TEST(MeshBuild, FlipsFacesToAConsistentOrientation) {
  BuildReport r;
  // The last face is listed inward.
  const Mesh m = Mesh::from_soup(soup_of(kTetra, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {3, 2, 1}}), &r);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(r.flipped_faces, 1u);
  EXPECT_TRUE(m.is_closed());
  EXPECT_GT(report_mesh(m).volume, 0);
}

TEST(MeshBuild, CutsTheMoebiusStripWhereNoOrientationExists) {
  BuildReport r;
  const Mesh m = read_mesh(mesh_path("real/nonmanifold/moebius.obj"), &r);
  EXPECT_TRUE(is_valid(m));
  EXPECT_GT(r.cut_nonorientable_edges, 0u);
  EXPECT_EQ(m.num_faces(), 224u);
}

TEST(MeshBuild, SplitsANonManifoldEdge) {
  BuildReport r;
  const Mesh m = read_mesh(mesh_path("real/nonmanifold/fan3.obj"), &r);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(r.split_nonmanifold_edges, 1u);
  EXPECT_EQ(m.num_faces(), 3u);
}

TEST(MeshBuild, SplitsANonManifoldVertexIntoTwoClosedComponents) {
  BuildReport r;
  const Mesh m = read_mesh(mesh_path("real/nonmanifold/hourglass_ico.obj"), &r);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(r.split_nonmanifold_vertices, 1u);
  EXPECT_EQ(m.num_vertices(), 24u);
  EXPECT_TRUE(m.is_closed());
  EXPECT_EQ(count_components(m), 2u);
}

TEST(MeshBuild, WeldsTheCrackedCubeIntoOneClosedSurface) {
  BuildReport r;
  const Mesh m = read_mesh(mesh_path("real/cracks/cubevt.obj"), &r);
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(r.merged_duplicate_vertices, 16u);
  EXPECT_TRUE(m.is_closed());
  EXPECT_EQ(m.num_vertices() - m.num_edges() + m.num_faces(), 2u);
}

TEST(MeshBuild, KeepsIsolatedVertices) {
  const Mesh m = Mesh::from_soup(soup_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}}, {{0, 1, 2}}));
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(m.num_vertices(), 4u);
  EXPECT_TRUE(m.is_isolated(3));
}

// Regression, found by fuzz_off: a soup with points and no faces made the edge pairing do pointer
// arithmetic on an empty buffer (undefined behaviour; reported by the sanitizer test run).
TEST(MeshBuild, PointsWithoutFacesBuildCleanly) {
  const Mesh m = Mesh::from_soup(soup_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}));
  EXPECT_TRUE(is_valid(m));
  EXPECT_EQ(m.num_vertices(), 3u);
  EXPECT_EQ(m.num_faces(), 0u);
}

TEST(MeshBuild, RejectsIndicesOutOfRangeAndNonFiniteCoordinates) {
  EXPECT_THROW(Mesh::from_soup(soup_of(kTetra, {{0, 1, 7}})), InputError);
  EXPECT_THROW(Mesh::from_soup(soup_of({{0, 0, 0}, {1, 0, 0}, {0, std::nan(""), 0}}, {{0, 1, 2}})), InputError);
}

// Every shipped mesh, however broken, becomes a structurally valid mesh.
TEST(MeshBuild, EveryShippedMeshBuildsValid) {
  for (const char* f : {"cos426/cube.off",
                        "cos426/dodeca.off",
                        "real/clean/spot.obj",
                        "real/clean/bob_small.ply",
                        "real/holes/hole_capsule.off",
                        "real/cracks/cgal_incidence_3.off",
                        "real/cracks/cgal_deg_border.off",
                        "real/cracks/cgal_nm_cubes.off",
                        "real/nonmanifold/cgal_nm_vertices_real.off",
                        "real/nonmanifold/cgal_many_umbrellas.off",
                        "real/nonmanifold/joined_tetrahedra.obj",
                        "real/selfintersect/openscad-nonmanifold-crash.obj",
                        "real/selfintersect/bad-stl-wing.stl",
                        "real/degenerate/cgal_degtri_nullface.off",
                        "real/degenerate/cgal_caps_and_needles.off",
                        "real/degenerate/cgal_all_degen.off",
                        "real/degenerate/cgal_degtri_on_border.off",
                        "real/degenerate/cgal_overlapping_triangles.off",
                        "real/degenerate/issue1580-zero-area-triangle.stl",
                        "real/degenerate/adns2610_dev_circuit_inv.stl",
                        "real/polygon/fandisk_quads.off",
                        "real/polygon/dodecahedron_poly.obj",
                        "real/polygon/cgal_incompatible_orientation.off",
                        "real/polygon/wallhole.obj"}) {
    SCOPED_TRACE(f);
    const Mesh m = read_mesh(mesh_path(f));
    EXPECT_TRUE(is_valid(m));
  }
}

}  // namespace
}  // namespace meshpro
