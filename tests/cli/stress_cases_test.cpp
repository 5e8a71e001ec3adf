// meshstress's checks must catch a broken result, and its cases must be the families it names.
#include "cli/stress_cases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "test_support.h"

namespace meshpro::cli {
namespace {

PolygonSoup cube_soup() { return box_grid(1).to_soup(); }

PolygonSoup with_extra(PolygonSoup soup, const std::vector<Vec3>& points,
                       const std::vector<std::vector<uint32_t>>& faces) {
  const uint32_t base = static_cast<uint32_t>(soup.points.size());
  soup.points.insert(soup.points.end(), points.begin(), points.end());
  for (const auto& f : faces) {
    for (const uint32_t v : f) soup.face_vertices.push_back(base + v);
    soup.close_face();
  }
  return soup;
}

TEST(StressChecks, ACleanCubePassesAndEachBrokenCopyIsCaught) {
  EXPECT_EQ(solid_defect(cube_soup()), "");

  PolygonSoup flipped = cube_soup();  // one face turned over: not oriented
  std::reverse(flipped.face_vertices.begin() + flipped.face_offsets[0],
               flipped.face_vertices.begin() + flipped.face_offsets[1]);
  EXPECT_NE(solid_defect(flipped).find("used more than once"), std::string::npos) << solid_defect(flipped);

  PolygonSoup open = cube_soup();  // one face missing: not closed
  open.face_offsets.pop_back();
  open.face_vertices.resize(open.face_offsets.back());
  EXPECT_NE(solid_defect(open).find("not closed"), std::string::npos) << solid_defect(open);

  PolygonSoup fin = cube_soup();  // a two-sided fin on one of its edges: four faces there
  const uint32_t u = fin.face_vertices[0], w = fin.face_vertices[1];
  const uint32_t top = static_cast<uint32_t>(fin.points.size());
  fin.points.push_back({0.5, 0.5, 2});
  for (const auto& tri : {std::array<uint32_t, 3>{u, w, top}, std::array<uint32_t, 3>{w, u, top}}) {
    fin.face_vertices.insert(fin.face_vertices.end(), tri.begin(), tri.end());
    fin.close_face();
  }
  EXPECT_NE(solid_defect(fin).find("not edge-manifold"), std::string::npos) << solid_defect(fin);

  // A closed, oriented sliver of zero area beside the cube.
  const PolygonSoup sliver = with_extra(cube_soup(), {{3, 0, 0}, {4, 0, 0}, {5, 0, 0}}, {{0, 1, 2}, {2, 1, 0}});
  EXPECT_NE(solid_defect(sliver).find("zero-area"), std::string::npos) << solid_defect(sliver);

  // Two cubes crossing in one file: closed and oriented, but faces cross.
  PolygonSoup crossing = cube_soup();
  const PolygonSoup other = cube_soup();
  std::vector<Vec3> shifted;
  for (const Vec3& p : other.points) shifted.push_back(p + Vec3{0.5, 0.3, 0.2});
  std::vector<std::vector<uint32_t>> faces;
  for (size_t f = 0; f < other.num_faces(); ++f)
    faces.emplace_back(other.face_vertices.begin() + other.face_offsets[f],
                       other.face_vertices.begin() + other.face_offsets[f + 1]);
  crossing = with_extra(crossing, shifted, faces);
  EXPECT_NE(solid_defect(crossing).find("crossing"), std::string::npos) << solid_defect(crossing);
}

TEST(StressCases, NamedFamiliesFirstThenBoxesThenSeededMotionsOfShippedPairs) {
  const std::vector<StressCase> cases = stress_cases(200, 426, meshpro::testing::mesh_path(""));
  ASSERT_EQ(cases.size(), 200u);
  std::set<std::string> names, families;
  for (const StressCase& c : cases) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name << " twice";
    families.insert(c.family);
    EXPECT_GT(c.a.num_faces(), 0u);
    EXPECT_GT(c.b.num_faces(), 0u);
  }
  for (const char* f : {"cube rotated about x", "cube rotated about generic", "cube translated by ulps",
                        "sharing a face, an edge, a vertex", "thin slab crossing a box", "coplanar overlapping faces",
                        "sphere and a copy rotated about its centre", "nested and touching from inside",
                        "tiny rigid motions of shipped pairs", kBoxesFamily, kRotatedBoxesFamily})
    EXPECT_TRUE(families.count(f)) << f;
  EXPECT_EQ(cases.front().name, "rotate_x_1e-3");
  EXPECT_EQ(std::count_if(cases.begin(), cases.end(), [](const StressCase& c) { return c.expected.has_value(); }),
            static_cast<long>(kDefaultBoxCases));
  // The same seed gives the same cases, another seed other motions.
  const auto again = stress_cases(200, 426, meshpro::testing::mesh_path(""));
  const auto other = stress_cases(200, 7, meshpro::testing::mesh_path(""));
  EXPECT_EQ(again.back().name, cases.back().name);
  EXPECT_EQ(again.back().b.positions(), cases.back().b.positions());
  EXPECT_NE(other.back().b.positions(), cases.back().b.positions());
}

double volume_of(const Mesh& m) {
  double v = 0;
  for (Index f = 0; f < m.num_faces(); ++f)
    m.for_each_fan_triangle(
        f, [&](Index a, Index b, Index c) { v += dot(m.position(a), cross(m.position(b), m.position(c))) / 6; });
  return v;
}

TEST(StressCases, BoxesCasesKnowTheirVolumesApart) {
  const std::vector<StressCase> cases = stress_cases(40, 426, meshpro::testing::mesh_path(""), /*only_boxes=*/true);
  ASSERT_EQ(cases.size(), 40u);
  for (const StressCase& c : cases) {
    SCOPED_TRACE(c.name);
    ASSERT_TRUE(c.expected);
    const ExpectedVolumes& e = *c.expected;
    // The four booleans partition the union; each operand's union is its part of it.
    EXPECT_EQ(e.union_ab, e.a_minus_b + e.b_minus_a + e.intersection);
    EXPECT_EQ(e.a, e.a_minus_b + e.intersection);
    EXPECT_EQ(e.b, e.b_minus_a + e.intersection);
    EXPECT_GT(e.a, 0);
    // Each box is its own closed shell in the file: the faces add up every box's volume, at least
    // the union's (exactly more where boxes overlap).
    EXPECT_TRUE(c.a.is_closed());
    EXPECT_GE(volume_of(c.a), e.a * (1 - 1e-12));
    const bool rotated = c.family == std::string(kRotatedBoxesFamily);
    EXPECT_EQ(c.expected->relative_tolerance, rotated ? 1e-9 : 1e-12);
  }
  EXPECT_EQ(cases[0].name.find("boxes_0_"), 0u);
  EXPECT_NE(cases[1].name.find("_rotated_"), std::string::npos);  // every other one, with only_boxes
}

}  // namespace
}  // namespace meshpro::cli
