#pragma once
// The ImGui parts of meshview: the operations panel, generated from the registry (every
// operation with its parameters, run, undo, save, progress), and the overlays drawn over the
// mesh (vertex ids, the curvature legend), which also appear in written images.
#include <string>
#include <vector>

#include "viewer/controls.h"
#include "viewer/renderer.h"
#include "viewer/session.h"

namespace meshpro::viewer {

class OperationsPanel {
 public:
  explicit OperationsPanel(std::string save_path);
  // Call between ImGui::NewFrame and ImGui::Render. Takes finished results from the session.
  void draw(Session& session, Controls& controls);

 private:
  void run_selected(Session& session);
  size_t selected_ = 0;
  std::vector<std::vector<std::string>> words_;  // per operation, per parameter, as typed
  std::string save_path_;
  std::vector<std::string> messages_;
};

void draw_overlays(const Session& session, const Controls& controls, const Renderer& renderer);

}  // namespace meshpro::viewer
