// What a run writes and says about its result: -hexfloat's notation, and the one warning line (or
// the refusal) where a result is empty or an operand adds nothing, so that no model disappears
// from a file written with exit 0 without a line saying why.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "approx/analysis/mesh_report.h"
#include "approx/io/mesh_io.h"
#include "cli_test_support.h"
#include "test_support.h"

namespace meshpro::cli {
namespace {

using meshpro::testing::mesh_path;
using testing::Outcome;
using testing::run;
using testing::temp;

// -hexfloat: the output's coordinates are C99 hexadecimal floats, the doubles' own bits.
TEST(Results, HexfloatWritesTheOutputsCoordinatesInHexadecimal) {
  const Outcome r = run({mesh_path("cos426/tetra.off"), "-", "-scale", "0.3", "0.3", "0.3", "-hexfloat"});
  ASSERT_EQ(r.code, 0);
  const PolygonSoup hex = parse_off(r.out, "hex.off");
  const Outcome decimal = run({mesh_path("cos426/tetra.off"), "-", "-scale", "0.3", "0.3", "0.3"});
  EXPECT_EQ(hex.points, parse_off(decimal.out, "decimal.off").points);
  std::istringstream lines(r.out);
  std::string line;
  std::getline(lines, line), std::getline(lines, line);  // "OFF" and the counts
  for (size_t v = 0; v < hex.points.size() && std::getline(lines, line); ++v) {
    std::istringstream tokens(line);
    for (std::string token; tokens >> token;)
      EXPECT_TRUE(token.rfind("0x", 0) == 0 || token.rfind("-0x", 0) == 0) << line;
  }
}

// The soup written as an OFF file, as it is: the reader's repairs come when a run reads it.
std::string written(const PolygonSoup& soup, const std::string& name) {
  std::ostringstream off;
  off.precision(17);
  off << "OFF\n" << soup.points.size() << ' ' << soup.num_faces() << " 0\n";
  for (const Vec3& p : soup.points) off << p.x << ' ' << p.y << ' ' << p.z << '\n';
  for (size_t f = 0; f < soup.num_faces(); ++f) {
    off << soup.face_size(f);
    for (uint32_t i = soup.face_offsets[f]; i < soup.face_offsets[f + 1]; ++i) off << ' ' << soup.face_vertices[i];
    off << '\n';
  }
  const std::string out = temp(name);
  std::ofstream(out) << off.str();
  return out;
}

// The file's faces, each once as it is and once reversed: a double-sided export.
std::string double_sided(const std::string& path, const std::string& name) {
  const PolygonSoup soup = read_soup(path);
  return written(meshpro::testing::joined(soup, meshpro::testing::reversed(soup)), name);
}

size_t count_of(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(Results, AnEmptyIntersectionIsWrittenWithOneWarningSayingWhy) {
  const std::string apart = temp("apart.off");
  ASSERT_EQ(run({mesh_path("cos426/cube.off"), apart, "-translate", "5", "0", "0"}).code, 0);
  const Outcome r = run({mesh_path("cos426/cube.off"), temp("empty.off"), "-intersect", apart});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(count_of(r.err, "meshpro: warning: -intersect: the result is empty: the solids do not overlap\n"), 1u)
      << r.err;
  EXPECT_EQ(read_mesh(temp("empty.off")).num_faces(), 0u);
  const Outcome covered = run({mesh_path("cos426/cube.off"), temp("empty.off"), "-scale", "0.5", "0.5", "0.5",
                               "-subtract", mesh_path("cos426/cube.off")});
  EXPECT_EQ(covered.code, 0) << covered.err;
  EXPECT_EQ(
      count_of(covered.err, "the result is empty: " + mesh_path("cos426/cube.off") + " covers the whole working solid"),
      1u)
      << covered.err;
  // A result that is not empty says nothing of the kind.
  EXPECT_EQ(run({mesh_path("cos426/cube.off"), temp("u.off"), "-union", apart}).err.find("empty"), std::string::npos);
}

TEST(Results, AnEmptyCropSaysWhy) {
  const Outcome r = run({mesh_path("cos426/cube.off"), temp("crop.off"), "-crop", "1", "0", "0", "-3"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(count_of(r.err, "meshpro: warning: -crop: the result is empty"), 1u) << r.err;
}

TEST(Results, FixintersectionsRefusesAMeshWhoseFacesAllHaveReversedCopies) {
  for (const std::string& mesh : {double_sided(mesh_path("cos426/cube.off"), "two_sided_cube.off"),
                                  double_sided(mesh_path("real/holes/hole_capsule.off"), "two_sided_sheet.off")}) {
    SCOPED_TRACE(mesh);
    const std::string out = temp("fixed.off");
    std::remove(out.c_str());
    const Outcome r = run({mesh, out, "-fixintersections"});
    EXPECT_EQ(r.code, 3);
    EXPECT_EQ(count_of(r.err,
                       "meshpro: error: -fixintersections: every face has a reversed copy, so the mesh "
                       "encloses no volume"),
              1u)
        << r.err;
    EXPECT_FALSE(std::ifstream(out).good()) << "nothing is written";
  }
}

TEST(Results, ABooleanOperandThatEnclosesNothingIsNamed) {
  const std::string two_sided = double_sided(mesh_path("cos426/cube.off"), "two_sided_operand.off");
  const Outcome r =
      run({mesh_path("cos426/cube.off"), temp("u.off"), "-translate", "2", "0", "0", "-union", two_sided});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(count_of(r.err, "meshpro: warning: -union: " + two_sided + " encloses no volume"), 1u) << r.err;
  EXPECT_EQ(read_mesh(temp("u.off")).num_faces(), 12u);  // the translated cube alone, fanned
}

// A cube and, apart from it, a cube whose faces all point inwards (a common STL export defect),
// united with a box: the inside-out shell is turned on its own, with one warning saying so.
TEST(Results, AnInsideOutShellBesideTheOthersIsTurnedWithAWarning) {
  const PolygonSoup cube = read_soup(mesh_path("cos426/cube.off"));  // [-0.5, 0.5]^3
  PolygonSoup apart = meshpro::testing::reversed(cube);
  for (Vec3& p : apart.points) p.x += 3;
  const std::string two = written(meshpro::testing::joined(cube, apart), "two_cubes.off");
  const std::string box = temp("half_box.off"), out = temp("united.off");
  ASSERT_EQ(run({mesh_path("cos426/cube.off"), box, "-scale", "1", "1", "0.5", "-translate", "0.5", "0", "0"}).code, 0);
  const Outcome r = run({two, out, "-union", box});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(count_of(r.err,
                     "meshpro: warning: -union: the working mesh: 1 shell faced inwards and was turned "
                     "outwards to bound its volume\n"),
            1u)
      << r.err;
  EXPECT_NEAR(report_mesh(read_mesh(out)).volume, 2.25, 1e-12);  // both cubes, and the box's half outside
}

}  // namespace
}  // namespace meshpro::cli
