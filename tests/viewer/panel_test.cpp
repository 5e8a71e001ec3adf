// The operations panel driven as a person drives it, frame by frame without a display: pick each
// operation in the list in turn, type its parameters, run it, wait for it, undo it.
#include "viewer/panel.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <chrono>
#include <sstream>
#include <thread>

#include "approx/io/mesh_io.h"
#include "cli/operation_table.h"
#include "cli/registry.h"
#include "test_support.h"
#include "viewer/controls.h"
#include "viewer/session.h"

namespace meshpro::viewer {
namespace {

// An ImGui context with a built font atlas and no renderer: frames are laid out and discarded.
class HeadlessImGui {
 public:
  HeadlessImGui() {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(800, 800);
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  }
  ~HeadlessImGui() { ImGui::DestroyContext(); }
  void frame(OperationsPanel& panel, Session& session, Controls& controls) {
    ImGui::GetIO().DeltaTime = 1.0f / 60;
    ImGui::NewFrame();
    panel.draw(session, controls);
    ImGui::Render();
  }
};

TEST(Panel, EveryOperationChosenInTurnRunsWithItsParametersAndUndoes) {
  HeadlessImGui imgui;
  Session triangles(read_mesh(testing::mesh_path("cos426/ico.off")));
  Session quads(read_mesh(testing::mesh_path("cos426/cube.off")));
  std::ostringstream sink;
  Controls triangle_controls(triangles, sink), quad_controls(quads, sink);
  OperationsPanel panel("");
  const auto& ops = cli::operations();
  // Start away from the first operation, so that every choice below changes the parameter count
  // at some point (the crash this guards against: fields drawn with the previous operation's count).
  for (size_t k = ops.size(); k-- > 0;) {
    const cli::Operation& op = ops[k];
    SCOPED_TRACE("-" + op.name);
    const auto row = cli::table().find(op.name);
    ASSERT_NE(row, cli::table().end());
    const bool on_quads = row->second.input == cli::Input::Quads;
    Session& session = on_quads ? quads : triangles;
    Controls& controls = on_quads ? quad_controls : triangle_controls;
    const size_t vertices_before = session.mesh().num_vertices();
    const size_t depth_before = session.undo_depth();

    panel.simulate_choice(k);
    imgui.frame(panel, session, controls);
    ASSERT_EQ(panel.selected(), k);
    panel.typed_words(k) = row->second.args;
    imgui.frame(panel, session, controls);
    panel.run(session);
    for (int waited = 0; session.running() && waited < 60000; ++waited) {
      imgui.frame(panel, session, controls);  // the progress bar is drawn while it runs
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    session.wait();
    imgui.frame(panel, session, controls);  // the panel takes the result
    ASSERT_FALSE(panel.messages().empty());
    EXPECT_EQ(panel.messages().back().rfind("error", 0), std::string::npos) << panel.messages().back();
    if (!op.changes_mesh) {
      EXPECT_EQ(session.undo_depth(), depth_before);
      continue;
    }
    ASSERT_EQ(session.undo_depth(), depth_before + 1);
    ASSERT_TRUE(session.undo());
    imgui.frame(panel, session, controls);
    EXPECT_EQ(session.undo_depth(), depth_before);
    EXPECT_EQ(session.mesh().num_vertices(), vertices_before);
  }
}

}  // namespace
}  // namespace meshpro::viewer
