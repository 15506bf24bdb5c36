#include "engine/runtime/sampler.h"

namespace kf {

void Sampler::sample_step(std::int64_t k, std::span<RigTForm> out) {
  // A step away from the last one (a scrub, a random read): ask for the guessed segment's keyframes before the
  // timing tables are searched, so the two waits for memory overlap.
  if (!timing_->holds(k, segment_) && !timing_->holds(k, segment_ + 1)) {
    snapshot_->prefetch_segment(timing_->segment_hint(k));
  }
  snapshot_->sample(timing_->t_at(k, segment_), out);
  if (snapshot_->has_gaps()) snapshot_->sample_channels(static_cast<double>(k), *timing_, out);
}

void Sampler::sample_t(double t, std::span<RigTForm> out) const {
  snapshot_->sample(t, out);
  if (snapshot_->has_gaps()) snapshot_->sample_channels(timing_->step_of(t), *timing_, out);
}

Frame frame_at_step(const AnimationSnapshot& snapshot, const SegmentTiming& timing, std::int64_t k) {
  snapshot.prefetch_segment(timing.segment_hint(k));
  Frame out(snapshot.nodes());
  snapshot.sample(timing.t_at(k), out);
  if (snapshot.has_gaps()) snapshot.sample_channels(static_cast<double>(k), timing, out);
  return out;
}

}  // namespace kf
