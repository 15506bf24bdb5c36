#pragma once
// The HUD (Dear ImGui): a timeline strip with a mark per keyframe, a status line, and the help panel.
#include "editor/editor.h"
#include "engine/render/panel_fill.h"

namespace kf {

// Builds this frame's HUD; the status panel's fill is not in Dear ImGui's draw data: it is returned, for
// PanelFill to draw before it (the pixels Dear ImGui's window background would give).
PanelRect draw_hud(Editor& editor, int width, int height);

}  // namespace kf
