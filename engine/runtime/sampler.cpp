#include "engine/runtime/sampler.h"

#include <stdexcept>

namespace kf {

void Sampler::sample_step(std::int64_t k, std::span<RigTForm> out) {
  // A step away from the last one (a scrub, a random read): ask for the guessed segment's keyframes before the
  // timing tables are searched, so the two waits for memory overlap.
  if (!timing_->holds(k, segment_) && !timing_->holds(k, segment_ + 1)) {
    snapshot_->prefetch_segment(timing_->segment_hint(k));
  }
  const double t = timing_->t_at(k, segment_);
  if (!snapshot_->has_gaps()) return snapshot_->sample(t, out);
  // The nodes every keyframe keys as always; each other node from its own keys, its span remembered.
  if (out.size() != snapshot_->nodes()) throw std::logic_error("sample: the output is not one RBT per node");
  snapshot_->sample_full_nodes(t, out);
  snapshot_->sample_channels(static_cast<double>(k), *timing_, out, &cursors_);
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
