#pragma once
// Sampling a timed animation step by step into memory the caller owns, as a game runtime samples: the snapshot
// (the keyframes) and the timing are read-only and shared; a Sampler is one reader's context (ozz's SamplingJob
// with its Context), which remembers the segment of the step it sampled last, so a step in playback order finds
// its segment in one compare. Every step gives the same pose whatever was sampled before, bit for bit.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/runtime/animation_snapshot.h"
#include "engine/runtime/frame.h"
#include "engine/runtime/segment_timing.h"

namespace kf {

class Sampler {
 public:
  // Both must outlive the sampler, unchanged; the snapshot must be playable and of the timing's n.
  Sampler(const AnimationSnapshot& snapshot, const SegmentTiming& timing) : snapshot_(&snapshot), timing_(&timing) {}

  std::size_t nodes() const { return snapshot_->nodes(); }
  // The pose shown at step k (clamped to [0, C_{n-1}]) into `out`: out.size() == nodes(). Allocates nothing. A
  // node that some keyframe leaves out is sampled from its own keys (AnimationSnapshot::sample_channels).
  void sample_step(std::int64_t k, std::span<RigTForm> out);
  // The pose at timeline position t (a scrub), the same way: the channels at step timing.step_of(t).
  void sample_t(double t, std::span<RigTForm> out) const;

 private:
  const AnimationSnapshot* snapshot_;
  const SegmentTiming* timing_;
  int segment_ = 0;                     // the segment of the last step sampled
  std::vector<std::uint32_t> cursors_;  // each channel's span of the last step (a list with gaps)
};

// The pose at step k into a new Frame (snapshot.frame_at(timing.t_at(k))), for tests and one-off reads. The keyframes
// of the guessed segment are asked for before the segment is resolved, so a random step waits for the timing
// tables and the keyframes together rather than one after the other.
Frame frame_at_step(const AnimationSnapshot& snapshot, const SegmentTiming& timing, std::int64_t k);

}  // namespace kf
