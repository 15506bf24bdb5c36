#include "engine/runtime/segment_timing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kf {

double ease_value(Ease ease, double a) {
  switch (ease) {
    case Ease::linear: return a;
    case Ease::in: return a * a;
    case Ease::out: return 1.0 - (1.0 - a) * (1.0 - a);
    case Ease::in_out: return a * a * (3.0 - 2.0 * a);
    case Ease::hold: return a < 1.0 ? 0.0 : 1.0;
    case Ease::bezier: break;  // needs its curve: ease_value(KeyTiming)
  }
  return a;
}

double ease_value(const KeyTiming& timing, double a) {
  return timing.ease == Ease::bezier ? bezier_value(timing.curve, a) : ease_value(timing.ease, a);
}

namespace {

// The polynomial coefficients of one coordinate of the curve: p(t) = ((a t + b) t + c) t.
struct Cubic {
  double a, b, c;
  Cubic(double p1, double p2) : a(0), b(0), c(3.0 * p1) {
    b = 3.0 * (p2 - p1) - c;
    a = 1.0 - c - b;
  }
  double at(double t) const { return ((a * t + b) * t + c) * t; }
  double slope(double t) const { return (3.0 * a * t + 2.0 * b) * t + c; }
};

constexpr double kBezierEpsilon = 1e-12;

}  // namespace

double bezier_x(const BezierEase& curve, double t) { return Cubic(curve.x1, curve.x2).at(t); }

double bezier_solve_x(const BezierEase& curve, double a) {
  const Cubic x(curve.x1, curve.x2);
  a = std::clamp(a, 0.0, 1.0);
  // Newton from t = a, which is close for any curve near the diagonal.
  double t = a;
  for (int i = 0; i < 8; ++i) {
    const double err = x.at(t) - a;
    if (std::abs(err) < kBezierEpsilon) return t;
    const double d = x.slope(t);
    if (std::abs(d) < 1e-6) break;  // flat: Newton would jump
    t -= err / d;
    if (t < 0.0 || t > 1.0) break;  // left the curve: bisect instead
  }
  // Bisection on [0, 1], where x is monotone: x(0) = 0 <= a <= 1 = x(1).
  double lo = 0.0, hi = 1.0;
  t = a;
  for (int i = 0; i < 200; ++i) {
    const double v = x.at(t);
    if (std::abs(v - a) < kBezierEpsilon) return t;
    (v < a ? lo : hi) = t;
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;  // the doubles between them are used up
    t = mid;
  }
  return t;
}

double bezier_value(const BezierEase& curve, double a) {
  if (!(a > 0.0)) return 0.0;
  if (a >= 1.0) return 1.0;
  return Cubic(curve.y1, curve.y2).at(bezier_solve_x(curve, a));
}

BezierEase bezier_of(Ease named) {
  constexpr double third = 1.0 / 3.0, two_thirds = 2.0 / 3.0;
  switch (named) {
    case Ease::in: return {third, 0.0, two_thirds, third};
    case Ease::out: return {third, two_thirds, two_thirds, 1.0};
    case Ease::in_out: return {third, 0.0, two_thirds, 1.0};
    case Ease::linear:
    case Ease::hold:
    case Ease::bezier: break;
  }
  return {third, third, two_thirds, two_thirds};
}

const char* ease_name(Ease ease) {
  switch (ease) {
    case Ease::linear: return "linear";
    case Ease::in: return "in";
    case Ease::out: return "out";
    case Ease::in_out: return "in_out";
    case Ease::hold: return "hold";
    case Ease::bezier: return "bezier";
  }
  return "linear";
}

std::optional<Ease> ease_from_name(std::string_view name) {
  for (Ease e : kEases) {
    if (name == ease_name(e)) return e;
  }
  return std::nullopt;
}

