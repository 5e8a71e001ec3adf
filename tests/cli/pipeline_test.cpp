// The meshpro command line run in-process: parsing, exit codes, -help from the registry, -v.
#include "cli/pipeline.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "approx/analysis/components.h"
#include "approx/analysis/mesh_report.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "approx/warps/translate_scale_rotate.h"
#include "cli/registry.h"
#include "cli_test_support.h"
#include "exact/self_intersections.h"
#include "exact/volume.h"
#include "test_support.h"

namespace meshpro::cli {
namespace {

using meshpro::testing::joined;
using meshpro::testing::mesh_path;
using testing::Outcome;
using testing::run;
using testing::temp;

TEST(Pipeline, AppliesOperationsInOrder) {
  const std::string out = temp("order.off");
  // Scale then translate differs from translate then scale.
  ASSERT_EQ(run({mesh_path("cos426/cube.off"), out, "-scale", "2", "2", "2", "-translate", "1", "0", "0"}).code, 0);
  EXPECT_EQ(read_mesh(out).position(0), Vec3(0, -1, 1));
  ASSERT_EQ(run({mesh_path("cos426/cube.off"), out, "-translate", "1", "0", "0", "-scale", "2", "2", "2"}).code, 0);
  EXPECT_EQ(read_mesh(out).position(0), Vec3(1, -1, 1));
}

TEST(Pipeline, VerbosePrintsTimingAndCountsPerOperation) {
  const Outcome r = run({mesh_path("cos426/cube.off"), temp("v.off"), "-v", "-translate", "1", "0", "0", "-rotate", "1",
                         "0", "0", "0", "0", "0", "1"});
  ASSERT_EQ(r.code, 0);
  EXPECT_NE(r.err.find("meshpro: -translate: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" s -> 8 vertices, 12 edges, 6 faces"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("meshpro: -rotate: "), std::string::npos) << r.err;
}

TEST(Pipeline, VerboseReportsWhatReadingRepaired) {
  const Outcome r = run({mesh_path("real/cracks/cubevt.obj"), temp("r.off"), "-v"});
  ASSERT_EQ(r.code, 0);
  EXPECT_NE(r.err.find("repaired: 16 duplicate vertices merged"), std::string::npos) << r.err;
}

TEST(Pipeline, InfoReportsTheCube) {
  const Outcome r = run({mesh_path("cos426/cube.off"), temp("i.off"), "-info"});
  ASSERT_EQ(r.code, 0);
  for (const char* line : {"vertices: 8", "edges: 12", "faces: 6 (quads: 6)", "closed: yes", "genus: 0",
                           "self-intersections: 0", "area: 6", "volume: 1", "boundary loops: 0"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
}

TEST(Pipeline, DashWritesOffToStandardOutput) {
  const Outcome r = run({mesh_path("cos426/tetra.off"), "-"});
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(r.out.substr(0, 4), "OFF\n");
}

TEST(Pipeline, AFailedWriteToStandardOutputIsAnErrorNotSuccess) {
  std::ostringstream out, err;
  out.setstate(std::ios::badbit);  // as a full disk or a closed pipe leaves the stream
  const int code = run_meshpro({mesh_path("cos426/tetra.off"), "-"}, out, err);
  const std::string message = err.str();
  EXPECT_NE(code, 0);
  EXPECT_NE(message.find("standard output: write failed"), std::string::npos) << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
}

TEST(Pipeline, NonFiniteResultsAreCaughtAndNamed) {
  const std::string out = temp("inf.off");
  std::remove(out.c_str());
  const Outcome r =
      run({mesh_path("cos426/cube.off"), out, "-scale", "1e308", "1e308", "1e308", "-scale", "10", "10", "10"});
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("-scale produced a non-finite coordinate"), std::string::npos) << r.err;
  EXPECT_FALSE(std::ifstream(out).good());
}

TEST(Pipeline, AnalyzeStoresNormalsAndCurvatureInTheOutput) {
  const std::string out = temp("analyzed.ply");
  ASSERT_EQ(run({mesh_path("cos426/ico.off"), out, "-analyze"}).code, 0);
  EXPECT_TRUE(read_mesh(out).has_normals());
  const std::string bare = temp("bare.off");
  ASSERT_EQ(run({mesh_path("cos426/ico.off"), bare, "-analyze", "-translate", "0", "0", "1"}).code, 0);
  EXPECT_FALSE(read_mesh(bare).has_normals());  // moved after analysis: the normals are stale
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Pipeline, TheSameSeedRepeatsNoiseByteForByteAndAnotherChangesIt) {
  const std::string ico = mesh_path("cos426/ico.off");
  auto noisy = [&](const std::vector<std::string>& seed, const std::string& name) {
    std::vector<std::string> args = {ico, temp(name)};
    args.insert(args.end(), seed.begin(), seed.end());
    args.insert(args.end(), {"-noise", "0.3"});
    const Outcome r = run(args);
    EXPECT_EQ(r.code, 0) << r.err;
    return file_bytes(temp(name));
  };
  const std::string seven = noisy({"-seed", "7"}, "seed7a.ply"), again = noisy({"-seed", "7"}, "seed7b.ply");
  const std::string eight = noisy({"-seed", "8"}, "seed8.ply");
  EXPECT_FALSE(seven.empty());
  EXPECT_EQ(seven, again);
  EXPECT_NE(seven, eight);
  // The default is 426, and a seed beyond 2^53 is held exactly (its neighbour gives other noise).
  EXPECT_EQ(noisy({}, "default.ply"), noisy({"-seed", "426"}, "seed426.ply"));
  EXPECT_NE(noisy({"-seed", "9007199254740993"}, "big1.ply"), noisy({"-seed", "9007199254740992"}, "big0.ply"));
}

TEST(Pipeline, NegativeOrNonIntegerOrHugeSeedsAreUsageErrors) {
  for (const char* seed : {"-1", "1.5", "99999999999999999999999"}) {
    SCOPED_TRACE(seed);
    const Outcome r = run({mesh_path("cos426/cube.off"), temp("s.off"), "-seed", seed});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("-seed"), std::string::npos) << r.err;
  }
}

TEST(Pipeline, ParametersOutOfRangeNameTheOperation) {
  const Outcome r = run({mesh_path("cos426/cube.off"), temp("c.off"), "-clustervertices", "0", "1", "1"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "meshpro: error: -clustervertices: parameter dx must be positive, got '0'\n");
}

TEST(Pipeline, LengthsInRadiusUnitsOnAMeshWithNoExtentAreRefusedNamingTheMesh) {
  const std::string point = temp("point.off");
  { std::ofstream(point) << "OFF\n3 1 0\n1 1 1\n1 1 1\n1 1 1\n3 0 1 2\n"; }
  for (const std::vector<std::string>& op : {std::vector<std::string>{"-splitlongedges", "0.1"},
                                             {"-vertexcluster", "0.1"},
                                             {"-fixcracks", "0.01"},
                                             {"-voxelremesh", "0.05"}}) {
    SCOPED_TRACE(op[0]);
    const Outcome r = run({point, temp("p.off"), op[0], op[1]});
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_NE(r.err.find(op[0] + ": the working mesh has no extent"), std::string::npos) << r.err;
  }
}

TEST(Pipeline, InfoReportsTheCubesExactCounts) {
  const Outcome r = run({mesh_path("cos426/cube.off"), "/dev/null", "-info"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* line :
       {"vertices: 8 (isolated: 0)\n", "edges: 12 (boundary: 0)\n", "faces: 6 (quads: 6)\n", "components: 1\n",
        "closed: yes\n", "manifold: yes\n", "euler characteristic: 2\n", "genus: 0\n",
        "self-intersections: 0 face pairs", "zero-area faces: 0 ", "area: 6\n", "volume: 1\n"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << " not in:\n" << r.out;
  EXPECT_EQ(r.out.find("as read"), std::string::npos);
}

TEST(Pipeline, InfoJsonIsOneObjectOnStandardErrorWithTheCubesFacts) {
  const Outcome r = run({mesh_path("cos426/cube.off"), "-", "-infojson"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("OFF", 0), 0u);
  ASSERT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.front(), '{');
  for (const char* field :
       {"\"vertices\": 8,", "\"edges\": 12,", "\"faces\": 6,", "\"boundary_edges\": 0,", "\"closed\": true,",
        "\"manifold_in_file\": true,", "\"self_intersections\": 0,", "\"zero_area_faces\": 0,", "\"genus\": 0,",
        "\"area\": 6,", "\"volume\": 1,", "\"max\": [0.5, 0.5, 0.5]"})
    EXPECT_NE(r.err.find(field), std::string::npos) << field << " not in " << r.err;
  const Outcome open = run({mesh_path("real/nonmanifold/fan3.obj"), "/dev/null", "-infojson"});
  ASSERT_EQ(open.code, 0) << open.err;
  for (const char* field :
       {"\"closed\": false,", "\"manifold_in_file\": false,", "\"volume\": null,", "\"split_nonmanifold_edges\": 1,"})
    EXPECT_NE(open.err.find(field), std::string::npos) << field << " not in " << open.err;
}

TEST(Pipeline, InfoOnARepairedFileSaysWhatTheFileHad) {
  // Three triangles on one edge: a non-manifold edge in the file, split on reading.
  const Outcome r = run({mesh_path("real/nonmanifold/fan3.obj"), "/dev/null", "-info"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("as read: ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("manifold: no in the file (1 edges of more than two faces"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("manifold: yes\n"), std::string::npos) << r.out;
}

TEST(Pipeline, WithTheMeshOnStandardOutputReportsGoToStandardError) {
  const Outcome r = run({mesh_path("cos426/cube.off"), "-", "-info"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("OFF", 0), 0u);
  EXPECT_EQ(r.out.find("vertices:"), std::string::npos) << "the report is mixed into the mesh";
  EXPECT_NE(r.err.find("vertices: 8"), std::string::npos) << r.err;
  std::istringstream mesh(r.out);
  std::string magic;
  size_t v = 0, f = 0;
  mesh >> magic >> v >> f;
  EXPECT_EQ(v, 8u);
  EXPECT_EQ(f, 6u);
}

// Soups written as given (no repairs on the way), for inputs a reader has to repair.
void write_soup_off(const PolygonSoup& soup, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  out << "OFF\n" << soup.points.size() << " " << soup.num_faces() << " 0\n";
  for (const Vec3& p : soup.points) out << p.x << " " << p.y << " " << p.z << "\n";
  for (size_t f = 0; f < soup.num_faces(); ++f) {
    out << soup.face_size(f);
    for (uint32_t k = soup.face_offsets[f]; k < soup.face_offsets[f + 1]; ++k) out << " " << soup.face_vertices[k];
    out << "\n";
  }
}

// The unit cube [x, x + s] x [y, y + s] x [z, z + s] as quads.
PolygonSoup cube_soup(double x, double y, double z, double s) {
  PolygonSoup soup = read_mesh(mesh_path("cos426/cube.off")).to_soup();  // [-0.5, 0.5]^3
  for (Vec3& p : soup.points) p = Vec3{x, y, z} + (p + Vec3{0.5, 0.5, 0.5}) * s;
  return soup;
}

TEST(Pipeline, ALibraryExceptionInAnOperationIsOneLinedAsAPreconditionError) {
  // What a library throws (CGAL's, OpenVDB's, the standard library's) becomes the operation's one
  // line, exit 3 in meshpro.
  const Operation thrower{
      "thrower", {}, "", [](Context&, const Arguments&) { throw std::logic_error("first line\nsecond line"); }};
  Context c;
  try {
    run_operation(thrower, c, {});
    FAIL() << "nothing thrown";
  } catch (const PreconditionError& e) {
    EXPECT_EQ(std::string(e.what()), "-thrower failed: first line second line");
  }
}

TEST(ExactPipeline, CubesTouchingAlongAnEdgeInOneFileUniteWithABoxAcrossTheEdge) {
  // Reading splits the edge's four faces into two pairs; the exact path takes the file's faces
  // (closed in the winding sense) and the result is pinched along what the box leaves of the edge.
  const std::string cubes = temp("edge_cubes.off"), box = temp("edge_box.off");
  write_soup_off(joined(cube_soup(0, 0, 0, 1), cube_soup(1, 1, 0, 1)), cubes);
  write_soup_off(cube_soup(0.5, 0.5, 0.2, 0.6), box);
  const Outcome exact = run({cubes, temp("u.off"), "-union", box, "-info"});
  ASSERT_EQ(exact.code, 0) << exact.err;
  EXPECT_NE(exact.out.find("closed: yes"), std::string::npos) << exact.out;
  EXPECT_NE(exact.out.find("volume: 2.06\n"), std::string::npos) << exact.out;  // two cubes and 2 x 0.1 x 0.5 x 0.6
  // Read back, the result is the closed solid it was written as, with a copy of each point along
  // the pinch for each fan: merging the copies would make edges of four faces, split open.
  const Outcome back = run({temp("u.off"), temp("u_back.off"), "-info"});
  ASSERT_EQ(back.code, 0) << back.err;
  EXPECT_NE(back.out.find("coincident vertices: "), std::string::npos) << back.out;
  EXPECT_EQ(back.out.find("as read:"), std::string::npos) << back.out;
  EXPECT_NE(back.out.find("closed: yes\n"), std::string::npos) << back.out;
  EXPECT_NE(back.out.find("manifold: yes\n"), std::string::npos) << back.out;
  EXPECT_NE(back.out.find("volume: 2.06\n"), std::string::npos) << back.out;
}

TEST(Output, RefusesToOverwriteTheInput) {
  const std::string path = temp("self.off");
  ASSERT_EQ(run({mesh_path("cos426/cube.off"), path}).code, 0);
  const Outcome r = run({path, path, "-translate", "1", "0", "0"});
  EXPECT_EQ(r.code, 4);
  EXPECT_NE(r.err.find("is the input file"), std::string::npos);
  EXPECT_EQ(read_mesh(path).position(0), Vec3(-0.5, -0.5, 0.5));
}

TEST(Output, WritesOffDirectlyIntoDevNullWithoutReplacingIt) {
  const Outcome r = run({mesh_path("cos426/cube.off"), "/dev/null", "-translate", "1", "0", "0"});
  EXPECT_EQ(r.code, 0) << r.err;
  struct stat st;
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(Output, UnwritableFolderIsRefusedBeforeAnyWork) {
  const Outcome r = run({mesh_path("cos426/cube.off"), "/nonexistent-folder/out.off", "-info"});
  EXPECT_EQ(r.code, 4);
  EXPECT_TRUE(r.out.empty());  // -info did not run
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace meshpro::cli

namespace meshpro::cli {
namespace {

std::string shape(const std::string& name) { return meshpro::testing::data_path("shapes/" + name); }

TEST(SurfaceOperations, RevolutionOfTheShippedProfileMakesATorusFromTheEmptyMesh) {
  const std::string out = temp("torus.off");
  const Outcome r =
      run({shape("empty.off"), out, "-revolution", shape("torus_profile.off"), "0", "0", "0", "0", "0", "1", "0.05"});
  ASSERT_EQ(r.code, 0) << r.err;
  const MeshReport rep = report_mesh(read_mesh(out));
  EXPECT_TRUE(rep.closed);
  EXPECT_EQ(rep.genus, 1);
  const double pi = 3.14159265358979323846;
  EXPECT_NEAR(rep.volume, 2 * pi * pi * 1.0 * 0.25 * 0.25, 0.01 * 2 * pi * pi * 0.0625);
}

TEST(SurfaceOperations, BezierAndSweepAddToTheWorkingMesh) {
  const std::string out = temp("added.off");
  const Outcome r = run({shape("empty.off"), out, "-bezier", shape("bump_grid_4x4.off"), "4", "4", "-sweep",
                         shape("circle_section.off"), shape("line_centerline.off")});
  ASSERT_EQ(r.code, 0) << r.err;
  const Mesh m = read_mesh(out);
  EXPECT_EQ(count_components(m), 2u);
  EXPECT_EQ(m.num_vertices(), 16u * 16u + 11u * 24u);
}

TEST(SurfaceOperations, AControlGridOfTheWrongSizeIsAPreconditionError) {
  const std::string out = temp("bad-grid.off");
  std::remove(out.c_str());
  const Outcome r = run({shape("empty.off"), out, "-bezier", shape("bump_grid_4x4.off"), "3", "4"});
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("-bezier: the control mesh has 16 vertices, but a 3 x 4 grid needs 12"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::ifstream(out).good());
}

TEST(SurfaceOperations, AMissingOrMalformedExtraMeshIsAnInputErrorBeforeAnyWork) {
  const Outcome missing =
      run({shape("empty.off"), temp("x.off"), "-info", "-sweep", shape("no-such.off"), shape("line_centerline.off")});
  EXPECT_EQ(missing.code, 2);
  EXPECT_TRUE(missing.out.empty());  // -info did not run
  EXPECT_NE(missing.err.find("no-such.off: cannot open"), std::string::npos) << missing.err;
  const Outcome malformed = run({shape("empty.off"), temp("x.off"), "-bezier",
                                 meshpro::testing::data_path("malformed/nan_coordinate.off"), "2", "2"});
  EXPECT_EQ(malformed.code, 2);
  EXPECT_NE(malformed.err.find("nan_coordinate.off:4:"), std::string::npos) << malformed.err;
}

TEST(SurfaceOperations, AnImageInputIsAHeightField) {
  std::string ppm = "P6\n2 2\n255\n";
  for (int i = 0; i < 4; ++i) ppm.append(3, static_cast<char>(i * 80));
  const std::string in = temp("field.ppm"), out = temp("field.off");
  { std::ofstream(in, std::ios::binary) << ppm; }
  ASSERT_EQ(run({in, out}).code, 0);
  EXPECT_EQ(read_mesh(out).num_faces(), 1u);
}

}  // namespace
}  // namespace meshpro::cli

namespace meshpro::cli {
namespace {
TEST(ExactPipeline, ConsecutiveExactOperationsRoundOnceAtTheEnd) {
  const std::string operand = meshpro::testing::data_path("shapes/offset_cube.off");
  const Outcome r = run({mesh_path("cos426/cube.off"), temp("exact.off"), "-v", "-union", operand, "-subtract",
                         mesh_path("cos426/octa.off"), "-cropcap", "0.1", "0.2", "1", "0.05", "-info"});
  ASSERT_EQ(r.code, 0) << r.err;
  // Each exact step hands its exact result on; -info is the first to need doubles.
  for (const char* op : {"-union: ", "-subtract: ", "-cropcap: "}) {
    const size_t at = r.err.find(std::string("meshpro: ") + op + "0");
    ASSERT_NE(at, std::string::npos) << op << r.err;
    EXPECT_NE(r.err.substr(at, r.err.find('\n', at) - at).find("(exact)"), std::string::npos) << r.err;
  }
  EXPECT_EQ(r.err.find("-info: 0.000 s -> 0 vertices"), std::string::npos);
  // Rounded once, before -info, under the name of the step that made the exact mesh, with its time.
  const std::string rounded = "meshpro: -cropcap: rounding to double, checked exactly: ";
  const size_t rounding = r.err.find(rounded);
  ASSERT_NE(rounding, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("rounding to double", rounding + rounded.size()), std::string::npos) << r.err;
  EXPECT_LT(rounding, r.err.find("meshpro: -info: ")) << r.err;
  EXPECT_NE(r.out.find("closed: yes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("self-intersections: 0 face pairs"), std::string::npos) << r.out;
  const Mesh written = read_mesh(temp("exact.off"));
  EXPECT_TRUE(written.is_closed());
}

// Manifold's pair touching along edges: their union touches itself, which OFF keeps apart and an STL
// file cannot, so writing STL warns; the union's volume is Manifold's 1.5.
TEST(ExactPipeline, AUnionTouchingItselfIsWrittenClosedAndSTLWarnsOfItsCopies) {
  const std::string pair = mesh_path("real/booleans/manifold_union_difference/UnionDifference");
  const Outcome off = run({pair + "1.obj", temp("touching.off"), "-union", pair + "2.obj", "-infojson"});
  ASSERT_EQ(off.code, 0) << off.err;
  EXPECT_EQ(off.err.find("warning"), std::string::npos) << off.err;
  const size_t volume = off.err.find("\"volume\": ");
  ASSERT_NE(volume, std::string::npos) << off.err;
  EXPECT_NEAR(std::stod(off.err.substr(volume + 10)), 1.5, 1e-12) << off.err;
  EXPECT_TRUE(read_mesh(temp("touching.off")).is_closed());
  const Outcome stl = run({pair + "1.obj", temp("touching.stl"), "-union", pair + "2.obj"});
  ASSERT_EQ(stl.code, 0) << stl.err;
  EXPECT_NE(stl.err.find("meshpro: warning: " + temp("touching.stl") + ": STL keeps positions only"), std::string::npos)
      << stl.err;
}

TEST(ExactPipeline, PreconditionFailuresNameTheOperandAndExitThree) {
  const Outcome open =
      run({mesh_path("real/holes/hole_capsule.off"), temp("open.off"), "-union", mesh_path("cos426/cube.off")});
  EXPECT_EQ(open.code, 3);
  EXPECT_NE(open.err.find("meshpro: error: -union: the working mesh is not closed"), std::string::npos) << open.err;
  // An operand that crosses itself means its self-union: taken.
  const Outcome crossing = run({mesh_path("cos426/cube.off"), temp("si.off"), "-intersect",
                                mesh_path("real/booleans/manifold_self_intersect/self_intersectA.obj")});
  EXPECT_EQ(crossing.code, 0) << crossing.err;
  const Outcome cap = run({mesh_path("real/holes/hole_capsule.off"), temp("cap.off"), "-cropcap", "0", "0", "1", "0"});
  EXPECT_EQ(cap.code, 3);
  struct stat st;
  EXPECT_NE(::stat(temp("cap.off").c_str(), &st), 0);  // nothing written
}

// A sphere with a hole two default voxels wide, and a box overlapping it, written to files.
struct HoledPair {
  std::string sphere, box;
  double expected_union = 0;  // of the closed sphere and the box, by the exact path
};
HoledPair holed_pair() {
  HoledPair p{temp("holed_sphere.off"), temp("box.off")};
  const double h = Context::kDefaultVoxelSize * std::sqrt(3.0);  // the sphere's radius is sqrt(3)
  write_mesh(meshpro::testing::sphere_with_hole(48, 2 * h), p.sphere);
  Mesh box = box_grid(2, {1, 1, 1});
  translate(box, {0.5, -0.5, -0.5});
  write_mesh(box, p.box);
  write_mesh(geodesic_sphere(48), temp("closed_sphere.off"));
  const Outcome exact = run({temp("closed_sphere.off"), temp("exact_union.off"), "-union", p.box});
  EXPECT_EQ(exact.code, 0) << exact.err;
  p.expected_union = report_mesh(read_mesh(temp("exact_union.off"))).volume;
  return p;
}

TEST(VoxelPipeline, ExactRefusesAHoledOperandAutoWarnsAndSucceedsVoxelSucceeds) {
  const HoledPair p = holed_pair();
  const Outcome exact = run({p.sphere, temp("exact.off"), "-union", p.box});
  EXPECT_EQ(exact.code, 3);
  EXPECT_NE(exact.err.find("is not closed"), std::string::npos) << exact.err;
  EXPECT_NE(exact.err.find("-boolean voxel"), std::string::npos) << exact.err;

  const Outcome automatic = run({p.sphere, temp("auto.off"), "-boolean", "auto", "-union", p.box});
  ASSERT_EQ(automatic.code, 0) << automatic.err;
  EXPECT_EQ(automatic.err.rfind("meshpro: warning: -union: the working mesh is not closed", 0), 0u) << automatic.err;
  EXPECT_NE(automatic.err.find("using the voxel path"), std::string::npos);
  EXPECT_EQ(std::count(automatic.err.begin(), automatic.err.end(), '\n'), 1);
  const Mesh result = read_mesh(temp("auto.off"));
  EXPECT_TRUE(result.is_closed());
  EXPECT_EQ(exact::count_self_intersections(result), 0u);
  EXPECT_NEAR(report_mesh(result).volume, p.expected_union, 0.01 * p.expected_union);

  const Outcome voxel = run({p.sphere, temp("voxel.off"), "-v", "-boolean", "voxel", "-union", p.box});
  ASSERT_EQ(voxel.code, 0) << voxel.err;
  EXPECT_EQ(voxel.err.find("warning"), std::string::npos) << voxel.err;
  for (const char* part :
       {"active voxels", "voxelize the working mesh", "combine", "extract", "winding number", "volume"})
    EXPECT_NE(voxel.err.find(part), std::string::npos) << part << "\n" << voxel.err;
}

TEST(VoxelPipeline, ExactRefusesAnUnstitchedCubeAutoWarnsAndUnitesItWithABox) {
  const std::string cube = temp("unstitched_cube.off"), box = temp("box_for_cube.off");
  write_mesh(meshpro::testing::unstitched_cube(0.003), cube);
  Mesh b = box_grid(2, {1, 1, 1});
  translate(b, {0.5, 0.25, 0.25});
  write_mesh(b, box);
  const Outcome exact = run({cube, temp("cube_exact.off"), "-union", box});
  EXPECT_EQ(exact.code, 3);
  EXPECT_NE(exact.err.find("the working mesh is not closed"), std::string::npos) << exact.err;
  const Outcome automatic = run({cube, temp("cube_auto.off"), "-boolean", "auto", "-union", box});
  ASSERT_EQ(automatic.code, 0) << automatic.err;
  EXPECT_EQ(automatic.err.rfind("meshpro: warning: -union: the working mesh is not closed", 0), 0u) << automatic.err;
  const Mesh result = read_mesh(temp("cube_auto.off"));
  EXPECT_TRUE(result.is_closed());
  EXPECT_EQ(exact::count_self_intersections(result), 0u);
  const double expected = 2 - 0.5 * 0.75 * 0.75;  // cube + box - their overlap
  EXPECT_NEAR(report_mesh(result).volume, expected, 0.01 * expected);
}

TEST(VoxelPipeline, AutoTakesTheExactPathWhenBothOperandsAllowIt) {
  const Outcome r = run({mesh_path("cos426/cube.off"), temp("auto_exact.off"), "-v", "-boolean", "auto", "-union",
                         meshpro::testing::data_path("shapes/offset_cube.off")});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("active voxels"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(exact)"), std::string::npos) << r.err;
}

TEST(VoxelPipeline, SettingsAreCheckedAsUsage) {
  const Outcome word = run({mesh_path("cos426/cube.off"), temp("w.off"), "-boolean", "fuzzy"});
  EXPECT_EQ(word.code, 1);
  EXPECT_NE(word.err.find("-boolean: parameter method must be one of exact | voxel | auto, got 'fuzzy'"),
            std::string::npos)
      << word.err;
  EXPECT_EQ(run({mesh_path("cos426/cube.off"), temp("w.off"), "-voxelsize", "0"}).code, 1);
  EXPECT_EQ(run({mesh_path("cos426/cube.off"), temp("w.off"), "-voxelremesh", "-1"}).code, 1);
  EXPECT_EQ(run({mesh_path("cos426/cube.off"), temp("w.off"), "-voxeladaptivity", "2"}).code, 1);
}

TEST(VoxelPipeline, AVoxelSizeBeyondTheMachinesMemoryIsRefusedAndNothingIsWritten) {
  const std::string out = temp("huge.off");
  std::remove(out.c_str());
  const Outcome r = run({mesh_path("cos426/cube.off"), out, "-voxelsize", "1e-6", "-voxelremesh", "1e-6"});
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("more than the"), std::string::npos) << r.err;
  struct stat st;
  EXPECT_NE(::stat(out.c_str(), &st), 0);
}

TEST(VoxelPipeline, TheMemoryCeilingIsConfigurable) {
  // The unit cube at the default voxel size needs about 50 MB: refused under a 10 MB ceiling.
  ::setenv("MESHPRO_MEMORY_LIMIT_MB", "10", 1);
  const Outcome limited = run({mesh_path("cos426/cube.off"), temp("limited.off"), "-voxelremesh", "0.01"});
  ::unsetenv("MESHPRO_MEMORY_LIMIT_MB");
  EXPECT_EQ(limited.code, 3);
  EXPECT_NE(limited.err.find("more than the 10 MB available"), std::string::npos) << limited.err;
  EXPECT_EQ(run({mesh_path("cos426/cube.off"), temp("limited.off"), "-voxelremesh", "0.01"}).code, 0);
}

TEST(VoxelPipeline, OffsetAndRemeshRunFromTheCommandLine) {
  const Outcome r =
      run({mesh_path("cos426/cube.off"), temp("offset.off"), "-voxeltriangles", "-offset", "0.05", "-info"});
  ASSERT_EQ(r.code, 0) << r.err;
  const double d = 0.05 * std::sqrt(3.0) / 2, pi = 3.14159265358979323846;  // the unit cube's radius is sqrt(3)/2
  const double expected = 1 + 6 * d + 3 * pi * d * d + 4.0 / 3.0 * pi * d * d * d;
  const Mesh grown = read_mesh(temp("offset.off"));
  EXPECT_NEAR(report_mesh(grown).volume, expected, 0.005 * expected);
  EXPECT_EQ(report_mesh(grown).faces_by_degree.size(), 1u);  // triangles only
  EXPECT_NE(r.out.find("self-intersections: 0 face pairs"), std::string::npos) << r.out;
}

// Ctrl-C (SIGINT) or SIGTERM during a long voxelization ends the run with 128 + the signal and
// leaves no file behind.
TEST(VoxelPipeline, InterruptingALongVoxelizationLeavesNoOutput) {
  for (const int signal_number : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(signal_number);
    const std::string folder = ::testing::TempDir() + "meshpro_interrupt_" + std::to_string(::getpid());
    ::mkdir(folder.c_str(), 0755);
    const std::string out = folder + "/out.off";
    const pid_t child = ::fork();
    if (child == 0) {
      const std::string input = mesh_path("cos426/cube.off");
      // About 13 s uninterrupted; the signal comes while it voxelizes.
      ::execl(MESHPRO_BINARY, "meshpro", input.c_str(), out.c_str(), "-voxelremesh", "0.0015", "-loop", nullptr);
      ::_exit(127);
    }
    ASSERT_GT(child, 0);
#ifdef MESHPRO_SANITIZED
    // An instrumented meshpro takes longer to reach its signal handler (and voxelizes far longer).
    ::usleep(3000 * 1000);
#else
    ::usleep(700 * 1000);
#endif
    ::kill(child, signal_number);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << " before its handler was installed";
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal_number);
    struct stat st;
    EXPECT_NE(::stat(out.c_str(), &st), 0);
    EXPECT_EQ(::rmdir(folder.c_str()), 0) << "files were left in " << folder;
  }
}

}  // namespace
}  // namespace meshpro::cli

namespace meshpro::cli {
namespace {

TEST(Defects, VoxelResultsHaveNoZeroAreaOrCrossingFaces) {
  // Two cubes touching along an edge: the isosurface pinches there; OpenVDB's extraction gave
  // zero-area and crossing faces, which must be extracted again or refused, never written.
  const std::string cubes = temp("voxel_edge_cubes.off");
  write_soup_off(joined(cube_soup(0, 0, 0, 1), cube_soup(1, 1, 0, 1)), cubes);
  for (const bool triangles : {false, true}) {
    SCOPED_TRACE(triangles ? "triangles" : "quads");
    std::vector<std::string> args = {cubes, temp("voxel_cubes_out.off")};
    if (triangles) args.push_back("-voxeltriangles");
    args.insert(args.end(), {"-voxelremesh", "0.02"});
    const Outcome r = run(args);
    ASSERT_EQ(r.code, 0) << r.err;
    const Mesh out = read_mesh(temp("voxel_cubes_out.off"));
    EXPECT_TRUE(out.is_closed());
    EXPECT_EQ(exact::count_zero_area_faces(out), 0u);
    EXPECT_EQ(exact::count_self_intersections(out), 0u);
    EXPECT_NEAR(report_mesh(out).volume, 2.0, 0.05);
  }
}

TEST(Defects, AnEmptyVoxelUnionIsRefusedNamingAVoxelSizeThatHoldsTheOperands) {
  // A cube a thousandth of the working mesh's size, and a thin open box (a slab without its top,
  // signed by its winding number): at the default voxel size both vanish, and an empty union is
  // never the answer.
  const std::string slab = temp("thin_slab.off"), speck = temp("speck.off");
  PolygonSoup s = cube_soup(0, 0, 0, 1);
  for (Vec3& p : s.points) p.z *= 0.001;
  s.face_offsets.pop_back();  // the last quad
  s.face_vertices.resize(s.face_offsets.back());
  std::remove(temp("empty_union.off").c_str());
  write_soup_off(s, slab);
  write_soup_off(cube_soup(0.3, 0.3, 0, 0.001), speck);
  const Outcome r = run({slab, temp("empty_union.off"), "-boolean", "voxel", "-union", speck});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("the union has no volume"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("-voxelsize"), std::string::npos) << r.err;
  EXPECT_FALSE(std::ifstream(temp("empty_union.off")).good());
}

TEST(Defects, CropCapOfACrossingMeshIsRefusedAtOnceNamingFixIntersections) {
  const std::string crossing = temp("crossing_cubes.off");
  write_soup_off(joined(cube_soup(0, 0, 0, 1), cube_soup(0.5, 0.3, 0.2, 1)), crossing);
  const Outcome r = run({crossing, temp("capped.off"), "-cropcap", "0.2", "0.3", "1", "-0.6"});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("-fixintersections"), std::string::npos) << r.err;
  // -crop keeps working on it.
  EXPECT_EQ(run({crossing, temp("cropped.off"), "-crop", "0.2", "0.3", "1", "-0.6"}).code, 0);
}

TEST(Defects, FixHolesRefusesWhatItCannotClose) {
  // Three triangles on one edge: split on reading into three loose triangles, each a flat part
  // whose only patch is the triangle itself reversed, lying on it: refused before anything is made.
  const Outcome r = run({mesh_path("real/nonmanifold/fan3.obj"), temp("fan3_filled.off"), "-fixholes"});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("is flat"), std::string::npos) << r.err;
  EXPECT_FALSE(std::ifstream(temp("fan3_filled.off")).good());
  // Where it succeeds, the written file is closed.
  ASSERT_EQ(run({mesh_path("real/holes/hole_capsule.off"), temp("capsule_filled.off"), "-fixholes"}).code, 0);
  EXPECT_TRUE(read_mesh(temp("capsule_filled.off")).is_closed());
}

TEST(Defects, FixHolesCutsAPatchThatLiesOnAQuadTheHoleSharesAnEdgeWith) {
  // A quad whose diagonal 0-2 is also an edge of a neighbouring triangle: fanned from corner 0, its
  // triangle (0, 1, 2) reuses that edge's side and CGAL's surface mesh refuses a face (the old
  // code then wrote through the null face index). The hole 0-1-2 lies in the quad's plane, so every
  // patch of it covers half the quad, reversed: a fin of no thickness. Cut along it, the two cancel
  // and the faces enclose the tetrahedron 0, 2, 3, 4.
  const std::string path = temp("quad_diagonal.off");
  std::ofstream(path) << "OFF\n5 4 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n4 0 1 2 3\n3 0 3 4\n3 0 4 2\n3 3 2 4\n";
  const Outcome r = run({path, temp("quad_diagonal_filled.off"), "-fixholes"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("cut along its crossings"), std::string::npos) << r.err;
  const Mesh out = read_mesh(temp("quad_diagonal_filled.off"));
  EXPECT_TRUE(out.is_closed());
  EXPECT_EQ(exact::count_self_intersections(out), 0u);
  EXPECT_EQ(out.num_faces(), 4u);
  EXPECT_DOUBLE_EQ(exact::exact_volume(out), 1.0 / 6);
}

TEST(Defects, FixIntersectionsGivesUpAtItsTimeLimitWhereCgalDoesNotTerminate) {
  // 54 open tubes crossing one another: CGAL's autorefinement ran for minutes without end. The
  // cutting runs in a child process under a limit (lowered here to keep the test short).
  ::setenv("MESHPRO_CUT_SECONDS", "2", 1);
  const Outcome r = run({mesh_path("generated/open_tubes_crossing.off"), temp("tubes.off"), "-fixintersections"});
  ::unsetenv("MESHPRO_CUT_SECONDS");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("did not finish within 2 s"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::ifstream(temp("tubes.off")).good());
}

TEST(Defects, FixIntersectionsLeavesAMeshWithoutCrossingsAsItIs) {
  // A Moebius strip, cut along its seam on reading: CGAL's autorefinement crashed on its
  // coincident seam vertices although nothing crosses.
  const Outcome r = run({mesh_path("real/nonmanifold/moebius.obj"), temp("moebius.off"), "-fixintersections"});
  ASSERT_EQ(r.code, 0) << r.err;
  const Mesh in = read_mesh(mesh_path("real/nonmanifold/moebius.obj")), out = read_mesh(temp("moebius.off"));
  EXPECT_EQ(out.num_faces(), in.num_faces());
  EXPECT_EQ(exact::count_self_intersections(out), 0u);
}

TEST(Pipeline, InfoCountsZeroAreaFacesExactly) {
  // A triangle with collinear corners beside a proper one: the reader keeps it (its corners are
  // distinct), and -info names it, as the benchmarks' check of other tools' outputs needs.
  PolygonSoup soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0.5, 0}};
  soup.face_vertices = {0, 1, 2, 2, 1, 3};  // 3 is the midpoint of 1-2: no area
  soup.face_offsets = {0, 3, 6};
  write_soup_off(soup, temp("sliver.off"));
  const Outcome r = run({temp("sliver.off"), "/dev/null", "-info"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("zero-area faces: 1 (exact predicates)"), std::string::npos) << r.out;
  const Outcome json = run({temp("sliver.off"), "/dev/null", "-infojson"});
  EXPECT_NE(json.err.find("\"zero_area_faces\": 1,"), std::string::npos) << json.err;
}

}  // namespace
}  // namespace meshpro::cli
