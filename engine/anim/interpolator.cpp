#include "engine/anim/interpolator.h"

#include <cmath>
#include <stdexcept>

namespace kf {

AnimationSnapshot::AnimationSnapshot(std::vector<Frame> keyframes, Interpolation mode)
    : keys_(std::move(keyframes)), mode_(mode) {}

Frame AnimationSnapshot::frame_at(double t) const {
  if (!playable()) throw std::logic_error("frame_at: fewer than 4 keyframes");
  if (!(t > 0.0)) t = 0.0;
  if (t > last_t()) t = last_t();
  const double base = std::floor(t);
  const int i = static_cast<int>(base);
  const double alpha = t - base;
  if (i == n() - 1) return keyframe(i);  // t = n - 1 exactly: the last shown keyframe
  return lerp(keyframe(i), keyframe(i + 1), alpha);
}

}  // namespace kf
