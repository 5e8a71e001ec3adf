// File formats: every shipped mesh reads, every format round-trips bit-identically, and the
// original OFF reader's leniencies are kept.
#include "approx/io/mesh_io.h"

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include "approx/analysis/mesh_report.h"
#include "approx/analysis/normals_curvature.h"
#include "approx/common/errors.h"
#include "approx/io/file_access.h"
#include "approx/surfaces/primitive_shapes.h"
#include "test_support.h"

namespace meshpro {
namespace {

using testing::mesh_path;

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "meshpro_io_" + name; }

void expect_same_mesh(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.num_vertices(), b.num_vertices());
  ASSERT_EQ(a.num_faces(), b.num_faces());
  for (Index v = 0; v < a.num_vertices(); ++v) ASSERT_EQ(a.position(v), b.position(v)) << "vertex " << v;
  EXPECT_EQ(a.to_soup().face_vertices, b.to_soup().face_vertices);
}

// A mesh whose coordinates need all 17 significant digits.
Mesh awkward_mesh() {
  Mesh m = geodesic_sphere(3, 1.0 / 3.0, {0.1, -1e-7, 12345.678901234567});
  return m;
}

TEST(Formats, ExtensionsAreCaseInsensitive) {
  EXPECT_EQ(format_for_reading("a/B.OFF"), MeshFormat::Off);
  EXPECT_EQ(format_for_reading("x.Ply"), MeshFormat::Ply);
  EXPECT_EQ(format_for_reading("x.JPEG"), MeshFormat::Image);
  EXPECT_THROW(format_for_reading("x.txt"), InputError);
  EXPECT_THROW(format_for_reading("dir.off/x"), InputError);
  EXPECT_THROW(format_for_writing("x.png"), OutputError);
  EXPECT_EQ(format_for_writing("-"), MeshFormat::Off);
}

class RoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(RoundTrip, IsBitIdentical) {
  const std::string ext = GetParam();
  const Mesh original = awkward_mesh();
  const std::string path = temp_path("roundtrip." + ext);
  write_mesh(original, path);
  const Mesh back = read_mesh(path);
  expect_same_mesh(original, back);
}

INSTANTIATE_TEST_SUITE_P(TextAndDoubleFormats, RoundTrip, ::testing::Values("off", "obj", "ply", "ray", "OFF"));

Vec3 rounded_to_float(const Vec3& p) {
  return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
}

// STL lists points per triangle, so vertex order after welding follows the faces: compare the
// corners of each face instead of vertex indices.
void expect_same_corners(const Mesh& original, const Mesh& back, bool as_float) {
  ASSERT_EQ(back.num_vertices(), original.num_vertices());
  ASSERT_EQ(back.num_faces(), original.num_faces());
  for (Index f = 0; f < original.num_faces(); ++f) {
    std::vector<Vec3> a, b;
    original.for_each_face_halfedge(f, [&](Index h) {
      const Vec3& p = original.position(original.to_vertex(h));
      a.push_back(as_float ? rounded_to_float(p) : p);
    });
    back.for_each_face_halfedge(f, [&](Index h) { b.push_back(back.position(back.to_vertex(h))); });
    ASSERT_EQ(a, b) << "face " << f;
  }
}

TEST(RoundTrip, StlStoresTheNearestFloat) {
  const Mesh original = awkward_mesh();
  const std::string path = temp_path("roundtrip.stl");
  write_mesh(original, path);
  expect_same_corners(original, read_mesh(path), true);
}

TEST(RoundTrip, ShippedMeshesRoundTripInEveryFormat) {
  for (const char* file :
       {"cos426/cube.off", "cos426/cube.ray", "cos426/dodeca.off", "real/clean/spot.obj", "real/clean/bob_small.ply",
        "real/polygon/dodecahedron_poly.obj", "real/holes/hole_capsule.off", "real/polygon/wallhole.obj",
        "real/selfintersect/bad-stl-wing.stl"}) {
    SCOPED_TRACE(file);
    const Mesh m = read_mesh(mesh_path(file));
    EXPECT_GT(m.num_faces(), 0u);
    for (const char* ext : {"off", "obj", "ply", "ray"}) {
      const std::string path = temp_path(std::string("shipped.") + ext);
      write_mesh(m, path);
      expect_same_mesh(m, read_mesh(path));
    }
  }
}

