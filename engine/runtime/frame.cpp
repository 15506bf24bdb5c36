#include "engine/runtime/frame.h"

#include <algorithm>

namespace kf {

Frame lerp(const Frame& a, const Frame& b, double alpha) {
  Frame out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = lerp(a[i], b[i], alpha);
  return out;
}

bool holds_every_node(const Frame& keyframe) { return std::all_of(keyframe.begin(), keyframe.end(), is_key); }

std::size_t key_count(const Frame& keyframe) {
  return static_cast<std::size_t>(std::count_if(keyframe.begin(), keyframe.end(), is_key));
}

}  // namespace kf
