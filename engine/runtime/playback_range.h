#pragma once
// Playback modes and ranges (docs/manual.md, "Seeing motion"): which timeline step playback step k shows. The
// range runs from keyframe `first` to keyframe `last` (shown keyframes, first < last), T steps in all. Once shows
// the range and stops at its end; loop shows at step T + k what step k shows; ping-pong shows at step T + k what
// step T - k shows (period 2T). Step k always shows the same pose, whatever the display rate.
#include <cstdint>
#include <optional>
#include <string_view>

#include "engine/runtime/segment_timing.h"

namespace kf {

enum class PlaybackMode { once, loop, ping_pong };
inline constexpr PlaybackMode kPlaybackModes[] = {PlaybackMode::once, PlaybackMode::loop, PlaybackMode::ping_pong};
const char* playback_mode_name(PlaybackMode mode);  // "once", "loop", "ping_pong": the spelling in files
std::optional<PlaybackMode> playback_mode_from_name(std::string_view name);

// Shown keyframes first .. last (0 .. n-1), first < last.
struct KeyRange {
  int first = 0;
  int last = 0;
  bool operator==(const KeyRange&) const = default;
};
// The range that plays for n shown keyframes: `chosen` where it still fits (its end clamped to n - 1, its start
// still before it), else the whole animation 0 .. n-1.
KeyRange effective_range(const std::optional<KeyRange>& chosen, int n);

class RangePlayback {
 public:
  RangePlayback() = default;
  RangePlayback(const SegmentTiming& timing, KeyRange range, PlaybackMode mode);

  std::int64_t begin() const { return begin_; }         // the timeline step of the range's first keyframe
  std::int64_t end() const { return begin_ + total_; }  // ... and of its last
  std::int64_t total() const { return total_; }         // T
  PlaybackMode mode() const { return mode_; }
  KeyRange range() const { return range_; }
  // The timeline step (0 .. C_{n-1}) that playback step k (k >= 0, counted from the start) shows.
  std::int64_t timeline_step(std::int64_t k) const;
  // Whether playback step k moves back through the range (the second half of a ping-pong period).
  bool backward(std::int64_t k) const;
  // Once: playback ends at step T. The loops never end.
  bool ends_at(std::int64_t k) const { return mode_ == PlaybackMode::once && k >= total_; }
  // A playback step (within the first period) that shows timeline step `step`, moving back through the range
  // when `backward` and the mode has a way back: for a change of mode or timing while playing.
  std::int64_t playback_step_of(std::int64_t step, bool backward) const;

 private:
  std::int64_t begin_ = 0;
  std::int64_t total_ = 1;
  KeyRange range_;
  PlaybackMode mode_ = PlaybackMode::once;
};

}  // namespace kf
