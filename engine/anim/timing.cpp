#include "engine/anim/timing.h"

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
  starts_.reserve(n);
  starts_.push_back(0);
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const KeyTiming own = j + 1 < timing.size() ? timing[j + 1] : KeyTiming{};
    const int s = own.steps.value_or(steps_per_segment_);
    if (s != steps_per_segment_ || own.ease != Ease::linear) uniform_ = false;
    steps_.push_back(s);
    eases_.push_back(own.ease);
    starts_.push_back(starts_.back() + s);
  }
}

int SegmentTiming::segment_at(std::int64_t k) const {
  if (starts_.size() < 2) return 0;
  k = std::clamp<std::int64_t>(k, 0, last_step());
  // The last C_j <= k, never past segment n - 2 (step C_{n-1} ends segment n - 2).
  const auto it = std::upper_bound(starts_.begin(), starts_.end() - 1, k);
  return static_cast<int>(it - starts_.begin()) - 1;
}

double SegmentTiming::t_at(std::int64_t k) const {
  if (starts_.size() < 2) return 0.0;
  k = std::clamp<std::int64_t>(k, 0, last_step());
  if (uniform_) return static_cast<double>(k) / steps_per_segment_;  // the course's t = k / S, bit for bit
  if (k == last_step()) return static_cast<double>(n() - 1);
  const int j = segment_at(k);
  const auto u = static_cast<std::size_t>(j);
  const double a = static_cast<double>(k - starts_[u]) / steps_[u];
  return j + ease_value(eases_[u], a);
}

std::int64_t SegmentTiming::rescaled_step(std::int64_t k, const SegmentTiming& to) const {
  if (starts_.size() < 2 || to.starts_.size() != starts_.size()) return std::clamp<std::int64_t>(k, 0, to.last_step());
  k = std::clamp<std::int64_t>(k, 0, last_step());
  const auto j = static_cast<std::size_t>(segment_at(k));
  return to.starts_[j] + (k - starts_[j]) * to.steps_[j] / steps_[j];
}

}  // namespace kf
