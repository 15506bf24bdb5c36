#pragma once
// The curve panel ('g', docs/manual.md "Curves"): the current segment's ease drawn in the window's top-right
// corner, and the map between its plot and window pixels (origin top left). The HUD draws with it and the editor
// grabs handles with it, so a drag lands where the handle is drawn.
#include <glm/vec2.hpp>

#include <optional>

#include "engine/runtime/segment_timing.h"

namespace kf {

class CurvePanelLayout {
 public:
  static constexpr double kWidth = 160, kHeight = 240;  // the plot area
  static constexpr double kMargin = 10;                 // from the window's right edge and top
  static constexpr double kEaseMin = -1, kEaseMax = 2;  // e, bottom to top (a runs 0 .. 1, left to right)
  static constexpr double kGrabRadius = 8;              // a press this near a handle grabs it

  explicit CurvePanelLayout(int window_width) : left_(window_width - kMargin - kWidth), top_(kMargin) {}

  double left() const { return left_; }
  double top() const { return top_; }
  glm::dvec2 to_pixel(double a, double e) const {
    return {left_ + a * kWidth, top_ + (kEaseMax - e) / (kEaseMax - kEaseMin) * kHeight};
  }
  // (a, e) at a pixel, not clamped.
  glm::dvec2 from_pixel(double x, double y) const {
    return {(x - left_) / kWidth, kEaseMax - (y - top_) / kHeight * (kEaseMax - kEaseMin)};
  }
  bool contains(double x, double y) const {
    return x >= left_ && x <= left_ + kWidth && y >= top_ && y <= top_ + kHeight;
  }

 private:
  double left_, top_;
};

// The handles a segment's ease shows: its curve's, or a named ease's control points (bezier_of); hold has none.
inline std::optional<BezierEase> ease_handles(const KeyTiming& timing) {
  if (timing.ease == Ease::hold) return std::nullopt;
  return timing.ease == Ease::bezier ? timing.curve : bezier_of(timing.ease);
}

}  // namespace kf