TEST(RoundTrip, AcrossFormatsOffPlyObjStlOff) {
  // Float-exact coordinates survive STL too, so the chain must give back the same mesh.
  const Mesh original = read_mesh(mesh_path("real/clean/spot.obj"));
  Mesh m = original;
  for (const char* ext : {"ply", "obj", "stl", "off"}) {
    const std::string path = temp_path(std::string("chain.") + ext);
    write_mesh(m, path);
    m = read_mesh(path);
  }
  // Spot's coordinates have few digits: rounding to float and back keeps them within 1e-7 relative.
  Mesh as_float = original;
  for (Vec3& p : as_float.positions_for_update()) p = rounded_to_float(p);
  expect_same_corners(as_float, m, false);
  EXPECT_NEAR(report_mesh(m).volume, report_mesh(original).volume, 1e-6 * report_mesh(original).volume);
}

TEST(RoundTrip, NormalsAndCurvatureAreWrittenWhereTheFormatCarriesThem) {
  Mesh m = geodesic_sphere(4);
  store_vertex_attributes(m);
  for (const char* ext : {"off", "obj", "ply"}) {
    const std::string path = temp_path(std::string("normals.") + ext);
    write_mesh(m, path);
    const Mesh back = read_mesh(path);
    ASSERT_TRUE(back.has_normals()) << ext;
    for (Index v = 0; v < m.num_vertices(); ++v) ASSERT_EQ(back.attributes().normals[v], m.attributes().normals[v]);
  }
  const std::string ply = format_ply(m).str();
  EXPECT_NE(ply.find("property double curvature"), std::string::npos);
}

// --- OFF leniency --------------------------------------------------------------------------

Mesh off(const std::string& text) { return Mesh::from_soup(parse_off(text, "test.off")); }

TEST(OffReader, CommentsBlankLinesAndCrLf) {
  const Mesh m =
      off("# a comment\r\n\r\nOFF\r\n# counts next\r\n3 1 0\r\n\r\n0 0 0\r\n1 0 0 # trailing\r\n0 1 0\r\n3 0 1 2\r\n");
  EXPECT_EQ(m.num_vertices(), 3u);
  EXPECT_EQ(m.num_faces(), 1u);
  EXPECT_EQ(m.position(1), Vec3(1, 0, 0));
}

TEST(OffReader, KeywordAndCountsOnOneLine) {
  EXPECT_EQ(off("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").num_faces(), 1u);
}

TEST(OffReader, NoKeywordAndNoEdgeCount) { EXPECT_EQ(off("3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").num_faces(), 1u); }

TEST(OffReader, ColouredVerticesAndFaces) {
  const Mesh m = off("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2 0.5 0.5 0.5\n");
  EXPECT_EQ(m.num_faces(), 1u);
  EXPECT_EQ(m.position(2), Vec3(0, 1, 0));
}

TEST(OffReader, NormalsAreRead) {
  const PolygonSoup s = parse_off("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n", "n.off");
  ASSERT_EQ(s.normals.size(), 3u);
  EXPECT_EQ(s.normals[1], Vec3(0, 0, 1));
}

TEST(OffReader, PolygonsOfMixedDegreeAndExponents) {
  const Mesh m = off("OFF\n5 2 0\n0 0 0\n1e0 0 0\n1 1E0 0\n0 1 0\n+5e-1 2 0\n4 0 1 2 3\n3 3 2 4\n");
  EXPECT_EQ(m.face_degree(0), 4u);
  EXPECT_EQ(m.position(4), Vec3(0.5, 2, 0));
}

TEST(OffReader, ErrorsNameTheLine) {
  try {
    off("OFF\n3 1 0\n0 0 0\n1 0 x\n0 1 0\n3 0 1 2\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.off:4:"), std::string::npos) << e.what();
  }
  try {
    off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.off:6: vertex index 3 is out of range"), std::string::npos) << e.what();
  }
}

