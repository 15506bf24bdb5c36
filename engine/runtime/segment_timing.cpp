#include "engine/runtime/segment_timing.h"

#include <algorithm>

namespace kf {

double ease_value(Ease ease, double a) {
  switch (ease) {
    case Ease::linear: return a;
    case Ease::in: return a * a;
    case Ease::out: return 1.0 - (1.0 - a) * (1.0 - a);
    case Ease::in_out: return a * a * (3.0 - 2.0 * a);
    case Ease::hold: return a < 1.0 ? 0.0 : 1.0;
  }
  return a;
}

const char* ease_name(Ease ease) {
  switch (ease) {
    case Ease::linear: return "linear";
    case Ease::in: return "in";
    case Ease::out: return "out";
    case Ease::in_out: return "in_out";
    case Ease::hold: return "hold";
  }
  return "linear";
}

std::optional<Ease> ease_from_name(std::string_view name) {
  for (Ease e : kEases) {
    if (name == ease_name(e)) return e;
  }
  return std::nullopt;
}

Ease next_ease(Ease ease) {
  const auto i = static_cast<std::size_t>(ease);
  return kEases[(i + 1) % std::size(kEases)];
}

SegmentTiming::SegmentTiming(std::size_t list_size, const std::vector<KeyTiming>& timing, int steps_per_segment)
    : steps_per_segment_(std::max(1, steps_per_segment)) {
  if (list_size < 3) return;
  const std::size_t n = list_size - 2;  // keyframes 0 .. n - 1 are list elements 1 .. n
  n_ = static_cast<int>(n);
  segments_.reserve(n - 1);
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const KeyTiming own = j + 1 < timing.size() ? timing[j + 1] : KeyTiming{};
    const int s = own.steps.value_or(steps_per_segment_);
    if (s != steps_per_segment_ || own.ease != Ease::linear) uniform_ = false;
    segments_.push_back({last_step_, s, own.ease});
    last_step_ += s;
  }
  const std::size_t spans = segments_.size();
  span_first_.resize(spans);
  std::size_t j = 0;
  for (std::size_t b = 0; b < spans; ++b) {
    const std::int64_t first_step = static_cast<std::int64_t>(b) * last_step_ / static_cast<std::int64_t>(spans);
    while (j + 1 < spans && segments_[j + 1].start <= first_step) ++j;
    span_first_[b] = static_cast<std::uint32_t>(j);
  }
}

std::size_t SegmentTiming::span_of(std::int64_t k) const {
  const auto spans = static_cast<std::int64_t>(span_first_.size());
  return static_cast<std::size_t>(std::min(spans - 1, k * spans / std::max<std::int64_t>(1, last_step_)));
}

int SegmentTiming::segment_at(std::int64_t k) const {
  if (segments_.empty()) return 0;
  k = std::clamp<std::int64_t>(k, 0, last_step_);
  // The last segment starting at or before k (step C_{n-1} ends segment n - 2), searched only between the
  // segments where k's span and the next one begin.
  const std::size_t b = span_of(k);
  const auto lo = segments_.begin() + span_first_[b];
  const auto hi = b + 1 < span_first_.size() ? segments_.begin() + span_first_[b + 1] + 1 : segments_.end();
  const auto it = std::upper_bound(lo, hi, k, [](std::int64_t v, const Segment& s) { return v < s.start; });
  return static_cast<int>(it - segments_.begin()) - 1;
}

int SegmentTiming::segment_hint(std::int64_t k) const {
  if (segments_.empty()) return 0;
  k = std::clamp<std::int64_t>(k, 0, last_step_);
  if (uniform_) {
    return static_cast<int>(
        std::min<std::int64_t>(static_cast<std::int64_t>(segments_.size()) - 1, k / steps_per_segment_));
  }
  return static_cast<int>(span_first_[span_of(k)]);
}

double SegmentTiming::t_at(std::int64_t k) const {
  if (segments_.empty()) return 0.0;
  k = std::clamp<std::int64_t>(k, 0, last_step_);
  if (uniform_) return static_cast<double>(k) / steps_per_segment_;  // the course's t = k / S, bit for bit
  if (k == last_step_) return static_cast<double>(n_ - 1);
  const int j = segment_at(k);
  const Segment& s = segments_[static_cast<std::size_t>(j)];
  return j + ease_value(s.ease, static_cast<double>(k - s.start) / s.steps);
}

double SegmentTiming::t_at(std::int64_t k, int& segment) const {
  if (segments_.empty()) return 0.0;
  k = std::clamp<std::int64_t>(k, 0, last_step_);
  if (uniform_) return static_cast<double>(k) / steps_per_segment_;
  if (k == last_step_) return static_cast<double>(n_ - 1);
  if (!holds(k, segment)) segment = holds(k, segment + 1) ? segment + 1 : segment_at(k);
  const Segment& s = segments_[static_cast<std::size_t>(segment)];
  return segment + ease_value(s.ease, static_cast<double>(k - s.start) / s.steps);
}

std::int64_t SegmentTiming::rescaled_step(std::int64_t k, const SegmentTiming& to) const {
  if (segments_.empty() || to.segments_.size() != segments_.size())
    return std::clamp<std::int64_t>(k, 0, to.last_step_);
  k = std::clamp<std::int64_t>(k, 0, last_step_);
  const auto j = static_cast<std::size_t>(segment_at(k));
  return to.segments_[j].start + (k - segments_[j].start) * to.segments_[j].steps / segments_[j].steps;
}

}  // namespace kf
