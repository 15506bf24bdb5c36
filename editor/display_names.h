#pragma once
// What the editor says to people about the runtime's modes, and the cycles its keys step through. The runtime
// keeps only the spellings files use (ease_name, playback_mode_name, interpolation_file_name).
#include <string>

#include "engine/runtime/animation_snapshot.h"
#include "engine/runtime/playback_range.h"
#include "engine/runtime/segment_timing.h"

namespace kf {

const char* interpolation_display_name(Interpolation mode);  // "linear", "Catmull-Rom"
const char* playback_mode_display_name(PlaybackMode mode);   // "once", "loop", "ping-pong"
// A segment's ease as the status line says it: its name, or a Bezier curve's four numbers "[x1, y1, x2, y2]".
std::string ease_text(const KeyTiming& timing);

Ease next_ease(Ease ease);  // 'e': linear -> in -> out -> in_out -> hold -> linear; a Bezier curve -> linear
PlaybackMode next_playback_mode(PlaybackMode mode);  // 'l': once -> loop -> ping-pong -> once

}  // namespace kf
