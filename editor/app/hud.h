#pragma once
// The HUD (Dear ImGui): a timeline strip with a mark per keyframe, a status line, and the help panel.
#include "editor/editor.h"

namespace kf {

void draw_hud(Editor& editor, int width, int height);

}  // namespace kf
