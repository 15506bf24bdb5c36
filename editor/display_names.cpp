#include "editor/display_names.h"

#include <cstdio>
#include <iterator>

namespace kf {

const char* interpolation_display_name(Interpolation mode) {
  return mode == Interpolation::catmull_rom ? "Catmull-Rom" : "linear";
}

const char* playback_mode_display_name(PlaybackMode mode) {
  return mode == PlaybackMode::ping_pong ? "ping-pong" : playback_mode_name(mode);
}

std::string ease_text(const KeyTiming& timing) {
  if (timing.ease != Ease::bezier) return ease_name(timing.ease);
  const auto number = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return std::string(buf);
  };
  const BezierEase& c = timing.curve;
  std::string text = "[";  // appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "[" + ...
  for (const double v : {c.x1, c.y1, c.x2, c.y2}) {
    if (text.size() > 1) text += ", ";
    text += number(v);
  }
  return text + "]";
}

Ease next_ease(Ease ease) {
  if (ease == Ease::bezier) return Ease::linear;
  const auto i = static_cast<std::size_t>(ease);
  return kEases[(i + 1) % std::size(kEases)];
}

PlaybackMode next_playback_mode(PlaybackMode mode) {
  const auto i = static_cast<std::size_t>(mode);
  return kPlaybackModes[(i + 1) % std::size(kPlaybackModes)];
}

}  // namespace kf
