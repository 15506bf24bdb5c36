#pragma once
// The HUD timeline's layout, apart from drawing so it can be tested: where each keyframe's mark stands on the
// strip, which marks are drawn (at most one a pixel column, however long the animation), and which keyframe a
// click selects.
#include <cstddef>
#include <optional>
#include <vector>

namespace kf {

// x of keyframe `index` (0-based in the list) on a strip from x0 to x1.
float timeline_mark_x(std::size_t index, std::size_t count, float x0, float x1);
// The keyframes whose marks are drawn, in order: all of them while they fit, else the first in each pixel column.
std::vector<std::size_t> timeline_marks(std::size_t count, float x0, float x1);
// The keyframe a click at x selects: the one whose mark is nearest, if it is within `radius`.
std::optional<std::size_t> timeline_pick(std::size_t count, float x0, float x1, float x, float radius);

}  // namespace kf
