#include "editor/app/hud.h"

#include "editor/curve_panel.h"
#include "editor/dope_sheet.h"
#include "editor/timeline.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace kf {

namespace {

constexpr float kStripHeight = 22.0f;
constexpr float kMargin = 12.0f;
constexpr float kMarkPickRadius = 6.0f;
// The range brackets and the playhead reach this far above and below the strip's line: 2 px inside the strip.
constexpr float kBracketHalf = kStripHeight * 0.5f - 2.0f;

// The mark a press on the strip began on, while that drag lasts: dragging it moves the keyframe in time.
std::optional<std::size_t> dragged_mark;

void draw_timeline(Editor& editor, float width) {
  const std::size_t count = editor.keyframes().size();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float x0 = origin.x + kMargin, x1 = origin.x + width - kMargin;
  const float y = origin.y + kStripHeight * 0.5f;
  // The editor's, kept until an edit: a drag below retimes it, and nothing reads `timing` or `layout` after that.
  const SegmentTiming& timing = editor.timing();
  const TimelineLayout layout(count, x0, x1, timing);
  ImGui::InvisibleButton("timeline", ImVec2(width, kStripHeight));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddLine(ImVec2(x0, y), ImVec2(x1, y), IM_COL32(200, 200, 200, 255), 2.0f);
  if (layout.has_range()) {
    // The shown keyframes 0 .. n-1 (list indices 1 .. count - 2) lighter; the playback range ('[' and ']') white,
    // with a bracket at each end.
    draw->AddLine(ImVec2(layout.range_begin(), y), ImVec2(layout.range_end(), y), IM_COL32(150, 150, 150, 255), 4.0f);
    const KeyRange r = editor.playing_range();
    const float a = layout.x(static_cast<std::size_t>(r.first) + 1), b = layout.x(static_cast<std::size_t>(r.last) + 1);
    const ImU32 white = IM_COL32(255, 255, 255, 255);
    draw->AddLine(ImVec2(a, y), ImVec2(b, y), white, 4.0f);
    const float top = y - kBracketHalf, bottom = y + kBracketHalf;
    draw->AddLine(ImVec2(a - 1, top), ImVec2(a - 1, bottom), white, 2.0f);
    draw->AddLine(ImVec2(a - 1, top), ImVec2(a + 4, top), white, 2.0f);
    draw->AddLine(ImVec2(a - 1, bottom), ImVec2(a + 4, bottom), white, 2.0f);
    draw->AddLine(ImVec2(b + 1, top), ImVec2(b + 1, bottom), white, 2.0f);
    draw->AddLine(ImVec2(b + 1, top), ImVec2(b - 4, top), white, 2.0f);
    draw->AddLine(ImVec2(b + 1, bottom), ImVec2(b - 4, bottom), white, 2.0f);
  }
  // At most one mark a pixel column (10,000 keyframes draw a few hundred), the current one on top; each keyframe
  // at its time.
  for (const std::size_t i : layout.marks()) {
    const float x = layout.x(i);
    draw->AddRectFilled(ImVec2(x - 3, y - 8), ImVec2(x + 3, y + 8), IM_COL32(60, 60, 60, 255));
  }
  if (const auto current = editor.keyframes().current_index(); current && !editor.playing()) {
    const float x = layout.x(*current);
    draw->AddRectFilled(ImVec2(x - 3, y - 8), ImVec2(x + 3, y + 8), IM_COL32(255, 210, 0, 255));
  }
  if (layout.has_range() && (editor.playing() || editor.playhead_stepped())) {
    // The playhead: at the step being played, or where ',' and '.' left it.
    const float x = layout.x_of_step(editor.playing() ? editor.playback_step() : editor.playhead());
    const ImU32 colour = editor.playing() ? IM_COL32(255, 60, 60, 255) : IM_COL32(255, 60, 60, 140);
    draw->AddLine(ImVec2(x, y - kBracketHalf), ImVec2(x, y + kBracketHalf), colour, editor.playing() ? 3.0f : 2.0f);
  }
  if (count == 0) return;
  const float mouse_x = ImGui::GetIO().MousePos.x;
  if (ImGui::IsItemClicked()) {
    dragged_mark = layout.pick(mouse_x, kMarkPickRadius);
    if (dragged_mark) editor.select_keyframe(*dragged_mark);
  } else if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left) && layout.has_range()) {
    if (dragged_mark) {
      editor.drag_keyframe_to_step(*dragged_mark, layout.step_at(mouse_x));  // whole steps; refused at the ends
    } else if (timing.uniform()) {
      const float a = layout.range_begin(), b = layout.range_end();
      editor.scrub(static_cast<double>((mouse_x - a) / (b - a)) * static_cast<double>(count - 3));
    } else {
      editor.scrub(timing.t_at(layout.step_at(mouse_x)));
    }
  }
  if (ImGui::IsItemDeactivated()) {
    dragged_mark.reset();
    editor.end_keyframe_drag();
  }
}

