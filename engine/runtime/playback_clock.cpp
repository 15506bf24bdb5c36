#include "engine/runtime/playback_clock.h"

#include <algorithm>

namespace kf {

void PlaybackClock::set_steps_per_segment(int s) {
  const int old = steps_per_segment_;
  steps_per_segment_ = std::max(1, s);
  // Keep t (nearly) where it was when S changes mid-play: rescale the step count, rounding down.
  step_ = step_ * steps_per_segment_ / old;
}

bool PlaybackClock::faster() {
  if (steps_per_segment_ <= 1) return false;
  set_steps_per_segment(steps_per_segment_ - 1);
  return true;
}

void PlaybackClock::slower() { set_steps_per_segment(steps_per_segment_ + 1); }

bool PlaybackClock::advance(std::int64_t last) {
  if (!playing_) return false;
  ++step_;
  if (step_ >= last) {
    step_ = last;
    playing_ = false;
    return true;
  }
  return false;
}

void PlaybackClock::seek(std::int64_t step, int last_t) {
  step_ = std::clamp<std::int64_t>(step, 0, last_step(last_t));
}

}  // namespace kf
