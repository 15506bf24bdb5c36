#include "engine/runtime/animation_snapshot.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace kf {

std::optional<Interpolation> interpolation_from_name(std::string_view name) {
  if (name == "linear") return Interpolation::linear;
  if (name == "catmull_rom") return Interpolation::catmull_rom;
  return std::nullopt;
}

const char* interpolation_file_name(Interpolation mode) {
  return mode == Interpolation::catmull_rom ? "catmull_rom" : "linear";
}

AnimationSnapshot::AnimationSnapshot(std::vector<Frame> keyframes, Interpolation mode)
    : per_frame_(keyframes.empty() ? 0 : keyframes.front().size()), count_(keyframes.size()), mode_(mode) {
  rbts_.reserve(count_ * per_frame_);
  for (const Frame& f : keyframes) {
    if (f.size() != per_frame_) throw std::logic_error("AnimationSnapshot: keyframes differ in size");
    if (!holds_every_node(f)) throw std::logic_error("AnimationSnapshot: keyframes with gaps need their timing");
    rbts_.insert(rbts_.end(), f.begin(), f.end());
  }
}

AnimationSnapshot::AnimationSnapshot(std::vector<Frame> keyframes, Interpolation mode, const SegmentTiming& timing,
                                     const Frame& rest)
    : per_frame_(keyframes.empty() ? 0 : keyframes.front().size()), count_(keyframes.size()), mode_(mode) {
  rbts_.reserve(count_ * per_frame_);
  for (const Frame& f : keyframes) {
    if (f.size() != per_frame_) throw std::logic_error("AnimationSnapshot: keyframes differ in size");
    rbts_.insert(rbts_.end(), f.begin(), f.end());
  }
  for (std::size_t node = 0; node < per_frame_; ++node) {
    Channel c{node, {}, node < rest.size() ? rest[node] : RigTForm()};
    for (int j = -1; j + 1 < static_cast<int>(count_); ++j) {
      if (is_key(key(j)[node])) c.keys.push_back(j);
    }
    if (c.keys.size() != count_) channels_.push_back(std::move(c));
  }
  if (channels_.empty()) return;
  if (timing.n() != n()) throw std::logic_error("AnimationSnapshot: the timing is not of these keyframes");
  // Each slot without a key gets the node's value there: at a shown keyframe its channel's at C_j; at -1 or n, its
  // first or last key (its rest RBT when it has none).
  for (const Channel& c : channels_) {
    for (int j = -1; j + 1 < static_cast<int>(count_); ++j) {
      RigTForm& slot = rbts_[static_cast<std::size_t>(j + 1) * per_frame_ + c.node];
      if (is_key(slot)) continue;
      if (j >= 0 && j < n() && playable()) {
        slot = channel_value(c, static_cast<double>(timing.keyframe_step(j)), timing);
      } else if (c.keys.empty()) {
        slot = c.rest;
      } else {
        slot = key(j < 0 ? c.keys.front() : c.keys.back())[c.node];
      }
    }
  }
}

bool AnimationSnapshot::has_key(int number, std::size_t node) const {
  for (const Channel& c : channels_) {
    if (c.node == node) return std::binary_search(c.keys.begin(), c.keys.end(), number);
  }
  return node < per_frame_ && number >= -1 && number + 1 < static_cast<int>(count_);
}

RigTForm AnimationSnapshot::channel_value(const Channel& c, double k, const SegmentTiming& timing) const {
  // The channel's shown keys: those in keyframes 0 .. n - 1.
  const auto first = std::lower_bound(c.keys.begin(), c.keys.end(), 0);
  const auto end = std::lower_bound(c.keys.begin(), c.keys.end(), n());
  if (first == end) return c.rest;
  const auto step = [&](int j) { return static_cast<double>(timing.keyframe_step(j)); };
  if (k <= step(*first)) return key(*first)[c.node];
  if (k >= step(*(end - 1))) return key(*(end - 1))[c.node];
  // The last shown key at or before k; the next one is after it (k is before the last).
  const auto at = std::upper_bound(first, end, k, [&](double v, int j) { return v < step(j); }) - 1;
  const int j0 = *at, j1 = *(at + 1);
  const double a = (k - step(j0)) / (step(j1) - step(j0));
  const double e = timing.ease_at(j0, a);
  const RigTForm &c0 = key(j0)[c.node], &c1 = key(j1)[c.node];
  if (mode_ == Interpolation::linear) return lerp(c0, c1, e);
  // Catmull-Rom over the channel's own neighbours: its key before j0 (keyframe -1's included), else j0's; its key
  // after j1 (keyframe n's included), else j1's.
  const RigTForm& before = at == c.keys.begin() ? c0 : key(*(at - 1))[c.node];
  const RigTForm& after = at + 2 == c.keys.end() ? c1 : key(*(at + 2))[c.node];
  return catmull_rom(before, c0, c1, after, e);
}