// The status line's fields (" | " between them) wrapped between fields, never inside one ("t = 1." / "267"): the
// lines as drawn.
std::vector<std::string> wrap_status(const std::string& status, float width) {
  std::vector<std::string> lines;
  float line = 0;
  std::size_t start = 0;
  for (;;) {
    std::size_t end = status.find(" | ", start);
    if (end == std::string::npos) end = status.size();
    const std::string field = status.substr(start, end - start);
    const std::string joined = " | " + field;
    const float joined_width = ImGui::CalcTextSize(joined.c_str()).x;
    if (!lines.empty() && line + joined_width <= width) {
      lines.back() += joined;
      line += joined_width;
    } else {
      lines.push_back(field);
      line = ImGui::CalcTextSize(field.c_str()).x;
    }
    if (end == status.size()) return lines;
    start = end + 3;
  }
}

// The help panel: the key table as key and action in two columns under a heading for each group, two groups side
// by side (view and posing, keyframes and playback, timing and files), then the mouse. Keys that share their words
// get a line each. Column widths come from the text, so the panel has its size in the frame it first appears in.
void draw_help_table() {
  struct Line {
    std::string key, words;
    bool heading = false;
  };
  // Each group's lines, its heading first.
  std::vector<std::vector<Line>> groups;
  for (const KeyGroup group : kKeyGroups) {
    std::vector<Line> lines{{key_group_name(group), "", true}};
    for (const HelpEntry& e : Editor::help_entries()) {
      if (e.group != group) continue;
      for (std::size_t a = 0;;) {
        const std::size_t b = e.keys.find(" / ", a);
        lines.push_back({e.keys.substr(a, b == std::string::npos ? std::string::npos : b - a), e.words});
        if (b == std::string::npos) break;
        a = b + 3;
      }
    }
    groups.push_back(std::move(lines));
  }
  float width[4] = {0, 0, 0, 0};  // key, action, key, action
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const std::size_t side = (g % 2) * 2;
    for (const Line& l : groups[g]) {
      width[side] = std::max(width[side], ImGui::CalcTextSize(l.key.c_str()).x);
      width[side + 1] = std::max(width[side + 1], ImGui::CalcTextSize(l.words.c_str()).x);
    }
  }
  const ImU32 heading = IM_COL32(255, 210, 0, 255);
  ImGui::PushStyleVar(ImGuiStyleVar_CellPadding, ImVec2(4, 0));
  if (ImGui::BeginTable("help", 4, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_NoSavedSettings)) {
    for (int c = 0; c < 4; ++c) {
      // A gap between the two groups' columns.
      ImGui::TableSetupColumn(nullptr, ImGuiTableColumnFlags_WidthFixed, width[c] + (c == 1 ? 16.0f : 0.0f));
    }
    const auto cell = [&](const Line* l, int column) {
      ImGui::TableSetColumnIndex(column);
      if (!l) return;
      if (l->heading) ImGui::PushStyleColor(ImGuiCol_Text, heading);
      ImGui::TextUnformatted(l->key.c_str());
      if (l->heading) ImGui::PopStyleColor();
      ImGui::TableSetColumnIndex(column + 1);
      ImGui::TextUnformatted(l->words.c_str());
    };
    for (std::size_t g = 0; g + 1 < groups.size(); g += 2) {
      const std::size_t rows = std::max(groups[g].size(), groups[g + 1].size());
      for (std::size_t r = 0; r < rows; ++r) {
        ImGui::TableNextRow();
        cell(r < groups[g].size() ? &groups[g][r] : nullptr, 0);
        cell(r < groups[g + 1].size() ? &groups[g + 1][r] : nullptr, 2);
      }
    }
    ImGui::EndTable();
  }
  ImGui::PopStyleVar();
  ImGui::PushStyleColor(ImGuiCol_Text, heading);
  ImGui::TextUnformatted("mouse");
  ImGui::PopStyleColor();
  ImGui::TextUnformatted(Editor::kMouseHelp);
}