// Files of 4 MB and more are read on two threads, each half of the bytes on its own: the same
// soup as the order the file gives, comments, blank lines, colours and CRLF included, and the
// same first error, with its line, when a record does not read.
// A large OFF text with colours and CRLF, and, when `blank_lines`, comments and blank lines between
// records; and the soup it holds.
std::pair<std::string, PolygonSoup> large_off(size_t nv, size_t nf, bool blank_lines = true) {
  std::string text = "OFF\n# a large file\n" + std::to_string(nv) + " " + std::to_string(nf) + " 0\n";
  PolygonSoup soup;
  for (size_t i = 0; i < nv; ++i) {
    const Vec3 p{0.1 * double(i), -1.0 / double(i + 1), double(i % 97) * 1e-3};
    soup.points.push_back(p);
    char line[128];
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g%s\n", p.x, p.y, p.z, i % 1000 == 7 ? " 0.5 0.5 0.5 1\r" : "");
    text += line;
    if (blank_lines && i % 5000 == 3) text += "\n# between vertices\n   \n";
  }
  for (size_t f = 0; f < nf; ++f) {
    const uint32_t a = uint32_t(f % nv), b = uint32_t((f * 7 + 1) % nv), c = uint32_t((f * 13 + 2) % nv);
    soup.face_vertices.insert(soup.face_vertices.end(), {a, b, c});
    soup.close_face();
    text +=
        "3 " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + (f % 3 ? "\n" : " 255 0 0\n");
    if (blank_lines && f % 7000 == 5) text += "# between faces\n\n";
  }
  text += "# trailing lines are not records\n1 2 3\n";
  return {text, soup};
}

// Files of 4 MB and more are read on two threads, each half of the bytes on its own: the same
// soup as the order the file gives, whether the halves split the vertices or the faces, and the
// same first error, with its line, when a record does not read.
TEST(OffReader, LargeFilesReadInParallelAsInOrder) {
  for (const auto& [nv, nf, blank_lines] :
       {std::tuple<size_t, size_t, bool>{80000, 100000, true}, {20000, 300000, true}, {80000, 100000, false}}) {
    SCOPED_TRACE(std::to_string(nv) + (blank_lines ? " vertices, blank lines" : " vertices, no blank line"));
    const auto [text, expected] = large_off(nv, nf, blank_lines);
    ASSERT_GE(text.size(), size_t{4} << 20);
    bool parallel = false;
    const PolygonSoup soup = parse_off(text, "large.off", &parallel);
    EXPECT_TRUE(parallel);
    EXPECT_EQ(soup.points, expected.points);
    EXPECT_EQ(soup.face_offsets, expected.face_offsets);
    EXPECT_EQ(soup.face_vertices, expected.face_vertices);

    // A bad index late in the file: the error names its line, counted in the whole file.
    std::string broken = text;
    const size_t at = broken.rfind("\n3 ", broken.size() - 200) + 1;
    broken.replace(at, broken.find('\n', at) + 1 - at, "3 0 1 " + std::to_string(nv) + "\n");
    const size_t line =
        1 + static_cast<size_t>(std::count(broken.begin(), broken.begin() + static_cast<long>(at), '\n'));
    try {
      parse_off(broken, "large.off", &parallel);
      FAIL();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("large.off:" + std::to_string(line) + ": vertex index " +
                                           std::to_string(nv) + " is out of range"),
                std::string::npos)
          << e.what();
    }
    // Fewer records than the header declares.
    try {
      parse_off(text.substr(0, text.rfind('\n', text.size() * 3 / 4) + 1), "large.off");
      FAIL();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("faces but the file ends after"), std::string::npos) << e.what();
    }
  }
}

// --- OBJ ----------------------------------------------------------------------------------