SegmentTiming::SegmentTiming(std::size_t list_size, const std::vector<KeyTiming>& timing, int steps_per_segment)
    : steps_per_segment_(std::max(1, steps_per_segment)) {
  if (list_size < 3) return;
  const std::size_t n = list_size - 2;  // keyframes 0 .. n - 1 are list elements 1 .. n
  n_ = static_cast<int>(n);
  segments_.reserve(n - 1);
  for (std::size_t j = 0; j + 1 < n; ++j) {
    segments_.push_back(segment_of(j + 1 < timing.size() ? timing[j + 1] : KeyTiming{}, last_step_));
    last_step_ += segments_.back().steps;
  }
  build_spans();
}

SegmentTiming::Segment SegmentTiming::segment_of(const KeyTiming& own, std::int64_t start) {
  Segment s{start, own.steps.value_or(steps_per_segment_), own.ease, 0};
  if (own.ease == Ease::bezier) {
    s.curve = static_cast<std::uint32_t>(curves_.size());
    curves_.push_back(own.curve);
    ++beziers_;
  }
  if (irregular(s)) ++irregular_;
  return s;
}

void SegmentTiming::build_spans() {
  span_first_.assign(segments_.size(), 0);  // none with one shown keyframe: no segment
  fill_spans(0, INT64_MAX, 0);
}

void SegmentTiming::fill_spans(std::int64_t from, std::int64_t to, std::size_t j) {
  const auto count = static_cast<std::int64_t>(span_first_.size());
  if (count == 0 || last_step_ <= 0) return;
  // The first span starting at or after `from`: floor(b C / spans) >= from exactly when b >= from spans / C.
  std::int64_t b = std::max<std::int64_t>(0, (from * count + last_step_ - 1) / last_step_);
  // Span b's first step, b * C_{n-1} / spans rounded down, kept as a quotient and a remainder from span to span
  // (the same integers, without a division each).
  const std::int64_t whole = last_step_ / count, rest = last_step_ % count;
  std::int64_t first_step = b * whole + b * rest / count, remainder = b * rest % count;
  for (; b < count && first_step < to; ++b) {
    while (j + 1 < segments_.size() && segments_[j + 1].start <= first_step) ++j;
    span_first_[static_cast<std::size_t>(b)] = static_cast<std::uint32_t>(j);
    first_step += whole;
    remainder += rest;
    if (remainder >= count) {
      ++first_step;
      remainder -= count;
    }
  }
}