// The curve panel ('g'): the current segment's ease in its plot (CurvePanelLayout's pixels), drawn over everything
// and taking no input (the editor grabs the handles): a dark plot, grey lines at e = 0 and e = 1, the curve in
// yellow, each handle a white line from its end of the curve to a white dot; hold a step and no handles.
void draw_curve_panel(const Editor& editor, int width) {
  const CurvePanelLayout layout(width);
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const auto at = [&](double a, double e) {
    const glm::dvec2 p = layout.to_pixel(a, e);
    return ImVec2(static_cast<float>(p.x), static_cast<float>(p.y));
  };
  const ImVec2 top_left(static_cast<float>(layout.left()), static_cast<float>(layout.top()));
  const ImVec2 bottom_right(static_cast<float>(layout.left() + CurvePanelLayout::kWidth),
                            static_cast<float>(layout.top() + CurvePanelLayout::kHeight));
  draw->AddRectFilled(top_left, bottom_right, IM_COL32(20, 20, 20, 190));
  draw->AddRect(top_left, bottom_right, IM_COL32(200, 200, 200, 255));
  for (const double e : {0.0, 1.0}) draw->AddLine(at(0, e), at(1, e), IM_COL32(110, 110, 110, 255), 1.0f);
  const auto segment = editor.curve_segment();
  if (!segment) {
    draw->AddText(ImVec2(top_left.x + 6, top_left.y + 6), IM_COL32(255, 255, 255, 255), "no segment here");
    return;
  }
  const KeyTiming& own = segment->timing;
  const ImU32 yellow = IM_COL32(255, 210, 0, 255), white = IM_COL32(255, 255, 255, 255);
  if (own.ease == Ease::hold) {
    const ImVec2 step[] = {at(0, 0), at(1, 0), at(1, 1)};
    draw->AddPolyline(step, 3, yellow, ImDrawFlags_None, 2.0f);
  } else {
    // The curve as playback has it: a named ease by its formula, a Bezier ease by its points (x(t), y(t)).
    constexpr int kPoints = 64;
    ImVec2 points[kPoints + 1];
    for (int i = 0; i <= kPoints; ++i) {
      const double u = static_cast<double>(i) / kPoints;
      if (own.ease == Ease::bezier) {
        const double t = bezier_solve_x(own.curve, u);
        points[i] = at(bezier_x(own.curve, t), bezier_value(own.curve, u));
      } else {
        points[i] = at(u, ease_value(own.ease, u));
      }
    }
    draw->AddPolyline(points, kPoints + 1, yellow, ImDrawFlags_None, 2.0f);
  }
  if (const auto h = ease_handles(own)) {
    draw->AddLine(at(0, 0), at(h->x1, h->y1), white, 1.0f);
    draw->AddLine(at(1, 1), at(h->x2, h->y2), white, 1.0f);
    draw->AddCircleFilled(at(h->x1, h->y1), 4.0f, white);
    draw->AddCircleFilled(at(h->x2, h->y2), 4.0f, white);
  }
  // The ease's name, or the curve's four numbers to two places (as many as the plot is wide for).
  char label[64];
  if (own.ease == Ease::bezier) {
    std::snprintf(label, sizeof label, "%.2f %.2f %.2f %.2f", own.curve.x1, own.curve.y1, own.curve.x2, own.curve.y2);
  } else {
    std::snprintf(label, sizeof label, "%s", ease_name(own.ease));
  }
  draw->AddText(ImVec2(top_left.x + 4, bottom_right.y - ImGui::GetTextLineHeight() - 2), white, label);
}