void AnimationSnapshot::sample_channels(double k, const SegmentTiming& timing, std::span<RigTForm> out) const {
  for (const Channel& c : channels_) out[c.node] = channel_value(c, k, timing);
}

Frame AnimationSnapshot::keyframe(int number) const {
  const RigTForm* k = key(number);
  return Frame(k, k + per_frame_);
}

namespace {

// Ask for every cache line of `keys` adjacent keyframes of `per_frame` RBTs at once, in address order, so a sample
// far from the last one waits for memory once. (In the order the blend reads them, node 0 of each keyframe first,
// it measured slower: 1520 against 1250 ns for BM_SampleFrame/100000.)
void prefetch(const RigTForm* first, std::size_t per_frame, std::size_t keys) {
  // From the line that holds the first byte to the one that holds the last: a keyframe (1232 bytes) rarely starts
  // on a line.
  const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(first) & ~std::uintptr_t{63};
  const auto end = reinterpret_cast<std::uintptr_t>(first + per_frame * keys);
  for (std::uintptr_t a = begin; a < end; a += 64) {
    const char* p = reinterpret_cast<const char*>(a);
    __builtin_prefetch(p);
    // GCC counts a prefetch as doing nothing, so it found prefetch_segment to do nothing and dropped its call from
    // frame_at (which then waited for every line in turn: BM_SampleFrame/100000 1550 ns against 1210). An empty
    // volatile asm is an effect it keeps.
    asm volatile("" : : "r"(p));
  }
}

}  // namespace

void AnimationSnapshot::prefetch_segment(int j) const {
  if (!playable()) return;
  j = std::clamp(j, 0, n() - 2);
  // Keyframes j and j + 1, and j - 1 and j + 2 for Catmull-Rom.
  if (mode_ == Interpolation::linear) {
    prefetch(key(j), per_frame_, 2);
  } else {
    prefetch(key(j - 1), per_frame_, 4);
  }
}

void AnimationSnapshot::sample(double t, std::span<RigTForm> out) const {
  if (!playable()) throw std::logic_error("sample: fewer than 4 keyframes");
  if (out.size() != per_frame_) throw std::logic_error("sample: the output is not one RBT per node");
  if (!(t > 0.0)) t = 0.0;
  if (t > last_t()) t = last_t();
  const double base = std::floor(t);
  const int i = static_cast<int>(base);
  const double alpha = t - base;
  if (i == n() - 1) {  // t = n - 1 exactly: the last shown keyframe
    std::copy_n(key(i), per_frame_, out.begin());
    return;
  }
  prefetch_segment(i);
  if (mode_ == Interpolation::linear) {
    const RigTForm *c0 = key(i), *c1 = key(i + 1);
    for (std::size_t k = 0; k < per_frame_; ++k) out[k] = lerp(c0[k], c1[k], alpha);
    return;
  }
  const RigTForm *before = key(i - 1), *c0 = key(i), *c1 = key(i + 1), *after = key(i + 2);
  for (std::size_t k = 0; k < per_frame_; ++k) out[k] = catmull_rom(before[k], c0[k], c1[k], after[k], alpha);
}

Frame AnimationSnapshot::frame_at(double t) const {
  Frame out(per_frame_);
  sample(t, out);
  return out;
}

RigTForm catmull_rom(const RigTForm& before, const RigTForm& c0, const RigTForm& c1, const RigTForm& after,
                     double alpha) {
  // Bezier control points from the neighbours (the course's Part II), then de Casteljau in three levels.
  const Vec3 td = c0.t + (c1.t - before.t) / 6.0;
  const Vec3 te = c1.t - (after.t - c0.t) / 6.0;
  const Quat qd = pow(cn(c1.r * inv(before.r)), 1.0 / 6.0) * c0.r;
  const Quat qe = pow(cn(after.r * inv(c0.r)), -1.0 / 6.0) * c1.r;
  const Vec3 t01 = lerp(c0.t, td, alpha), t12 = lerp(td, te, alpha), t23 = lerp(te, c1.t, alpha);
  const Quat q01 = slerp(c0.r, qd, alpha), q12 = slerp(qd, qe, alpha), q23 = slerp(qe, c1.r, alpha);
  return {lerp(lerp(t01, t12, alpha), lerp(t12, t23, alpha), alpha),
          slerp(slerp(q01, q12, alpha), slerp(q12, q23, alpha), alpha)};
}

}  // namespace kf
