#include "editor/timeline.h"

#include <algorithm>
#include <cmath>

namespace kf {

float timeline_mark_x(std::size_t index, std::size_t count, float x0, float x1) {
  if (count <= 1) return 0.5f * (x0 + x1);
  return x0 + (x1 - x0) * static_cast<float>(index) / static_cast<float>(count - 1);
}

std::vector<std::size_t> timeline_marks(std::size_t count, float x0, float x1) {
  std::vector<std::size_t> marks;
  if (count == 0) return marks;
  const double span = static_cast<double>(x1 - x0), last = static_cast<double>(count - 1);
  for (std::size_t i = 0; i < count;) {
    marks.push_back(i);
    if (count == 1 || span <= 0) break;
    // The first keyframe whose mark lies in a later pixel column: estimated, then settled on the marks' own
    // positions (float arithmetic may put an estimate one keyframe off).
    const auto column_of = [&](std::size_t k) { return std::floor(timeline_mark_x(k, count, x0, x1)); };
    const float column = column_of(i);
    const double estimate = std::ceil((static_cast<double>(column) + 1.0 - static_cast<double>(x0)) / span * last);
    std::size_t j = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(0.0, estimate)), i + 1, count);
    while (j > i + 1 && column_of(j - 1) > column) --j;
    while (j < count && column_of(j) <= column) ++j;
    i = j;
  }
  return marks;
}

std::optional<std::size_t> timeline_pick(std::size_t count, float x0, float x1, float x, float radius) {
  if (count == 0) return std::nullopt;
  std::size_t nearest = 0;
  if (count > 1 && x1 > x0) {
    const double at = static_cast<double>(x - x0) / static_cast<double>(x1 - x0) * static_cast<double>(count - 1);
    nearest = static_cast<std::size_t>(std::clamp(std::round(at), 0.0, static_cast<double>(count - 1)));
  }
  if (std::abs(timeline_mark_x(nearest, count, x0, x1) - x) > radius) return std::nullopt;
  return nearest;
}

TimelineLayout::TimelineLayout(std::size_t count, float x0, float x1, const SegmentTiming& timing)
    : count_(count), x0_(x0), x1_(x1), timing_(timing), even_(count < 4 || timing.uniform()) {}

float TimelineLayout::x(std::size_t index) const {
  if (even_ || index == 0 || index + 1 >= count_) return timeline_mark_x(index, count_, x0_, x1_);
  const double at = static_cast<double>(timing_.keyframe_step(static_cast<int>(index) - 1)) /
                    static_cast<double>(timing_.last_step());
  return range_begin() + (range_end() - range_begin()) * static_cast<float>(at);
}

std::vector<std::size_t> TimelineLayout::marks() const {
  if (even_) return timeline_marks(count_, x0_, x1_);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < count_; ++i) {
    if (out.empty() || std::floor(x(i)) > std::floor(x(out.back()))) out.push_back(i);
  }
  return out;
}

std::optional<std::size_t> TimelineLayout::pick(float at, float radius) const {
  if (even_) return timeline_pick(count_, x0_, x1_, at, radius);
  // The marks stand in order: the nearest is beside the first one at or past `at`.
  std::size_t lo = 0, hi = count_;
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (x(mid) < at) lo = mid + 1;
    else hi = mid;
  }
  std::optional<std::size_t> best;
  for (std::size_t i : {lo == 0 ? lo : lo - 1, lo}) {
    if (i >= count_ || std::abs(x(i) - at) > radius) continue;
    if (!best || std::abs(x(i) - at) < std::abs(x(*best) - at)) best = i;
  }
  return best;
}

std::int64_t TimelineLayout::step_at(float at) const {
  if (!has_range() || range_end() <= range_begin()) return 0;
  const double f = static_cast<double>(at - range_begin()) / static_cast<double>(range_end() - range_begin());
  return std::clamp<std::int64_t>(std::llround(f * static_cast<double>(timing_.last_step())), 0, timing_.last_step());
}

float TimelineLayout::x_of_step(std::int64_t step) const {
  if (!has_range() || timing_.last_step() == 0) return range_begin();
  const double f = static_cast<double>(step) / static_cast<double>(timing_.last_step());
  return range_begin() + (range_end() - range_begin()) * static_cast<float>(f);
}

}  // namespace kf