// The dope sheet ('r'): a row per node (DopeSheetLayout's pixels) with its name cut before x = 110 and a diamond
// per key on the time axis, yellow in the current keyframe, white elsewhere; the picked node's row highlighted; a
// key being dragged drawn at the step it is shown at, in orange. It takes no input (the editor grabs keys).
void draw_dope_sheet(const Editor& editor) {
  const DopeSheetLayout layout = editor.dope_sheet_layout();
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const Scene& scene = editor.scene();
  const std::size_t first = layout.scroll(), end = first + layout.visible_rows();
  if (end == first) return;
  const float right = static_cast<float>(layout.x1() + DopeSheetLayout::kAxisRightMargin);
  const auto top_of = [&](std::size_t row) { return static_cast<float>(layout.row_top(row)); };
  const float row_h = static_cast<float>(DopeSheetLayout::kRowHeight);
  draw->AddRectFilled(ImVec2(0, top_of(first)), ImVec2(right, top_of(end - 1) + row_h), IM_COL32(20, 20, 20, 170));
  const SgRbtNode* picked = editor.picked();
  const KeyframeList& keys = editor.keyframes();
  const bool timed = keys.size() >= 4;
  const SegmentTiming* timing = timed ? &editor.timing() : nullptr;
  const auto current = keys.current_index();
  const auto dragged = editor.dragged_key();
  const auto diamond = [&](double x, double y, ImU32 colour) {
    const auto fx = static_cast<float>(x), fy = static_cast<float>(y);
    const auto d = static_cast<float>(DopeSheetLayout::kDiamond);
    draw->AddQuadFilled(ImVec2(fx, fy - d), ImVec2(fx + d, fy), ImVec2(fx, fy + d), ImVec2(fx - d, fy), colour);
  };
  // A run of keys closer than half a pixel: their diamonds' union, a diamond stretched from the first to the last.
  const auto run = [&](const DiamondRun& r, double y, ImU32 colour) {
    if (r.first == r.last) return diamond(r.first, y, colour);
    const auto a = static_cast<float>(r.first), b = static_cast<float>(r.last), fy = static_cast<float>(y);
    const auto d = static_cast<float>(DopeSheetLayout::kDiamond);
    const ImVec2 points[] = {ImVec2(a - d, fy), ImVec2(a, fy - d), ImVec2(b, fy - d),
                             ImVec2(b + d, fy), ImVec2(b, fy + d), ImVec2(a, fy + d)};
    draw->AddConvexPolyFilled(points, 6, colour);
  };
  std::vector<DiamondRun> runs;
  for (std::size_t row = first; row < end; ++row) {
    const float top = top_of(row);
    if (scene.rbt_nodes[row].get() == picked) {
      draw->AddRectFilled(ImVec2(0, top), ImVec2(right, top + row_h), IM_COL32(70, 90, 140, 220));
    }
    // The name, cut to fit before the axis (font lines may be taller than a row: clipped to it).
    draw->PushClipRect(ImVec2(static_cast<float>(DopeSheetLayout::kNameLeft), top),
                       ImVec2(static_cast<float>(DopeSheetLayout::kNameRight), top + row_h), true);
    draw->AddText(ImVec2(static_cast<float>(DopeSheetLayout::kNameLeft), top - 1), IM_COL32(230, 230, 230, 255),
                  scene.rbt_nodes[row]->name().c_str());
    draw->PopClipRect();
    if (!timed) continue;
    const double middle = layout.row_middle(row);
    DiamondRuns row_runs(runs);
    for (int j = 0; j < timing->n(); ++j) {
      const auto index = static_cast<std::size_t>(j + 1);
      if (!is_key(keys.at(index)[row])) continue;
      if (dragged && dragged->node == row && dragged->index == index) {  // drawn where it is dragged
        row_runs.end_run();
        continue;
      }
      row_runs.add(layout.x_of_step(timing->keyframe_step(j)), current && *current == index);
    }
    for (const DiamondRun& r : runs)
      run(r, middle, r.current ? IM_COL32(255, 210, 0, 255) : IM_COL32(255, 255, 255, 255));
    if (dragged && dragged->node == row) diamond(layout.x_of_step(dragged->step), middle, IM_COL32(255, 140, 0, 255));
  }
}

}  // namespace