TEST(ObjReader, FaceTokenFormsNegativeIndicesAndIgnoredRecords) {
  const std::string text =
      "mtllib x.mtl\no thing\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\ng group\ns off\nusemtl m\n"
      "f 1/1/1 2/1/1 3/1/1\nf -4//1 -2//1 \\\n -1//1\nl 1 2\n";
  const Mesh m = Mesh::from_soup(parse_obj(text, "t.obj"));
  EXPECT_EQ(m.num_faces(), 2u);
  EXPECT_EQ(m.num_vertices(), 4u);
  EXPECT_EQ(m.to_soup().face_vertices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

// C99 hexadecimal floats (printf's %a), as Manifold's test models store exact doubles: read bit for
// bit, in every text format, the same points as the 17-digit decimals.
TEST(TextReaders, HexadecimalFloatsAreReadExactly) {
  const std::vector<double> values = {-0x1.cf66949252defp-2,   0x1.8p+1, 0x1p-1074, -0x0p+0,
                                      0x1.fffffffffffffp+1023, 1.0 / 3.0};
  std::string hex, decimal;  // two vertex lines of three coordinates each
  char text[64];
  for (size_t i = 0; i < values.size(); ++i) {
    const char* start = i % 3 == 0 ? "v" : "";
    std::snprintf(text, sizeof text, "%s %a%s", start, values[i], i % 3 == 2 ? "\n" : ""), hex += text;
    std::snprintf(text, sizeof text, "%s %.17g%s", start, values[i], i % 3 == 2 ? "\n" : ""), decimal += text;
  }
  const auto points_of = [](const PolygonSoup& soup) {
    std::vector<double> out;
    for (const Vec3& p : soup.points) out.insert(out.end(), {p.x, p.y, p.z});
    return out;
  };
  const std::string tail = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 3 4 5\n";
  const std::vector<double> from_hex = points_of(parse_obj(hex + tail, "h.obj"));
  EXPECT_EQ(points_of(parse_obj(decimal + tail, "d.obj")), from_hex);
  ASSERT_EQ(from_hex.size(), 3u * 5);
  for (size_t i = 0; i < values.size(); ++i) EXPECT_EQ(std::signbit(from_hex[i]), std::signbit(values[i])) << i;
  EXPECT_EQ(std::vector<double>(from_hex.begin(), from_hex.begin() + 6), values);
  const PolygonSoup off = parse_off("OFF\n3 1 0\n0x1.8p+1 -0x1p-2 +0x10p0\n1 0 0\n0 1 0\n3 0 1 2\n", "h.off");
  EXPECT_EQ(off.points[0], (Vec3{3, -0.25, 16}));
  EXPECT_THROW(parse_obj("v 0x 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj"), InputError);
  EXPECT_THROW(parse_obj("v 0x1p99999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj"), InputError);
}

// -hexfloat's notation: every coordinate written by the text writers is a C99 hexadecimal float,
// and reads back bit for bit (the smallest denormal, the largest double and a third included).
TEST(TextWriters, HexadecimalRealsAreWrittenAsHexAndReadBackBitForBit) {
  PolygonSoup soup;
  soup.points = {{-0x1.cf66949252defp-2, 0x1p-1074, 1.0 / 3.0}, {0x1.fffffffffffffp+1023, -3, 0}, {0, 1, -1e-300}};
  soup.face_vertices = {0, 1, 2};
  soup.face_offsets = {0, 3};
  const Mesh mesh = Mesh::from_soup(soup);
  using Format = OutputBuffer (*)(const Mesh&, RealNotation);
  using Parse = PolygonSoup (*)(std::string_view, const std::string&);
  const std::vector<std::pair<Format, Parse>> writers = {
      {&format_off, [](std::string_view text, const std::string& name) { return parse_off(text, name); }},
      {&format_obj, &parse_obj},
      {&format_ray, &parse_ray}};
  const auto bits = [](double x) {
    uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  for (const auto& [format, parse] : writers) {
    const std::string text = format(mesh, RealNotation::Hexadecimal).str();
    SCOPED_TRACE(text);
    size_t reals = 0;
    for (size_t at = text.find("0x"); at != std::string::npos; at = text.find("0x", at + 2)) ++reals;
    EXPECT_GE(reals, 9u);
    EXPECT_EQ(text.find("0.3333"), std::string::npos);
    const PolygonSoup back = parse(text, "hex");
    ASSERT_EQ(back.points.size(), 3u);
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(bits(back.points[v][k]), bits(soup.points[v][k]));
  }
}

// A face citing a normal the file never defines keeps its vertices; the file's normals are dropped,
// with one note for the warning (Manifold's B2179 cites normals and defines none).
TEST(ObjReader, NormalsTheFileNeverDefinesCostTheNormalsNotTheFaces) {
  const PolygonSoup soup = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n", "t.obj");
  EXPECT_EQ(soup.num_faces(), 1u);
  EXPECT_TRUE(soup.normals.empty());
  ASSERT_EQ(soup.reading_notes.size(), 1u);
  EXPECT_EQ(soup.reading_notes[0].find("t.obj:5: a face cites normal index 2"), 0u) << soup.reading_notes[0];
  const PolygonSoup b2179 = read_soup(mesh_path("real/degenerate/manifold_B2179.obj"));
  EXPECT_EQ(b2179.points.size(), 288u);
  EXPECT_EQ(b2179.num_faces(), 490u);
  EXPECT_EQ(b2179.reading_notes.size(), 1u);
  // Defined normals, cited before or after, are kept as before.
  const PolygonSoup kept = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//-1\n", "k.obj");
  EXPECT_EQ(kept.normals.size(), 3u);
  EXPECT_TRUE(kept.reading_notes.empty());
}

TEST(ObjReader, RejectsIndexZeroAndOutOfRange) {
  EXPECT_THROW(parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "t.obj"), InputError);
  EXPECT_THROW(parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "t.obj"), InputError);
  EXPECT_THROW(parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", "t.obj"), InputError);
}

// --- PLY ----------------------------------------------------------------------------------

std::string ply_header(const char* format, bool extra) {
  std::string h = std::string("ply\nformat ") + format + " 1.0\ncomment test\nelement vertex 3\n";
  h += "property float x\nproperty float y\nproperty float z\n";
  if (extra) h += "property uchar red\nproperty list uchar int junk\n";
  h += "element face 1\nproperty list uchar int vertex_indices\n";
  if (extra) h += "property short flags\nelement edge 1\nproperty int a\nproperty int b\n";
  return h + "end_header\n";
}

template <class T>
void put(std::string& s, T v, bool big) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof v);
  if (big) std::reverse(b, b + sizeof(T));
  s.append(b, sizeof(T));
}

