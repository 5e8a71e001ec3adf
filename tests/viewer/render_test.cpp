// What meshview draws, asserted on the pixels: runs under xvfb-run (see tests/CMakeLists.txt).
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>
#include <stb_image.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "approx/analysis/normals_curvature.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/mesh/bounding_box.h"
#include "approx/surfaces/primitive_shapes.h"
#include "test_support.h"
#include "viewer/controls.h"
#include "viewer/renderer.h"
#include "viewer/window.h"

namespace meshpro::viewer {
namespace {

constexpr int kSize = 800;

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  const uint8_t* at(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
  bool is_background(int x, int y) const {
    const uint8_t* p = at(x, y);
    for (int c = 0; c < 3; ++c)
      if (std::abs(p[c] - static_cast<int>(255 * kBackground[c] + 0.5f)) > 2) return false;
    return true;
  }
};

// One hidden window for the whole program: GLFW allows one initialisation at a time.
class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    window_ = std::make_unique<Window>(kSize, kSize, "meshview test", false, nullptr);
    renderer_ = std::make_unique<Renderer>();
  }
  static void TearDownTestSuite() {
    renderer_.reset();
    window_.reset();
  }
  static Image render(const Session& session, const Controls& controls) {
    OffscreenTarget target(kSize, kSize);
    target.bind();
    renderer_->draw(session, controls, kSize, kSize);
    return Image{kSize, kSize, target.read()};
  }
  static std::unique_ptr<Window> window_;
  static std::unique_ptr<Renderer> renderer_;
};
std::unique_ptr<Window> RenderTest::window_;
std::unique_ptr<Renderer> RenderTest::renderer_;

struct Coverage {
  double fraction = 0;
  double min_x = 1e9, max_x = -1, min_y = 1e9, max_y = -1;  // of the covered pixels
};

Coverage coverage(const Image& image) {
  Coverage c;
  size_t covered = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (!image.is_background(x, y)) {
        ++covered;
        c.min_x = std::min<double>(c.min_x, x), c.max_x = std::max<double>(c.max_x, x);
        c.min_y = std::min<double>(c.min_y, y), c.max_y = std::max<double>(c.max_y, y);
      }
  c.fraction = static_cast<double>(covered) / (image.width * image.height);
  return c;
}

std::vector<std::string> shipped_meshes() {
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(testing::mesh_path("")))
    if (entry.is_regular_file() && entry.path().extension() != ".md") paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

TEST_F(RenderTest, EveryShippedMeshFillsAPlausibleCentredPartOfTheFrame) {
  const std::vector<std::string> paths = shipped_meshes();
  ASSERT_GT(paths.size(), 40u);
  for (const std::string& path : paths) {
    SCOPED_TRACE(path);
    Mesh mesh;
    try {
      mesh = read_mesh(path);
    } catch (const Error&) {
      continue;  // the malformed-input corpus is not under meshes/, but a reader's refusal is not this test's
    }
    double area = 0;
    for (Index f = 0; f < mesh.num_faces(); ++f) area += face_area(mesh, f);
    if (area == 0) continue;  // cgal_all_degen: one zero-area face, nothing to see
    const double radius = bounding_box(mesh).radius();
    Session session(std::move(mesh));
    std::ostringstream out;
    Controls controls(session, out, kSize, kSize);
    const Image image = render(session, controls);
    ASSERT_EQ(image.rgb.size(), static_cast<size_t>(kSize) * kSize * 3);
    const Coverage c = coverage(image);
    // The whole bounding sphere fits in the frame from 2.5 radii, so a mesh covers at most the
    // disc of the sphere (about 60%); a flat or thin one covers less but not nothing (the wing of
    // bad-stl-wing, seen end-on, covers 0.25%). A mesh whose surface is a small share of its
    // bounding sphere's covers less again: Cauchy's formula gives a closed surface a mean shadow of a
    // quarter of its area, so Generic_Twin's scattered rods (area 2e-4 of the sphere's) cover 1.4e-4.
    const double surface_share = area / (4 * M_PI * radius * radius);
    EXPECT_GT(c.fraction, std::min(0.001, 0.1 * surface_share));
    EXPECT_LT(c.fraction, 0.65);
    EXPECT_GT(c.min_x, 0);
    EXPECT_LT(c.max_x, kSize - 1);
    EXPECT_GT(c.min_y, 0);
    EXPECT_LT(c.max_y, kSize - 1);
    // The centre of the covered box is the centre of the frame, up to perspective.
    EXPECT_NEAR((c.min_x + c.max_x) / 2, kSize / 2, 0.1 * kSize);
    EXPECT_NEAR((c.min_y + c.max_y) / 2, kSize / 2, 0.1 * kSize);
  }
}

