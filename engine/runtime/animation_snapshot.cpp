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

void AnimationSnapshot::copy_in(const std::vector<Frame>& keyframes) {
  rbts_.reserve(count_ * per_frame_);
  for (const Frame& f : keyframes) {
    if (f.size() != per_frame_) throw std::logic_error("AnimationSnapshot: keyframes differ in size");
    rbts_.insert(rbts_.end(), f.begin(), f.end());
  }
}

AnimationSnapshot::AnimationSnapshot(std::vector<Frame> keyframes, Interpolation mode)
    : per_frame_(keyframes.empty() ? 0 : keyframes.front().size()), count_(keyframes.size()), mode_(mode) {
  copy_in(keyframes);
  if (!std::all_of(rbts_.begin(), rbts_.end(), is_key)) {
    throw std::logic_error("AnimationSnapshot: keyframes with gaps need their timing");
  }
}

AnimationSnapshot::AnimationSnapshot(std::vector<Frame> keyframes, Interpolation mode, const SegmentTiming& timing,
                                     const Frame& rest)
    : per_frame_(keyframes.empty() ? 0 : keyframes.front().size()), count_(keyframes.size()), mode_(mode) {
  copy_in(keyframes);
  const auto keyframe_count = static_cast<int>(count_);
  // The nodes some keyframe leaves out; their keys are listed only for them (a list without gaps lists none).
  std::vector<bool> gapped(per_frame_, false);
  bool any = false;
  for (std::size_t i = 0; i < rbts_.size(); ++i) {
    if (is_key(rbts_[i])) continue;
    gapped[i % per_frame_] = true;
    any = true;
  }
  if (!any) return;
  for (std::size_t node = 0; node < per_frame_; ++node) {
    if (!gapped[node]) {
      full_nodes_.push_back(node);
      continue;
    }
    Channel c{node, {}, node < rest.size() ? rest[node] : RigTForm()};
    for (int j = -1; j + 1 < keyframe_count; ++j) {
      if (is_key(key(j)[node])) c.keys.push_back(j);
    }
    c.first_shown = static_cast<std::size_t>(std::lower_bound(c.keys.begin(), c.keys.end(), 0) - c.keys.begin());
    channels_.push_back(std::move(c));
  }
  channel_of_.assign(per_frame_, -1);
  for (std::size_t i = 0; i < channels_.size(); ++i) channel_of_[channels_[i].node] = static_cast<std::int32_t>(i);
  if (timing.n() != n()) throw std::logic_error("AnimationSnapshot: the timing is not of these keyframes");
  for (Channel& c : channels_) {
    for (std::size_t i = c.first_shown; i < c.keys.size() && c.keys[i] < n(); ++i) {
      c.shown_steps.push_back(static_cast<double>(timing.keyframe_step(c.keys[i])));
    }
  }
  // Each slot without a key gets the node's value there: at a shown keyframe its channel's at C_j; at -1 or n, its
  // first or last key (its rest RBT when it has none).
  for (const Channel& c : channels_) {
    for (int j = -1; j + 1 < keyframe_count; ++j) {
      RigTForm& slot = rbts_[static_cast<std::size_t>(j + 1) * per_frame_ + c.node];
      if (is_key(slot)) continue;
      if (j >= 0 && j < n() && playable()) {
        slot = channel_value(c, static_cast<double>(timing.keyframe_step(j)), timing, nullptr);
      } else if (c.keys.empty()) {
        slot = c.rest;
      } else {
        slot = key(j < 0 ? c.keys.front() : c.keys.back())[c.node];
      }
    }
  }
}

bool AnimationSnapshot::has_key(int number, std::size_t node) const {
  if (node < channel_of_.size() && channel_of_[node] >= 0) {
    const std::vector<int>& keys = channels_[static_cast<std::size_t>(channel_of_[node])].keys;
    return std::binary_search(keys.begin(), keys.end(), number);
  }
  return node < per_frame_ && number >= -1 && number + 1 < static_cast<int>(count_);
}