std::string binary_ply(bool big, bool extra) {
  std::string s = ply_header(big ? "binary_big_endian" : "binary_little_endian", extra);
  const float p[3][3] = {{0, 0, 0}, {1.5f, 0, 0}, {0, 2.25f, 0}};
  for (auto& v : p) {
    for (float c : v) put(s, c, big);
    if (extra) {
      put<uint8_t>(s, 7, big);
      put<uint8_t>(s, 2, big);
      put<int32_t>(s, 11, big), put<int32_t>(s, 12, big);
    }
  }
  put<uint8_t>(s, 3, big);
  for (int32_t i : {0, 1, 2}) put(s, i, big);
  if (extra) {
    put<int16_t>(s, 5, big);
    put<int32_t>(s, 0, big), put<int32_t>(s, 1, big);
  }
  return s;
}

TEST(PlyReader, AsciiLittleAndBigEndianWithExtraPropertiesSkipped) {
  const std::string ascii =
      ply_header("ascii", true) + "0 0 0 7 2 11 12\n1.5 0 0 7 2 11 12\n0 2.25 0 7 0\n3 0 1 2 5\n0 1\n";
  for (const std::string& data :
       {ascii, binary_ply(false, true), binary_ply(true, true), binary_ply(false, false), binary_ply(true, false)}) {
    const Mesh m = Mesh::from_soup(parse_ply(data, "t.ply"));
    ASSERT_EQ(m.num_vertices(), 3u);
    ASSERT_EQ(m.num_faces(), 1u);
    EXPECT_EQ(m.position(1), Vec3(1.5, 0, 0));
    EXPECT_EQ(m.position(2), Vec3(0, 2.25, 0));
  }
}

TEST(PlyReader, RejectsTruncatedDataAndHugeCounts) {
  const std::string good = binary_ply(false, false);
  EXPECT_THROW(parse_ply(good.substr(0, good.size() - 3), "t.ply"), InputError);
  EXPECT_THROW(
      parse_ply(
          "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\n"
          "property float z\nend_header\n",
          "t.ply"),
      InputError);
}

// --- STL ----------------------------------------------------------------------------------

TEST(StlReader, AsciiIsWelded) {
  const std::string text =
      "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n endloop\nendfacet\n"
      "facet normal 0 0 1\n outer loop\n  vertex 1 0 0\n  vertex 1 1 0\n  vertex 0 1 0\n endloop\nendfacet\nendsolid "
      "t\n";
  const Mesh m = Mesh::from_soup(parse_stl(text, "t.stl"));
  EXPECT_EQ(m.num_vertices(), 4u);
  EXPECT_EQ(m.num_faces(), 2u);
  EXPECT_EQ(m.num_edges(), 5u);
}

