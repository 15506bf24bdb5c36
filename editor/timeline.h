#pragma once
// The HUD timeline's layout, apart from drawing so it can be tested: where each keyframe's mark stands on the
// strip, which marks are drawn (at most one a pixel column, however long the animation), and which keyframe a
// click selects.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/runtime/segment_timing.h"

namespace kf {

// x of keyframe `index` (0-based in the list) on a strip from x0 to x1.
float timeline_mark_x(std::size_t index, std::size_t count, float x0, float x1);
// The keyframes whose marks are drawn, in order: all of them while they fit, else the first in each pixel column.
std::vector<std::size_t> timeline_marks(std::size_t count, float x0, float x1);
// The keyframe a click at x selects: the one whose mark is nearest, if it is within `radius`.
std::optional<std::size_t> timeline_pick(std::size_t count, float x0, float x1, float x, float radius);

// The strip with the keyframes at their times: the neighbours (-1 and n) and the shown range's ends stand where
// the even layout puts them, and keyframe j between at C_j / C_{n-1} of the range. Without own timing it is the
// even layout exactly.
class TimelineLayout {
 public:
  TimelineLayout(std::size_t count, float x0, float x1, const SegmentTiming& timing);
  float x(std::size_t index) const;
  bool has_range() const { return count_ >= 4; }
  float range_begin() const { return timeline_mark_x(1, count_, x0_, x1_); }
  float range_end() const { return timeline_mark_x(count_ - 2, count_, x0_, x1_); }
  std::vector<std::size_t> marks() const;  // at most one a pixel column
  std::optional<std::size_t> pick(float x, float radius) const;
  // The playback step at x within the range (rounded, clamped), and the x of a step.
  std::int64_t step_at(float x) const;
  float x_of_step(std::int64_t step) const;

 private:
  std::size_t count_;
  float x0_, x1_;
  const SegmentTiming& timing_;
  bool even_;
};

}  // namespace kf
