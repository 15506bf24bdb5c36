#include "engine/runtime/playback_range.h"

#include <algorithm>

namespace kf {

const char* playback_mode_name(PlaybackMode mode) {
  switch (mode) {
    case PlaybackMode::once: return "once";
    case PlaybackMode::loop: return "loop";
    case PlaybackMode::ping_pong: return "ping_pong";
  }
  return "once";
}

std::optional<PlaybackMode> playback_mode_from_name(std::string_view name) {
  for (PlaybackMode m : kPlaybackModes) {
    if (name == playback_mode_name(m)) return m;
  }
  return std::nullopt;
}

KeyRange effective_range(const std::optional<KeyRange>& chosen, int n) {
  const KeyRange whole{0, std::max(0, n - 1)};
  if (!chosen) return whole;
  const KeyRange r{chosen->first, std::min(chosen->last, n - 1)};
  return r.first >= 0 && r.first < r.last ? r : whole;
}

RangePlayback::RangePlayback(const SegmentTiming& timing, KeyRange range, PlaybackMode mode)
    : range_(range), mode_(mode) {
  if (timing.n() < 2) return;
  range_.first = std::clamp(range.first, 0, timing.n() - 2);
  range_.last = std::clamp(range.last, range_.first + 1, timing.n() - 1);
  begin_ = timing.keyframe_step(range_.first);
  total_ = std::max<std::int64_t>(1, timing.keyframe_step(range_.last) - begin_);
}

std::int64_t RangePlayback::timeline_step(std::int64_t k) const {
  k = std::max<std::int64_t>(k, 0);
  switch (mode_) {
    case PlaybackMode::once: return begin_ + std::min(k, total_);
    case PlaybackMode::loop: return begin_ + k % total_;
    case PlaybackMode::ping_pong: {
      const std::int64_t p = k % (2 * total_);
      return begin_ + (p <= total_ ? p : 2 * total_ - p);
    }
  }
  return begin_;
}

bool RangePlayback::backward(std::int64_t k) const {
  return mode_ == PlaybackMode::ping_pong && std::max<std::int64_t>(k, 0) % (2 * total_) > total_;
}

std::int64_t RangePlayback::playback_step_of(std::int64_t step, bool back) const {
  const std::int64_t p = std::clamp<std::int64_t>(step - begin_, 0, total_);
  if (mode_ == PlaybackMode::ping_pong && back && p > 0 && p < total_) return 2 * total_ - p;
  if (mode_ == PlaybackMode::loop && p == total_) return 0;  // the end of a loop shows its start
  return p;
}

}  // namespace kf