TEST(StlReader, BinaryThatStartsWithSolidIsStillBinary) {
  Mesh m = read_mesh(mesh_path("cos426/tetra.off"));
  std::string data = format_stl(m).str();
  std::memcpy(&data[0], "solid ", 6);
  const Mesh back = Mesh::from_soup(parse_stl(data, "t.stl"));
  EXPECT_EQ(back.num_faces(), 4u);
  EXPECT_TRUE(back.is_closed());
}

TEST(StlWriter, TriangulatesPolygons) {
  const Mesh cube = read_mesh(mesh_path("cos426/cube.off"));
  const std::string path = temp_path("cube.stl");
  write_mesh(cube, path);
  const Mesh back = read_mesh(path);
  EXPECT_EQ(back.num_faces(), 12u);
  EXPECT_EQ(back.num_vertices(), 8u);
  EXPECT_TRUE(back.is_closed());
  EXPECT_DOUBLE_EQ(report_mesh(back).volume, 1.0);
}

// --- RAY and height fields ----------------------------------------------------------------

TEST(RayReader, ReadsTheOriginalCube) {
  const Mesh ray = read_mesh(mesh_path("cos426/cube.ray"));
  const Mesh offm = read_mesh(mesh_path("cos426/cube.off"));
  expect_same_mesh(ray, offm);
}

TEST(HeightField, PpmBecomesAGridOfQuadsWithLuminanceHeights) {
  // 3 x 2 binary PPM: black, white, grey / white, black, white.
  std::string ppm = "P6\n3 2\n255\n";
  for (unsigned char c : {0, 255, 128, 255, 0, 255}) ppm.append(3, static_cast<char>(c));
  const std::string path = temp_path("field.ppm");
  { std::ofstream(path, std::ios::binary) << ppm; }
  const Mesh m = read_mesh(path);
  EXPECT_EQ(m.num_vertices(), 6u);
  EXPECT_EQ(m.num_faces(), 2u);
  EXPECT_EQ(m.face_degree(0), 4u);
  EXPECT_NEAR(m.position(1).z, 0.1, 1e-12);  // white
  EXPECT_NEAR(m.position(0).z, 0.0, 1e-12);  // black
  EXPECT_NEAR(m.position(2).x, 1.0, 1e-12);  // longer side spans [0, 1]
  // Faces look up (+z).
  EXPECT_GT(face_area_vector(m, 0).z, 0);
}

TEST(HeightField, PgmSamplesAreScaledByTheirMaximumValue) {
  // 2 x 2, maximum 15, with a comment in the header: 0, 15 / 5, 10.
  std::string pgm = "P5\n# a comment\n2 2\n15\n";
  for (unsigned char c : {0, 15, 5, 10}) pgm.push_back(static_cast<char>(c));
  const PolygonSoup soup = parse_height_field(pgm, "field.pgm");
  ASSERT_EQ(soup.points.size(), 4u);
  EXPECT_NEAR(soup.points[1].z, 0.1, 1e-12);
  EXPECT_NEAR(soup.points[2].z, 0.1 / 3, 1e-12);
  EXPECT_NEAR(soup.points[3].z, 0.2 / 3, 1e-12);
}

