#pragma once
// The ImGui parts of meshview: the operations panel, generated from the registry (every
// operation with its parameters, run, undo, save, progress), and the overlays drawn over the
// mesh (vertex ids, the curvature legend), which also appear in written images.
#include <optional>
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
  // For tests: the next draw acts as if operation k were picked in the operation list, at the
  // point in the frame where a click on it takes effect.
  void simulate_choice(size_t k) { simulated_choice_ = k; }
  // For tests: the parameter fields of operation k, as typed, and the run button's action.
  std::vector<std::string>& typed_words(size_t k) { return words_.at(k); }
  size_t selected() const { return selected_; }
  void run(Session& session) { run_selected(session); }
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  void run_selected(Session& session);
  size_t selected_ = 0;
  std::optional<size_t> simulated_choice_;
  std::vector<std::vector<std::string>> words_;  // per operation, per parameter, as typed
  std::string save_path_;
  std::vector<std::string> messages_;
};

void draw_overlays(const Session& session, const Controls& controls, const Renderer& renderer);

}  // namespace meshpro::viewer