bool SegmentTiming::splice(std::size_t index, std::size_t removed, std::span<const KeyTiming> added) {
  // Keyframe j (list element j + 1) starts segment j for j = 0 .. n - 2. Elements without a segment replaced one for
  // one (keyframe -1; the last shown keyframe and keyframe n) leave the table as it is: they come off the edit.
  const auto n = static_cast<std::size_t>(n_);
  if (index == 0 && removed > 0 && !added.empty()) {
    index = 1;
    --removed;
    added = added.subspan(1);
  }
  if (removed == added.size() && index + removed > n && index <= n) {
    const std::size_t extra = index + removed - n;
    removed -= extra;
    added = added.first(added.size() - extra);
  }
  // What is left must lie within elements 1 .. n - 1 (an insertion may also go just before element n) and leave
  // two shown keyframes.
  const std::size_t n_after = n + added.size() - removed;
  if (n < 2 || index < 1 || index + removed > n || n_after < 2 || n_after - 1 > UINT32_MAX) return false;
  const std::size_t a = index - 1;  // the first segment the edit replaces
  std::int64_t old_steps = 0, new_steps = 0;
  for (std::size_t i = a; i < a + removed; ++i) old_steps += segments_[i].steps;
  for (const KeyTiming& own : added) new_steps += own.steps.value_or(steps_per_segment_);
  // A changed total moves every later start and every span: no cheaper than building the table when it is asked for.
  if (new_steps != old_steps) return false;
  for (std::size_t i = a; i < a + removed; ++i) {
    if (irregular(segments_[i])) --irregular_;
    if (segments_[i].ease == Ease::bezier) --beziers_;
  }
  const std::int64_t start = a < segments_.size() ? segments_[a].start : last_step_;
  std::vector<Segment> made;
  made.reserve(added.size());
  std::int64_t at = start;
  for (const KeyTiming& own : added) {
    made.push_back(segment_of(own, at));
    at += made.back().steps;
  }
  // Exchanged in place as far as both go; only the difference moves the segments after them, once.
  const std::size_t common = std::min(removed, made.size());
  std::copy(made.begin(), made.begin() + static_cast<std::ptrdiff_t>(common),
            segments_.begin() + static_cast<std::ptrdiff_t>(a));
  const auto tail = static_cast<std::ptrdiff_t>(a + common);
  if (removed > common) {
    segments_.erase(segments_.begin() + tail, segments_.begin() + tail + static_cast<std::ptrdiff_t>(removed - common));
  } else {
    segments_.insert(segments_.begin() + tail, made.begin() + static_cast<std::ptrdiff_t>(common), made.end());
  }
  n_ = static_cast<int>(n_after);
  if (curves_.size() > 2 * beziers_ + 64) {  // curves of segments gone: keep only those still used
    std::vector<BezierEase> kept;
    kept.reserve(beziers_);
    for (Segment& s : segments_) {
      if (s.ease != Ease::bezier) continue;
      kept.push_back(curves_[s.curve]);
      s.curve = static_cast<std::uint32_t>(kept.size() - 1);
    }
    curves_.swap(kept);
  }
  const std::size_t spans = span_first_.size();
  if (segments_.size() > 2 * spans || 2 * segments_.size() < spans) {
    // The spans are as many as the segments within a factor of two, so a step's segment stays one or two compares
    // away: past that they are made again (a cost spread over the many edits it took).
    build_spans();
    return true;
  }
  // The same total, so the same spans: every span starting before the edit keeps its segment, every one at or
  // after its end keeps its segment at its new place, and those starting within it are looked up among the new ones.
  if (made.size() != removed) {
    const auto by = static_cast<std::uint32_t>(made.size() - removed);  // modulo 2^32: adds or takes away
    for (std::uint32_t& first : span_first_) {
      if (first >= a + removed) first += by;
    }
  }
  fill_spans(start, at, a);
  return true;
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
  if (uniform()) {
    return static_cast<int>(
        std::min<std::int64_t>(static_cast<std::int64_t>(segments_.size()) - 1, k / steps_per_segment_));
  }
  return static_cast<int>(span_first_[span_of(k)]);
}

double SegmentTiming::t_at(std::int64_t k) const {
  int segment = -1;  // no guess: the segment is looked up
  return t_at(k, segment);
}

double SegmentTiming::t_at(std::int64_t k, int& segment) const {
  if (segments_.empty()) return 0.0;
  k = std::clamp<std::int64_t>(k, 0, last_step_);
  if (uniform()) return static_cast<double>(k) / steps_per_segment_;  // the course's t = k / S, bit for bit
  if (k == last_step_) return static_cast<double>(n_ - 1);
  if (!holds(k, segment)) segment = holds(k, segment + 1) ? segment + 1 : segment_at(k);
  const Segment& s = segments_[static_cast<std::size_t>(segment)];
  return segment + eased(s, static_cast<double>(k - s.start) / s.steps);
}

std::int64_t SegmentTiming::rescaled_step(std::int64_t k, const SegmentTiming& to) const {
  if (segments_.empty() || to.segments_.size() != segments_.size())
    return std::clamp<std::int64_t>(k, 0, to.last_step_);
  k = std::clamp<std::int64_t>(k, 0, last_step_);
  const auto j = static_cast<std::size_t>(segment_at(k));
  return to.segments_[j].start + (k - segments_[j].start) * to.segments_[j].steps / segments_[j].steps;
}

double SegmentTiming::step_of(double t) const {
  if (segments_.empty() || !(t > 0.0)) return 0.0;
  if (t >= static_cast<double>(n_ - 1)) return static_cast<double>(last_step_);
  const auto j = static_cast<std::size_t>(t);
  const Segment& s = segments_[j];
  return static_cast<double>(s.start) + (t - static_cast<double>(j)) * static_cast<double>(s.steps);
}

}  // namespace kf
