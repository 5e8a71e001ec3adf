#include "viewer/panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "approx/common/errors.h"
#include "cli/registry.h"

namespace meshpro::viewer {

namespace {
constexpr size_t kMaxMessages = 8;
constexpr size_t kMaxVertexLabels = 4000;  // beyond this the labels are unreadable anyway

ImU32 to_imgui(const Rgb& c) {
  return IM_COL32(static_cast<int>(255 * c[0]), static_cast<int>(255 * c[1]), static_cast<int>(255 * c[2]), 255);
}
}  // namespace

OperationsPanel::OperationsPanel(std::string save_path) : save_path_(std::move(save_path)) {
  for (const cli::Operation& op : cli::operations()) words_.emplace_back(op.params.size());
}

void OperationsPanel::run_selected(Session& session) {
  const cli::Operation& op = cli::operations()[selected_];
  const std::string error = session.start(op, words_[selected_]);
  messages_.push_back(error.empty() ? "running -" + op.name : error);
}

void OperationsPanel::draw(Session& session, Controls& controls) {
  const std::string finished = session.poll();
  if (!finished.empty()) {
    messages_.push_back(finished);
    controls.pick.reset();  // face ids of the old mesh
  }
  if (messages_.size() > kMaxMessages) messages_.erase(messages_.begin(), messages_.end() - kMaxMessages);
  const auto& ops = cli::operations();

  if (controls.operations_menu_requested) {
    ImGui::OpenPopup("operations");
    controls.operations_menu_requested = false;
  }
  if (ImGui::BeginPopup("operations")) {
    for (size_t k = 0; k < ops.size(); ++k)
      if (ImGui::MenuItem(("-" + ops[k].name).c_str(), cli::parameter_list(ops[k]).c_str())) selected_ = k;
    ImGui::Separator();
    if (ImGui::MenuItem("undo", nullptr, false, session.undo_depth() > 0 && !session.running())) session.undo();
    ImGui::EndPopup();
  }

  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("meshview");
  const Mesh& mesh = session.mesh();
  ImGui::Text("%zu vertices, %zu edges, %zu faces", mesh.num_vertices(), mesh.num_edges(), mesh.num_faces());
  if (ImGui::CollapsingHeader("display", ImGuiTreeNodeFlags_DefaultOpen)) {
    DisplayOptions& d = controls.display;
    ImGui::Checkbox("faces (F)", &d.faces);
    ImGui::SameLine(160);
    ImGui::Checkbox("smooth (S)", &d.smooth);
    float crease = static_cast<float>(d.crease_degrees);
    if (ImGui::SliderFloat("sharp edges (A)", &crease, 0, 180, crease >= 180 ? "off" : "%.0f deg"))
      d.crease_degrees = crease;
    ImGui::Checkbox("edges (E)", &d.edges);
    ImGui::SameLine(160);
    ImGui::Checkbox("vertices (V)", &d.vertices);
    ImGui::Checkbox("vertex ids (I)", &d.vertex_ids);
    ImGui::SameLine(160);
    ImGui::Checkbox("normals (N)", &d.normals);
    ImGui::Checkbox("curvature (C)", &d.curvature);
    ImGui::SameLine(160);
    ImGui::Checkbox("box (B)", &d.bounding_box);
    ImGui::Checkbox("pick (P, space)", &d.show_pick);
    ImGui::SameLine(160);
    if (ImGui::Button("reset view")) controls.reframe();
  }
  if (ImGui::CollapsingHeader("operation", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (ImGui::BeginCombo("##operation", ("-" + ops[selected_].name).c_str())) {
      for (size_t k = 0; k < ops.size(); ++k)
        if (ImGui::Selectable(("-" + ops[k].name).c_str(), k == selected_)) selected_ = k;
      ImGui::EndCombo();
    }
    if (simulated_choice_) selected_ = *std::exchange(simulated_choice_, std::nullopt);
    // Bound only now: a choice made in the combo this frame changes the operation (and so how many
    // parameter fields follow) before any field is drawn.
    const cli::Operation& op = ops[selected_];
    ImGui::TextWrapped("%s", op.help.c_str());
    std::vector<std::string>& words = words_[selected_];
    for (size_t p = 0; p < op.params.size(); ++p) {
      const cli::Param& param = op.params[p];
      ImGui::PushID(static_cast<int>(p));
      if (param.type == cli::ParamType::Choice) {
        if (words[p].empty()) words[p] = param.choices.front();
        if (ImGui::BeginCombo(param.name.c_str(), words[p].c_str())) {
          for (const std::string& choice : param.choices)
            if (ImGui::Selectable(choice.c_str(), choice == words[p])) words[p] = choice;
          ImGui::EndCombo();
        }
      } else {
        const char* hint = param.type == cli::ParamType::File  ? "path of a mesh"
                           : param.type == cli::ParamType::Int ? "integer"
                                                               : "number";
        if (ImGui::InputTextWithHint(param.name.c_str(), hint, &words[p], ImGuiInputTextFlags_EnterReturnsTrue) &&
            !session.running())
          run_selected(session);
      }
      ImGui::PopID();
    }
    ImGui::BeginDisabled(session.running());
    if (ImGui::Button("run")) run_selected(session);
    ImGui::SameLine();
    if (ImGui::Button("undo") && !session.undo()) messages_.push_back("nothing to undo");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::Text("(%zu to undo)", session.undo_depth());
    if (session.running()) {
      const double fraction = session.progress_fraction();
      const std::string label = session.progress_label();
      char overlay[160];
      std::snprintf(overlay, sizeof overlay, "-%s %.1f s %s", session.running_operation().c_str(),
                    session.running_seconds(), label.c_str());
      // Operations without a progress hook show a bar that sweeps, so a long one still looks alive.
      const float shown =
          fraction >= 0 ? static_cast<float>(fraction) : static_cast<float>(std::fmod(session.running_seconds(), 1.0));
      ImGui::ProgressBar(shown, ImVec2(-1, 0), overlay);
    }
  }
  if (ImGui::CollapsingHeader("save", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::InputTextWithHint("##save", "output mesh path", &save_path_);
    ImGui::SameLine();
    if (ImGui::Button("save")) {
      try {
        session.save(save_path_);
        messages_.push_back("wrote " + save_path_);
      } catch (const Error& e) {
        messages_.push_back(std::string("error: ") + e.what());
      }
    }
  }
  for (const std::string& m : messages_) ImGui::TextWrapped("%s", m.c_str());
  if (!session.reports().empty() && ImGui::CollapsingHeader("reports"))
    ImGui::TextUnformatted(session.reports().c_str());
  ImGui::End();
}

void draw_overlays(const Session& session, const Controls& controls, const Renderer& renderer) {
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  if (controls.display.vertex_ids)
    for (const Renderer::Label& label : renderer.visible_vertex_labels(session, controls, kMaxVertexLabels)) {
      const std::string text = std::to_string(label.vertex);
      draw->AddText(ImVec2(label.x + 3, label.y - 13), IM_COL32(255, 235, 120, 255), text.c_str());
    }
  if (controls.display.curvature) {
    // The legend: the colour bar between the saturating values of each sign, with the true extremes above it.
    const CurvatureColours& c = renderer.curvature();
    const float width = static_cast<float>(controls.width()), height = static_cast<float>(controls.height());
    const float w = std::min(200.0f, 0.5f * width), h = 14, x0 = width - w - 12, y0 = height - 36;
    constexpr int kSteps = 40;
    for (int i = 0; i < kSteps; ++i) {
      const double t = -1 + 2.0 * (i + 0.5) / kSteps;
      draw->AddRectFilled(ImVec2(x0 + w * i / kSteps, y0), ImVec2(x0 + w * (i + 1) / kSteps + 1, y0 + h),
                          to_imgui(diverging_colour(t)));
    }
    char text[160];
    std::snprintf(text, sizeof text, "%.3g", c.negative_range);
    draw->AddText(ImVec2(x0, y0 + h + 2), IM_COL32(230, 230, 230, 255), text);
    draw->AddText(ImVec2(x0 + w / 2 - 3, y0 + h + 2), IM_COL32(230, 230, 230, 255), "0");
    std::snprintf(text, sizeof text, "%.3g", c.positive_range);
    draw->AddText(ImVec2(x0 + w - ImGui::CalcTextSize(text).x, y0 + h + 2), IM_COL32(230, 230, 230, 255), text);
    std::snprintf(text, sizeof text, "Gaussian curvature: min %.3g, max %.3g", c.min, c.max);
    if (ImGui::CalcTextSize(text).x > width - 8) std::snprintf(text, sizeof text, "min %.3g, max %.3g", c.min, c.max);
    draw->AddText(ImVec2(std::max(4.0f, x0 + w - ImGui::CalcTextSize(text).x), y0 - 16), IM_COL32(230, 230, 230, 255),
                  text);
  }
}

}  // namespace meshpro::viewer