TEST_F(RenderTest, TogglingFacesOffLeavesOnlyTheEdgesAndEdgesAddLines) {
  Session session(geodesic_sphere(6));
  std::ostringstream out;
  Controls controls(session, out, kSize, kSize);
  const Image faces = render(session, controls);
  controls.on_key(GLFW_KEY_F, GLFW_PRESS, 0);
  const Image nothing = render(session, controls);
  EXPECT_EQ(coverage(nothing).fraction, 0);
  controls.on_key(GLFW_KEY_E, GLFW_PRESS, 0);
  const Image wire = render(session, controls);
  EXPECT_GT(coverage(wire).fraction, 0.001);
  EXPECT_LT(coverage(wire).fraction, coverage(faces).fraction);
  controls.on_key(GLFW_KEY_F, GLFW_PRESS, 0);
  const Image both = render(session, controls);
  EXPECT_NE(both.rgb, faces.rgb);
  EXPECT_NEAR(coverage(both).fraction, coverage(faces).fraction, 0.01);
}

struct Hues {
  double red = 0, blue = 0;  // fractions of the covered pixels
};

Hues hues(const Image& image) {
  size_t covered = 0, red = 0, blue = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      if (image.is_background(x, y)) continue;
      ++covered;
      const uint8_t* p = image.at(x, y);
      red += p[0] > p[2] + 40 && p[0] > p[1] + 40;
      blue += p[2] > p[0] + 40;
    }
  return {static_cast<double>(red) / covered, static_cast<double>(blue) / covered};
}

TEST_F(RenderTest, CurvatureColoursASphereOneRedAndATorusBothRedAndBlue) {
  std::ostringstream out;
  Session sphere(geodesic_sphere(16));
  Controls on_sphere(sphere, out, kSize, kSize);
  on_sphere.on_key(GLFW_KEY_C, GLFW_PRESS, 0);
  const Hues s = hues(render(sphere, on_sphere));
  EXPECT_GT(s.red, 0.95);  // the specular highlight is the rest
  EXPECT_EQ(s.blue, 0);
  Session torus_session(torus(96, 48, 1.0, 0.4, true));
  Controls on_torus(torus_session, out, kSize, kSize);
  on_torus.camera.rotate(0, -kSize / 6.0, kSize, kSize);  // tilt, so the inner (saddle) side shows
  const Hues plain = hues(render(torus_session, on_torus));
  EXPECT_LT(plain.red + plain.blue, 0.01);  // grey, but for the tinted inside seen at the rim
  on_torus.on_key(GLFW_KEY_C, GLFW_PRESS, 0);
  const Hues t = hues(render(torus_session, on_torus));
  EXPECT_GT(t.red, 0.2);
  EXPECT_GT(t.blue, 0.1);
}

TEST_F(RenderTest, TheSameInputRendersToTheSamePixelsTwice) {
  Session session(read_mesh(testing::mesh_path("real/clean/spot.obj")));
  std::ostringstream out;
  Controls controls(session, out, kSize, kSize);
  controls.on_key(GLFW_KEY_E, GLFW_PRESS, 0);
  const Image first = render(session, controls);
  Session again(read_mesh(testing::mesh_path("real/clean/spot.obj")));
  Controls controls_again(again, out, kSize, kSize);
  controls_again.on_key(GLFW_KEY_E, GLFW_PRESS, 0);
  EXPECT_EQ(render(again, controls_again).rgb, first.rgb);
}

