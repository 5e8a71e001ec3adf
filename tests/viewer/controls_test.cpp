// The viewer's camera, keys, mouse, picking, operations and files, driven through the same
// functions GLFW's callbacks call; no display needed.
#define GLFW_INCLUDE_NONE
#include "viewer/controls.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>
#include <stb_image.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "approx/analysis/normals_curvature.h"
#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/mesh/bounding_box.h"
#include "approx/surfaces/primitive_shapes.h"
#include "cli/registry.h"
#include "test_support.h"
#include "viewer/curvature_colours.h"
#include "viewer/image_file.h"
#include "viewer/shading_normals.h"

namespace meshpro::viewer {
namespace {

constexpr double kPi = 3.14159265358979323846;

Mesh unit_cube() { return read_mesh(testing::mesh_path("cos426/cube.off")); }  // [-0.5, 0.5]^3

void expect_near(const Vec3& a, const Vec3& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

void drag(Controls& c, int button, int mods, double x0, double y0, double x1, double y1) {
  c.on_cursor(x0, y0);
  c.on_mouse_button(button, GLFW_PRESS, mods);
  constexpr int kSteps = 10;  // GLFW reports a drag as many small moves
  for (int k = 1; k <= kSteps; ++k) c.on_cursor(x0 + (x1 - x0) * k / kSteps, y0 + (y1 - y0) * k / kSteps);
  c.on_mouse_button(button, GLFW_RELEASE, mods);
}

TEST(Camera, StartsLookingDownMinusZAtTheCentreFromTwoAndAHalfRadii) {
  Session session(geodesic_sphere(4, 2.0, {1, 2, 3}));
  std::ostringstream out;
  Controls c(session, out);
  const double r = bounding_box(session.mesh()).radius();
  expect_near(c.camera.eye(), Vec3{1, 2, 3 + 2.5 * r}, 1e-9);
  const Mat4 view = c.camera.view();
  expect_near(view.transform_point({1, 2, 3}), {0, 0, -2.5 * r}, 1e-9);
  expect_near(view.transform_point({1, 3, 3}), {0, 1, -2.5 * r}, 1e-9);  // +y up
  const Ray centre = c.camera.ray_through(400, 400, 800, 800);
  expect_near(centre.direction, {0, 0, -1}, 1e-12);
}

TEST(Camera, ARotateDragAcrossHalfTheWidthTurnsAQuarterAboutTheVerticalAxis) {
  Session session(geodesic_sphere(4));
  std::ostringstream out;
  Controls c(session, out);
  const double d = c.camera.distance();
  drag(c, GLFW_MOUSE_BUTTON_LEFT, 0, 200, 400, 600, 400);
  // The mesh turned, its near side following the mouse to the right: the point that faced the
  // camera (+z) is now on the right (+x in the eye), and +x went to the back.
  const Mat4 view = c.camera.view();
  expect_near(view.transform_point({0, 0, 1}), {1, 0, -d}, 1e-9);
  expect_near(view.transform_point({1, 0, 0}), {0, 0, -d - 1}, 1e-9);
  expect_near(view.transform_point({0, 1, 0}), {0, 1, -d}, 1e-9);  // the vertical stays
  EXPECT_NEAR(c.camera.distance(), d, 1e-12);
}

TEST(Camera, AVerticalRotateDragTurnsAboutTheHorizontalAxis) {
  Session session(geodesic_sphere(4));
  std::ostringstream out;
  Controls c(session, out);
  const double d = c.camera.distance();
  drag(c, GLFW_MOUSE_BUTTON_LEFT, 0, 400, 200, 400, 600);
  // Dragging down by half the height: the front (+z) goes down, the top (+y) comes to the front.
  const Mat4 view = c.camera.view();
  expect_near(view.transform_point({0, 0, 1}), {0, -1, -d}, 1e-9);
  expect_near(view.transform_point({0, 1, 0}), {0, 0, -d + 1}, 1e-9);
}

TEST(Camera, ShiftDragAndMiddleDragZoomCtrlDragPans) {
  Session session(geodesic_sphere(4));
  std::ostringstream out;
  Controls c(session, out);
  const double d = c.camera.distance();
  drag(c, GLFW_MOUSE_BUTTON_LEFT, GLFW_MOD_SHIFT, 400, 400, 400, 800);  // down half the height: e times farther
  EXPECT_NEAR(c.camera.distance(), d * std::exp(1.0), 1e-9 * d);
  drag(c, GLFW_MOUSE_BUTTON_MIDDLE, 0, 400, 800, 400, 400);  // and back
  EXPECT_NEAR(c.camera.distance(), d, 1e-9 * d);
  expect_near(c.camera.target(), {0, 0, 0}, 1e-12);
  // Panning: the centre, under the cursor at the start, is under it at the end.
  drag(c, GLFW_MOUSE_BUTTON_LEFT, GLFW_MOD_CONTROL, 400, 400, 500, 300);
  const Ray through_cursor = c.camera.ray_through(500, 300, 800, 800);
  const Vec3 to_centre = Vec3{0, 0, 0} - through_cursor.origin;
  EXPECT_LT(norm(to_centre - through_cursor.direction * dot(to_centre, through_cursor.direction)), 1e-9);
  EXPECT_NEAR(c.camera.distance(), d, 1e-9 * d);
}

TEST(Camera, MovingWithoutAButtonDoesNothing) {
  Session session(geodesic_sphere(4));
  std::ostringstream out;
  Controls c(session, out);
  const Mat4 before = c.camera.view();
  c.on_cursor(10, 10);
  c.on_cursor(700, 500);
  EXPECT_EQ(c.camera.view().m, before.m);
}

TEST(Keys, EachLetterTogglesItsDisplay) {
  Session session(geodesic_sphere(2));
  std::ostringstream out;
  Controls c(session, out);
  EXPECT_TRUE(c.display.faces);
  EXPECT_FALSE(c.display.edges);
  c.on_key(GLFW_KEY_E, GLFW_PRESS, 0);
  EXPECT_TRUE(c.display.edges);
  c.on_key(GLFW_KEY_E, GLFW_RELEASE, 0);  // releases do nothing
  EXPECT_TRUE(c.display.edges);
  c.on_key(GLFW_KEY_E, GLFW_PRESS, GLFW_MOD_SHIFT);  // either case
  EXPECT_FALSE(c.display.edges);
  const std::pair<int, bool DisplayOptions::*> toggles[] = {
      {GLFW_KEY_F, &DisplayOptions::faces},      {GLFW_KEY_V, &DisplayOptions::vertices},
      {GLFW_KEY_I, &DisplayOptions::vertex_ids}, {GLFW_KEY_N, &DisplayOptions::normals},
      {GLFW_KEY_C, &DisplayOptions::curvature},  {GLFW_KEY_B, &DisplayOptions::bounding_box},
      {GLFW_KEY_P, &DisplayOptions::show_pick},  {GLFW_KEY_S, &DisplayOptions::smooth}};
  for (const auto& [key, member] : toggles) {
    const bool before = c.display.*member;
    c.on_key(key, GLFW_PRESS, 0);
    EXPECT_NE(c.display.*member, before) << "key " << key;
  }
  c.on_key(GLFW_KEY_F1, GLFW_PRESS, 0);
  EXPECT_TRUE(c.screenshot_requested);
  EXPECT_FALSE(c.quit_requested);
  c.on_key(GLFW_KEY_ESCAPE, GLFW_PRESS, 0);
  EXPECT_TRUE(c.quit_requested);
  Controls q(session, out);
  q.on_key(GLFW_KEY_Q, GLFW_PRESS, 0);
  EXPECT_TRUE(q.quit_requested);
  q.on_mouse_button(GLFW_MOUSE_BUTTON_RIGHT, GLFW_PRESS, 0);
  EXPECT_TRUE(q.operations_menu_requested);
}

TEST(Picking, SpacePrintsTheFaceUnderTheCursorWithItsAreaAndHitPoint) {
  Session session(unit_cube());
  const BoundingBox box = bounding_box(session.mesh());
  ASSERT_NEAR(box.max.z - box.min.z, 1.0, 1e-12);
  std::ostringstream out;
  Controls c(session, out);
  c.on_cursor(400, 400);
  c.on_key(GLFW_KEY_SPACE, GLFW_PRESS, 0);
  ASSERT_TRUE(c.pick.has_value());
  expect_near(c.pick->point, {(box.min.x + box.max.x) / 2, (box.min.y + box.max.y) / 2, box.max.z}, 1e-12);
  EXPECT_NEAR(c.pick->area, 1.0, 1e-12);
  // The front face (+z) is the one whose vertices all have z = max.
  session.mesh().for_each_face_halfedge(
      c.pick->face, [&](Index h) { EXPECT_EQ(session.mesh().position(session.mesh().to_vertex(h)).z, box.max.z); });
  EXPECT_NE(out.str().find("face " + std::to_string(c.pick->face) + ": area 1, hit point ("), std::string::npos)
      << out.str();
  // Off the mesh: nothing picked, and it says so.
  c.on_cursor(5, 5);
  c.pick_at_cursor();
  EXPECT_FALSE(c.pick.has_value());
  EXPECT_NE(out.str().find("no face under the cursor"), std::string::npos);
}

TEST(Session, RunsARegisteredOperationInTheBackgroundWithUndo) {
  Session session(unit_cube());
  const uint64_t generation = session.generation();
  const cli::Operation* translate = cli::find_operation("translate");
  ASSERT_NE(translate, nullptr);
  EXPECT_EQ(session.start(*translate, {"1", "2", "3"}), "");
  session.wait();
  const std::string line = session.poll();
  EXPECT_EQ(line.rfind("-translate: ", 0), 0u) << line;
  EXPECT_NE(line.find("-> 8 vertices, 12 edges, 6 faces"), std::string::npos) << line;
  EXPECT_GT(session.generation(), generation);
  EXPECT_EQ(bounding_box(session.mesh()).min.z, bounding_box(unit_cube()).min.z + 3);
  EXPECT_EQ(session.undo_depth(), 1u);
  EXPECT_TRUE(session.undo());
  EXPECT_EQ(bounding_box(session.mesh()).min.z, bounding_box(unit_cube()).min.z);
  EXPECT_FALSE(session.undo());
}

TEST(Session, ParametersGetTheCommandLinesChecksAndFailuresKeepTheMesh) {
  Session session(unit_cube());
  const cli::Operation& translate = *cli::find_operation("translate");
  EXPECT_EQ(session.start(translate, {"1", "x", "3"}), "error: -translate: parameter dy must be a number, got 'x'");
  EXPECT_EQ(session.start(translate, {"1"}).rfind("error: -translate: missing parameter dy", 0), 0u);
  EXPECT_FALSE(session.running());
  // A precondition failure: -cropcap needs a closed input; an open one keeps the mesh unchanged.
  Session open(testing::sphere_with_hole(8, 0.5));
  const size_t faces = open.mesh().num_faces();
  ASSERT_EQ(open.start(*cli::find_operation("cropcap"), {"0", "0", "1", "0"}), "");
  open.wait();
  EXPECT_EQ(open.poll().rfind("error: -cropcap", 0), 0u);
  EXPECT_EQ(open.mesh().num_faces(), faces);
  EXPECT_EQ(open.undo_depth(), 0u);
  // A file parameter that does not exist is an error line, not a crash.
  ASSERT_EQ(open.start(*cli::find_operation("union"), {"/nonexistent.off"}), "");
  open.wait();
  EXPECT_NE(open.poll().find("/nonexistent.off"), std::string::npos);
}

TEST(Session, SettingsAndReportsKeepTheirEffect) {
  Session session(geodesic_sphere(4));
  ASSERT_EQ(session.start(*cli::find_operation("info"), {}), "");
  session.wait();
  EXPECT_NE(session.poll(), "");
  EXPECT_NE(session.reports().find("faces"), std::string::npos);
  EXPECT_EQ(session.undo_depth(), 0u);  // a report changes nothing to undo
}

// The smallest simple word each bound accepts (0 where zero is allowed).
std::string simplest_accepted_word(cli::Param::Bound bound) {
  switch (bound) {
    case cli::Param::Bound::Positive:
    case cli::Param::Bound::PositiveAtMostHalf:
      return "0.5";
    case cli::Param::Bound::Count:
      return "2";
    case cli::Param::Bound::NonZeroDirection:
      return "1";
    default:
      return "0";
  }
}

TEST(Session, EveryRegisteredOperationCanBeStartedFromItsParameters) {
  // The panel offers the registry; each operation's parameter list must be one the session can
  // start with words of the right kinds (the panel's fields hold words).
  for (const cli::Operation& op : cli::operations()) {
    std::vector<std::string> words;
    for (const cli::Param& p : op.params)
      words.push_back(p.type == cli::ParamType::Choice ? p.choices.front()
                      : p.type == cli::ParamType::File ? testing::mesh_path("cos426/cube.off")
                                                       : simplest_accepted_word(p.bound));
    Session session(geodesic_sphere(2));
    EXPECT_EQ(session.start(op, words), "") << op.name;
    session.wait();
    session.poll();  // some refuse zeros (exit 3): that is an error line, not a crash
  }
}

TEST(Session, ALongOperationShowsItsProgressWhileItRuns) {
  // A voxel remesh fine enough to take a while reports OpenVDB's percentages through the shared
  // progress hook; the panel's bar reads them from the session.
  Session session(geodesic_sphere(40));
  ASSERT_EQ(session.start(*cli::find_operation("voxelremesh"), {"0.003"}), "");
  double seen = -1;
  bool named = false;
  while (session.poll().empty()) {
    seen = std::max(seen, session.progress_fraction());
    named = named || session.progress_label().find("voxelremesh") != std::string::npos;
    EXPECT_EQ(session.running_operation(), "voxelremesh");
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_GT(seen, 0);
  EXPECT_LE(seen, 1);
  EXPECT_TRUE(named);
  EXPECT_EQ(session.running_operation(), "");
  EXPECT_EQ(session.undo_depth(), 1u);
}

TEST(CurvatureColours, NegativeZeroAndPositiveAreDistinctAndASphereIsOneColour) {
  const CurvatureColours c = curvature_colours({-2, -1, 0, 1, 2, 1, 1, 1, 1, 1});
  EXPECT_GT(c.colours[0][2], c.colours[0][0] + 0.3f);   // negative: blue
  EXPECT_GT(c.colours[4][0], c.colours[4][2] + 0.3f);   // positive: red
  EXPECT_NEAR(c.colours[2][0], c.colours[2][2], 1e-6);  // zero: grey-white
  EXPECT_GT(c.colours[2][1], 0.9f);
  EXPECT_EQ(c.min, -2);
  EXPECT_EQ(c.max, 2);
  const CurvatureColours sphere = curvature_colours(std::vector<double>(100, 0.25));
  for (const Rgb& rgb : sphere.colours) EXPECT_EQ(rgb, sphere.colours.front());
  EXPECT_EQ(sphere.positive_range, 0.25);
  EXPECT_EQ(sphere.negative_range, 0);
  // Each sign has its own scale: a weak positive side still shows as red.
  const CurvatureColours torus = curvature_colours({-4, -4, -4, 0.5, 0.5, 0.5});
  EXPECT_EQ(torus.colours[3], diverging_colour(1));
  EXPECT_EQ(torus.colours[0], diverging_colour(-1));
}

TEST(ImageFile, WritesPngJpegAndPpmByExtension) {
  const int w = 4, h = 3;
  std::vector<uint8_t> rgb(w * h * 3);
  for (size_t k = 0; k < rgb.size(); ++k) rgb[k] = static_cast<uint8_t>(k * 7);
  const std::string dir = ::testing::TempDir();
  for (const std::string name : {"i.png", "i.PPM", "i.jpg", "i.jpeg"}) {
    write_image(dir + name, w, h, rgb);
    int rw = 0, rh = 0, channels = 0;
    unsigned char* pixels = stbi_load((dir + name).c_str(), &rw, &rh, &channels, 3);
    ASSERT_NE(pixels, nullptr) << name;
    EXPECT_EQ(rw, w);
    EXPECT_EQ(rh, h);
    if (name != "i.jpg" && name != "i.jpeg") {  // JPEG is lossy
      EXPECT_EQ(std::vector<uint8_t>(pixels, pixels + rgb.size()), rgb) << name;
    }
    stbi_image_free(pixels);
  }
  EXPECT_THROW(write_image(dir + "i.gif", w, h, rgb), UsageError);
  EXPECT_THROW(write_image("/nonexistent-folder/i.png", w, h, rgb), OutputError);
  EXPECT_EQ(first_unused_image_name(dir + "no-such-images-here"), dir + "no-such-images-here/image0.png");
}

TEST(ShadingNormals, ACubeCornerGetsItsThreeFaceNormalsAndASphereOneNormalPerVertex) {
  const Mesh cube = unit_cube();
  const ShadingNormals sharp = shading_normals(cube, kDefaultCreaseDegrees);
  ASSERT_EQ(sharp.normals.size(), 24u);  // 8 corners x 3 faces
  const std::vector<Vec3> face_n = face_normals(cube);
  for (Index f = 0; f < cube.num_faces(); ++f)
    cube.for_each_face_halfedge(f, [&](Index h) {
      const Index r = sharp.corner[h];
      EXPECT_EQ(sharp.mesh_vertex[r], cube.to_vertex(h));
      expect_near(sharp.normals[r], face_n[f], 1e-12);  // flat faces shade flat
    });
  const ShadingNormals off = shading_normals(cube, 180);
  EXPECT_EQ(off.normals.size(), cube.num_vertices());
  expect_near(off.normals[0], normalized(cube.position(0)), 1e-12);  // the corner's diagonal
  const Mesh sphere = geodesic_sphere(4);
  EXPECT_EQ(shading_normals(sphere, kDefaultCreaseDegrees).normals.size(), sphere.num_vertices());
  // Faces of several polygons each (a box whose sides are 3 x 3 quads): every corner of every
  // polygon gets its side's normal, so each side shades flat.
  const Mesh grid = box_grid(3);
  const ShadingNormals g = shading_normals(grid, kDefaultCreaseDegrees);
  const std::vector<Vec3> grid_n = face_normals(grid);
  for (Index f = 0; f < grid.num_faces(); ++f)
    grid.for_each_face_halfedge(f, [&](Index h) { expect_near(g.normals[g.corner[h]], grid_n[f], 1e-12); });
}

TEST(ShadingNormals, TheAKeyStepsThroughTheCreaseAnglesToOffAndBack) {
  Session session(unit_cube());
  std::ostringstream out;
  Controls c(session, out);
  std::vector<double> seen;
  for (int k = 0; k < 5; ++k) {
    c.on_key(GLFW_KEY_A, GLFW_PRESS, 0);
    seen.push_back(c.display.crease_degrees);
  }
  EXPECT_EQ(seen, (std::vector<double>{45, 60, 90, 180, 30}));
}

}  // namespace
}  // namespace meshpro::viewer
