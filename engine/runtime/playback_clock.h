#pragma once
// The fixed-timestep playback clock: 60 steps a second, an integer step count, t = k / S exactly.
#include <cstdint>

namespace kf {

class PlaybackClock {
 public:
  static constexpr int kStepsPerSecond = 60;
  static constexpr int kDefaultStepsPerSegment = 120;

  int steps_per_segment() const { return steps_per_segment_; }
  void set_steps_per_segment(int s);  // clamped to at least 1
  // '+': one fewer step per segment, never below 1. Returns false when already at 1.
  bool faster();
  // '-': one more step per segment.
  void slower();

  bool playing() const { return playing_; }
  std::int64_t step() const { return step_; }
  double t() const { return static_cast<double>(step_) / steps_per_segment_; }
  // The step that shows t = last_t (the end of the animation).
  std::int64_t last_step(int last_t) const { return static_cast<std::int64_t>(last_t) * steps_per_segment_; }

  void start() {
    playing_ = true;
    step_ = 0;
  }
  void stop() { playing_ = false; }
  // Advance one step while playing; returns true when this step reached `last_t` (and stopped the clock).
  bool tick(int last_t) { return advance(last_step(last_t)); }
  // The same with the end given as a step (keyframes at their own times: SegmentTiming::last_step).
  bool advance(std::int64_t last);
  // Put the playhead on a step, S unchanged (when the segments' counts change while playing).
  void set_step(std::int64_t step) { step_ = step; }
  // Jump to a step (scrubbing, tests); clamped to [0, last_step].
  void seek(std::int64_t step, int last_t);

 private:
  int steps_per_segment_ = kDefaultStepsPerSegment;
  std::int64_t step_ = 0;
  bool playing_ = false;
};

}  // namespace kf