TEST_F(RenderTest, EveryDisplayOptionChangesThePicture) {
  Session session(read_mesh(testing::mesh_path("cos426/dodeca.off")));
  std::ostringstream out;
  Controls controls(session, out, kSize, kSize);
  controls.on_cursor(kSize / 2.0, kSize / 2.0);
  const Image base = render(session, controls);
  for (const int key : {GLFW_KEY_S, GLFW_KEY_E, GLFW_KEY_V, GLFW_KEY_N, GLFW_KEY_C, GLFW_KEY_B, GLFW_KEY_SPACE}) {
    Controls toggled(session, out, kSize, kSize);
    toggled.on_cursor(kSize / 2.0, kSize / 2.0);
    toggled.on_key(key, GLFW_PRESS, 0);
    EXPECT_NE(render(session, toggled).rgb, base.rgb) << "key " << key;
  }
}

// The fraction of pixels whose colour differs by more than 8 in some channel.
double differing_fraction(const Image& a, const Image& b) {
  size_t differing = 0;
  for (size_t i = 0; i + 2 < a.rgb.size(); i += 3)
    for (size_t c = 0; c < 3; ++c)
      if (std::abs(int(a.rgb[i + c]) - int(b.rgb[i + c])) > 8) {
        ++differing;
        break;
      }
  return static_cast<double>(differing) / (a.rgb.size() / 3);
}

TEST_F(RenderTest, SmoothShadingKeepsSharpEdgesSharpAndTheKeyTurnsItOff) {
  Session session(read_mesh(testing::mesh_path("cos426/cube.off")));
  std::ostringstream out;
  Controls smooth(session, out, kSize, kSize), flat(session, out, kSize, kSize), blob(session, out, kSize, kSize);
  flat.on_key(GLFW_KEY_S, GLFW_PRESS, 0);
  ASSERT_FALSE(flat.display.smooth);
  // 30, 45, 60, 90, then off: smooth across every edge, the cube a shaded blob.
  for (int k = 0; k < 4; ++k) blob.on_key(GLFW_KEY_A, GLFW_PRESS, 0);
  ASSERT_EQ(blob.display.crease_degrees, 180);
  const Image smooth_image = render(session, smooth), flat_image = render(session, flat),
              blob_image = render(session, blob);
  EXPECT_LT(differing_fraction(smooth_image, flat_image), 0.005)
      << "the cube's faces are not flat under smooth shading";
  EXPECT_GT(differing_fraction(blob_image, flat_image), 0.05) << "turning sharp edges off changed nothing";
}

// meshview as a program: the image files it writes, and its refusal without a display.
struct ProgramRun {
  int exit_code = -1;
  std::string err;
};

