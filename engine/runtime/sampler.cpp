#include "engine/runtime/sampler.h"

namespace kf {

void Sampler::sample_step(std::int64_t k, std::span<RigTForm> out) {
  // A step away from the last one (a scrub, a random read): ask for the guessed segment's keyframes before the
  // timing tables are searched, so the two waits for memory overlap.
  if (!timing_->holds(k, segment_) && !timing_->holds(k, segment_ + 1)) {
    snapshot_->prefetch_segment(timing_->segment_hint(k));
  }
  snapshot_->sample(timing_->t_at(k, segment_), out);
}

Frame frame_at_step(const AnimationSnapshot& snapshot, const SegmentTiming& timing, std::int64_t k) {
  snapshot.prefetch_segment(timing.segment_hint(k));
  Frame out(snapshot.nodes());
  snapshot.sample(timing.t_at(k), out);
  return out;
}

}  // namespace kf
