#include "editor/app/hud.h"

#include "editor/timeline.h"

#include <imgui.h>

#include <cmath>
#include <string>

namespace kf {

namespace {

constexpr float kStripHeight = 22.0f;
constexpr float kMargin = 12.0f;
constexpr float kMarkPickRadius = 6.0f;

float mark_x(std::size_t index, std::size_t count, float x0, float x1) { return timeline_mark_x(index, count, x0, x1); }

void draw_timeline(Editor& editor, float width) {
  const std::size_t count = editor.keyframes().size();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float x0 = origin.x + kMargin, x1 = origin.x + width - kMargin;
  const float y = origin.y + kStripHeight * 0.5f;
  ImGui::InvisibleButton("timeline", ImVec2(width, kStripHeight));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddLine(ImVec2(x0, y), ImVec2(x1, y), IM_COL32(200, 200, 200, 255), 2.0f);
  if (count >= 4) {  // the shown range: keyframe 0 (list index 1) to keyframe n - 1 (list index count - 2)
    draw->AddLine(ImVec2(mark_x(1, count, x0, x1), y), ImVec2(mark_x(count - 2, count, x0, x1), y),
                  IM_COL32(255, 255, 255, 255), 4.0f);
  }
  // At most one mark a pixel column (10,000 keyframes draw a few hundred), the current one on top.
  for (const std::size_t i : timeline_marks(count, x0, x1)) {
    const float x = mark_x(i, count, x0, x1);
    draw->AddRectFilled(ImVec2(x - 3, y - 8), ImVec2(x + 3, y + 8), IM_COL32(60, 60, 60, 255));
  }
  if (const auto current = editor.keyframes().current_index(); current && !editor.playing()) {
    const float x = mark_x(*current, count, x0, x1);
    draw->AddRectFilled(ImVec2(x - 3, y - 8), ImVec2(x + 3, y + 8), IM_COL32(255, 210, 0, 255));
  }
  if (editor.playing() && count >= 4) {  // the playhead
    const double t = editor.clock().t();
    const float a = mark_x(1, count, x0, x1), b = mark_x(count - 2, count, x0, x1);
    const float x = a + (b - a) * static_cast<float>(t / static_cast<double>(count - 3));
    draw->AddLine(ImVec2(x, y - 10), ImVec2(x, y + 10), IM_COL32(255, 60, 60, 255), 3.0f);
  }
  if (count == 0) return;
  const float mouse_x = ImGui::GetIO().MousePos.x;
  if (ImGui::IsItemClicked()) {
    if (const auto i = timeline_pick(count, x0, x1, mouse_x, kMarkPickRadius)) editor.select_keyframe(*i);
  } else if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left) && count >= 4) {
    const float a = mark_x(1, count, x0, x1), b = mark_x(count - 2, count, x0, x1);
    editor.scrub(static_cast<double>((mouse_x - a) / (b - a)) * static_cast<double>(count - 3));
  }
}

// The status line's fields (" | " between them) wrapped between fields, never inside one ("t = 1." / "267").
void draw_status(const std::string& status, float width) {
  float line = 0;
  std::size_t start = 0;
  for (bool first = true;; first = false) {
    std::size_t end = status.find(" | ", start);
    if (end == std::string::npos) end = status.size();
    const std::string field = status.substr(start, end - start);
    const std::string joined = " | " + field;
    const float joined_width = ImGui::CalcTextSize(joined.c_str()).x;
    if (!first && line + joined_width <= width) {
      ImGui::SameLine(0, 0);
      ImGui::TextUnformatted(joined.c_str());
      line += joined_width;
    } else {
      ImGui::TextUnformatted(field.c_str());
      line = ImGui::CalcTextSize(field.c_str()).x;
    }
    if (end == status.size()) return;
    start = end + 3;
  }
}

}  // namespace

void draw_hud(Editor& editor, int width, int height) {
  const float w = static_cast<float>(width);
  const float panel_height = kStripHeight + 2 * ImGui::GetTextLineHeightWithSpacing() + 8;
  ImGui::SetNextWindowPos(ImVec2(0, static_cast<float>(height) - panel_height));
  ImGui::SetNextWindowSize(ImVec2(w, panel_height));
  ImGui::SetNextWindowBgAlpha(0.55f);
  ImGui::Begin("hud", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing);
  draw_status(editor.status_line(), ImGui::GetContentRegionAvail().x);
  draw_timeline(editor, ImGui::GetContentRegionAvail().x);
  ImGui::End();

  if (editor.help_visible()) {
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(std::min(w - 16, 420.0f), 0));
    ImGui::SetNextWindowBgAlpha(0.75f);
    ImGui::Begin("Help (h closes)", nullptr, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove);
    ImGui::TextWrapped("%s", Editor::help_text().c_str());
    ImGui::End();
  }
}

}  // namespace kf