PanelRect draw_hud(Editor& editor, int width, int height) {
  const float w = static_cast<float>(width);
  // As tall as the status line needs (it wraps between fields), with the timeline under it.
  const std::vector<std::string> status = wrap_status(editor.status_line(), w - 2 * ImGui::GetStyle().WindowPadding.x);

  // The status lines, the strip under them and the window's padding above and below: the whole strip inside.
  const ImGuiStyle& style = ImGui::GetStyle();
  const float panel_height = static_cast<float>(status.size()) * ImGui::GetTextLineHeightWithSpacing() + kStripHeight +
                             2 * style.WindowPadding.y;
  const ImVec2 panel_pos(0, static_cast<float>(height) - panel_height);
  const ImVec2 panel_end(panel_pos.x + w, panel_pos.y + panel_height);  // Dear ImGui's Pos + Size
  ImGui::SetNextWindowPos(panel_pos);
  ImGui::SetNextWindowSize(ImVec2(w, panel_height));
  // Its background is the fill PanelFill draws: the window background's colour at alpha 0.55, as Dear ImGui 1.86
  // makes it for SetNextWindowBgAlpha (its RenderWindowDecorations), over the window's rectangle.
  const ImU32 bg = (ImGui::GetColorU32(ImGuiCol_WindowBg) & ~IM_COL32_A_MASK) |
                   (static_cast<ImU32>(static_cast<int>(0.55f * 255.0f + 0.5f)) << IM_COL32_A_SHIFT);
  PanelRect fill;
  fill.x0 = panel_pos.x, fill.y0 = panel_pos.y, fill.x1 = panel_end.x, fill.y1 = panel_end.y;
  for (int i = 0; i < 4; ++i) fill.rgba[i] = static_cast<std::uint8_t>((bg >> (8 * i)) & 0xFF);
  ImGui::Begin("hud", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoBackground);
  // NoBackground also leaves out the window's border: drawn here as Dear ImGui 1.86 draws it (its
  // RenderWindowOuterBorders), first in the window's list and unclipped by the window's padding.
  if (style.WindowBorderSize > 0.0f) {
    ImGui::PushClipRect(panel_pos, panel_end, false);
    ImGui::GetWindowDrawList()->AddRect(panel_pos, panel_end, ImGui::GetColorU32(ImGuiCol_Border), style.WindowRounding,
                                        0, style.WindowBorderSize);
    ImGui::PopClipRect();
  }
  for (const std::string& line : status) ImGui::TextUnformatted(line.c_str());
  draw_timeline(editor, ImGui::GetContentRegionAvail().x);
  ImGui::End();

  editor.set_hud_panel_top(static_cast<int>(static_cast<float>(height) - panel_height));
  if (editor.curve_panel_visible()) draw_curve_panel(editor, width);
  if (editor.dope_sheet_visible()) draw_dope_sheet(editor);

  if (editor.help_visible()) {
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.75f);
    // As tall as the table, at most the space above the status panel (it scrolls beyond that).
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(w - 16, static_cast<float>(height) - panel_height - 16));
    // No title bar: its line is the panel's first, so every key fits above the status panel at 512 x 512.
    ImGui::Begin("help", nullptr,
                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_AlwaysAutoResize |
                     ImGuiWindowFlags_NoTitleBar);
    ImGui::TextUnformatted("Keys (h closes this panel)");
    draw_help_table();
    ImGui::End();
  }
  return fill;
}

}  // namespace kf