TEST(HeightField, SixteenBitPnmSamplesAreBigEndian) {
  // 2 x 2 RGB, maximum 1000: grey 1000 (white), grey 500, black, and pure green 1000.
  std::string ppm = "P6 2 2 1000\n";
  auto put = [&](unsigned v) { ppm.push_back(static_cast<char>(v >> 8)), ppm.push_back(static_cast<char>(v & 255)); };
  for (unsigned v : {1000, 1000, 1000, 500, 500, 500, 0, 0, 0, 0, 1000, 0}) put(v);
  const PolygonSoup soup = parse_height_field(ppm, "field.ppm");
  ASSERT_EQ(soup.points.size(), 4u);
  EXPECT_NEAR(soup.points[0].z, 0.1, 1e-12);
  EXPECT_NEAR(soup.points[1].z, 0.05, 1e-12);
  EXPECT_NEAR(soup.points[2].z, 0.0, 1e-12);
  EXPECT_NEAR(soup.points[3].z, 0.1 * 0.7152, 1e-12);
  // The same in grey (P5): stb converting its one channel to three read past its buffer.
  std::string pgm = "P5 2 2 1000\n";
  for (unsigned v : {1000, 500, 0, 250})
    pgm.push_back(static_cast<char>(v >> 8)), pgm.push_back(static_cast<char>(v & 255));
  const PolygonSoup grey = parse_height_field(pgm, "field.pgm");
  ASSERT_EQ(grey.points.size(), 4u);
  EXPECT_NEAR(grey.points[1].z, 0.05, 1e-12);
  EXPECT_NEAR(grey.points[3].z, 0.025, 1e-12);
  // One sample short: refused before reading, naming the declared size.
  ppm.pop_back();
  try {
    parse_height_field(ppm, "short.ppm");
    ADD_FAILURE() << "a truncated 16-bit PPM was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("declares 2 x 2 pixels but the file is only"), std::string::npos) << e.what();
  }
}

std::string encode_image(bool png, int width, int height, const std::vector<unsigned char>& grey) {
  std::string out;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<char*>(data), size);
  };
  if (png)
    stbi_write_png_to_func(append, &out, width, height, 1, grey.data(), width);
  else
    stbi_write_jpg_to_func(append, &out, width, height, 1, grey.data(), 100);
  return out;
}

TEST(HeightField, PngAndJpegDecodeThroughStb) {
  const std::vector<unsigned char> grey = {0, 255, 51, 255, 0, 102};
  const PolygonSoup png = parse_height_field(encode_image(true, 3, 2, grey), "field.png");
  ASSERT_EQ(png.points.size(), 6u);
  for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(png.points[i].z, 0.1 * grey[i] / 255.0, 1e-12) << i;
  const PolygonSoup jpeg = parse_height_field(encode_image(false, 3, 2, grey), "field.jpg");
  ASSERT_EQ(jpeg.points.size(), 6u);
  for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(jpeg.points[i].z, 0.1 * grey[i] / 255.0, 0.01) << i;  // lossy
}

TEST(HeightField, ForgedAndForeignImagesAreRefusedBeforeDecoding) {
  // A JPEG of 64 x 64 whose frame header is rewritten to claim 8000 x 8000: stb would fill the
  // missing blocks and make 64M vertices from a few hundred bytes.
  std::string jpeg = encode_image(false, 64, 64, std::vector<unsigned char>(64 * 64, 128));
  const size_t frame = jpeg.find("\xff\xc0");
  ASSERT_NE(frame, std::string::npos);
  for (size_t k : {frame + 5, frame + 7})
    jpeg[k] = static_cast<char>(8000 >> 8), jpeg[k + 1] = static_cast<char>(8000 & 255);
  try {
    parse_height_field(jpeg, "forged.jpg");
    ADD_FAILURE() << "a forged JPEG was decoded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("declares 8000 x 8000 pixels, more than a file of"), std::string::npos)
        << e.what();
  }
  // TGA data (which stb would also decode) under any name.
  EXPECT_THROW(parse_height_field(std::string("\0\0\2\0\0\0\0\0\0\0\0\0\x40\x1f\x40\x1f\x18\0", 18), "a.png"),
               InputError);
}

// --- Writing ------------------------------------------------------------------------------

TEST(Writing, FailedWriteLeavesTheOldFileUntouched) {
  const std::string path = temp_path("keep.off");
  write_file_atomically(path, "old contents");
  EXPECT_THROW(write_file_atomically(::testing::TempDir() + "no/such/dir/x.off", "new"), OutputError);
  EXPECT_EQ(read_file(path), "old contents");
}

TEST(Writing, OffIsCompactAndReadable) {
  const std::string text = format_off(read_mesh(mesh_path("cos426/tetra.off"))).str();
  EXPECT_EQ(text.substr(0, 4), "OFF\n");
  EXPECT_EQ(Mesh::from_soup(parse_off(text, "x")).num_faces(), 4u);
}

}  // namespace
}  // namespace meshpro