ProgramRun run_meshview(const std::vector<std::string>& args, bool with_display = true) {
  const std::string err_path = ::testing::TempDir() + "meshview_stderr.txt";
  const pid_t child = ::fork();
  if (child == 0) {
    if (!with_display) ::unsetenv("DISPLAY"), ::unsetenv("WAYLAND_DISPLAY");
    if (!std::freopen(err_path.c_str(), "w", stderr)) ::_exit(126);
    if (!std::freopen("/dev/null", "w", stdout)) ::_exit(126);
    std::vector<char*> argv{const_cast<char*>("meshview")};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(MESHVIEW_BINARY, argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  std::ifstream in(err_path);
  std::stringstream err;
  err << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, err.str()};
}

TEST(Meshview, WritesAnEightHundredSquareImageInEachFormatAndTheMesh) {
  const std::string dir = ::testing::TempDir();
  const std::string spot = testing::mesh_path("real/clean/spot.obj");
  for (const std::string name : {"mv.png", "mv.jpg", "mv.ppm"}) {
    std::filesystem::remove(dir + name);
    const ProgramRun run = run_meshview({spot, "-output_image", dir + name, "-exit_immediately"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    int w = 0, h = 0, channels = 0;
    unsigned char* pixels = stbi_load((dir + name).c_str(), &w, &h, &channels, 3);
    ASSERT_NE(pixels, nullptr) << name;
    EXPECT_EQ(w, 800);
    EXPECT_EQ(h, 800);
    stbi_image_free(pixels);
  }
  // The same input, the same bytes.
  ASSERT_EQ(run_meshview({spot, "-output_image", dir + "mv2.png", "-exit_immediately"}).exit_code, 0);
  std::ifstream a(dir + "mv.png", std::ios::binary), b(dir + "mv2.png", std::ios::binary);
  EXPECT_TRUE(std::equal(std::istreambuf_iterator<char>(a), {}, std::istreambuf_iterator<char>(b)));
  // Ours beyond the spec: -image_size, and -keys pressed before the frame.
  ASSERT_EQ(
      run_meshview({spot, "-image_size", "200", "-keys", "EC", "-output_image", dir + "small.png", "-exit_immediately"})
          .exit_code,
      0);
  int w = 0, h = 0, channels = 0;
  unsigned char* small = stbi_load((dir + "small.png").c_str(), &w, &h, &channels, 3);
  ASSERT_NE(small, nullptr);
  EXPECT_EQ(w, 200);
  EXPECT_EQ(h, 200);
  stbi_image_free(small);
  const ProgramRun mesh = run_meshview({spot, "-output_mesh", dir + "mv.off", "-exit_immediately"});
  ASSERT_EQ(mesh.exit_code, 0) << mesh.err;
  EXPECT_EQ(read_mesh(dir + "mv.off").num_faces(), read_mesh(spot).num_faces());
}

TEST(Meshview, WithoutADisplayItFailsWithOneLineAndExitTwo) {
  const std::string out = ::testing::TempDir() + "no_display.png";
  std::filesystem::remove(out);
  const ProgramRun run =
      run_meshview({testing::mesh_path("cos426/cube.off"), "-output_image", out, "-exit_immediately"}, false);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err.rfind("meshview: error: cannot open a window: ", 0), 0u) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Meshview, HelpPrintsTheUsageOptionsAndKeysAndExitsZero) {
  for (const char* flag : {"-help", "--help"}) {
    SCOPED_TRACE(flag);
    const std::string out_path = ::testing::TempDir() + "meshview_help.txt";
    const pid_t child = ::fork();
    if (child == 0) {
      if (!std::freopen(out_path.c_str(), "w", stdout)) ::_exit(126);
      ::execl(MESHVIEW_BINARY, "meshview", flag, static_cast<char*>(nullptr));
      ::_exit(127);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    std::ifstream in(out_path);
    std::stringstream text;
    text << in.rdbuf();
    for (const char* word :
         {"usage: meshview IN", "-output_image", "-exit_immediately", "keys:", "curvature", "mouse:"})
      EXPECT_NE(text.str().find(word), std::string::npos) << word << " not in:\n" << text.str();
  }
}

TEST(Meshview, BadArgumentsAndInputsGetTheirExitCodes) {
  const std::string cube = testing::mesh_path("cos426/cube.off");
  EXPECT_EQ(run_meshview({}).exit_code, 1);
  EXPECT_EQ(run_meshview({cube, "-output_image", "x.gif", "-exit_immediately"}).exit_code, 1);
  EXPECT_EQ(run_meshview({cube, "-frobnicate"}).exit_code, 1);
  EXPECT_EQ(run_meshview({cube, "-keys", "E1", "-exit_immediately"}).exit_code, 1);
  EXPECT_EQ(run_meshview({cube, "-image_size", "10", "-exit_immediately"}).exit_code, 1);
  EXPECT_EQ(run_meshview({cube, "-image_size", "2x", "-exit_immediately"}).exit_code, 1);
  const ProgramRun missing = run_meshview({"/nonexistent.off", "-exit_immediately"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent.off"), std::string::npos);
  EXPECT_EQ(run_meshview({cube, "-output_image", "/nonexistent-folder/x.png", "-exit_immediately"}).exit_code, 4);
}

}  // namespace
}  // namespace meshpro::viewer
