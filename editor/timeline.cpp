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

}  // namespace kf