AnimationSnapshot::ChannelAt AnimationSnapshot::channel_at(std::size_t i, double k, const SegmentTiming& timing,
                                                           std::uint32_t* cursor) const {
  return channel_at(channels_[i], k, timing, cursor);
}

AnimationSnapshot::ChannelAt AnimationSnapshot::channel_at(const Channel& c, double k, const SegmentTiming& timing,
                                                           std::uint32_t* cursor) const {
  const std::vector<double>& at = c.shown_steps;
  ChannelAt out;
  if (at.empty()) {
    out.hold = &c.rest;
    return out;
  }
  const auto shown = [&](std::size_t i) { return &key(c.keys[c.first_shown + i])[c.node]; };
  if (k <= at.front()) {
    out.hold = shown(0);
    return out;
  }
  if (k >= at.back()) {
    out.hold = shown(at.size() - 1);
    return out;
  }
  // The span [at[i], at[i + 1]) that holds k: the cursor's, or the next one's, else found by binary search.
  std::size_t i = cursor ? *cursor : 0;
  if (!(i + 1 < at.size() && at[i] <= k && k < at[i + 1])) {
    if (i + 2 < at.size() && at[i + 1] <= k && k < at[i + 2]) {
      ++i;
    } else {
      i = static_cast<std::size_t>(std::upper_bound(at.begin(), at.end(), k) - at.begin()) - 1;
    }
  }
  if (cursor) *cursor = static_cast<std::uint32_t>(i);
  out.span = c.first_shown + i;  // key j0 in c.keys
  out.at0 = at[i];
  out.at1 = at[i + 1];
  out.key = c.keys[out.span];
  out.first = i == 0;
  const double a = (k - out.at0) / (out.at1 - out.at0);
  out.e = timing.ease_at(out.key, a);
  out.c0 = shown(i);
  out.c1 = shown(i + 1);
  return out;
}

RigTForm AnimationSnapshot::channel_value(const Channel& c, double k, const SegmentTiming& timing,
                                          std::uint32_t* cursor) const {
  const ChannelAt at = channel_at(c, k, timing, cursor);
  if (at.hold) return *at.hold;
  if (mode_ == Interpolation::linear) return lerp(*at.c0, *at.c1, at.e);
  // Catmull-Rom over the channel's own neighbours: its key before j0 (keyframe -1's included), else j0's; its key
  // after j1 (keyframe n's included), else j1's.
  const RigTForm& before = at.span == 0 ? *at.c0 : key(c.keys[at.span - 1])[c.node];
  const RigTForm& after = at.span + 2 >= c.keys.size() ? *at.c1 : key(c.keys[at.span + 2])[c.node];
  return catmull_rom(before, *at.c0, *at.c1, after, at.e);
}

void AnimationSnapshot::sample_channels(double k, const SegmentTiming& timing, std::span<RigTForm> out,
                                        std::vector<std::uint32_t>* cursors) const {
  if (cursors && cursors->size() != channels_.size()) cursors->assign(channels_.size(), 0);
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const Channel& c = channels_[i];
    out[c.node] = channel_value(c, k, timing, cursors ? &(*cursors)[i] : nullptr);
  }
}

void AnimationSnapshot::sample_full_nodes(double t, std::span<RigTForm> out) const {
  if (!playable()) throw std::logic_error("sample: fewer than 4 keyframes");
  if (!(t > 0.0)) t = 0.0;
  if (t > last_t()) t = last_t();
  const double base = std::floor(t);
  const int i = static_cast<int>(base);
  const double alpha = t - base;
  if (i == n() - 1) {
    for (const std::size_t node : full_nodes_) out[node] = key(i)[node];
    return;
  }
  if (mode_ == Interpolation::linear) {
    const RigTForm *c0 = key(i), *c1 = key(i + 1);
    for (const std::size_t node : full_nodes_) out[node] = lerp(c0[node], c1[node], alpha);
    return;
  }
  const RigTForm *before = key(i - 1), *c0 = key(i), *c1 = key(i + 1), *after = key(i + 2);
  for (const std::size_t node : full_nodes_) {
    out[node] = catmull_rom(before[node], c0[node], c1[node], after[node], alpha);
  }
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
