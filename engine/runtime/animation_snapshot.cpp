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

void AnimationSnapshot::copy_in(const std::vector<Keyframe>& keyframes) {
  rbts_.reserve(count_ * per_frame_);
  for (const Keyframe& f : keyframes) {
    if (f.size() != per_frame_) throw std::logic_error("AnimationSnapshot: keyframes differ in size");
    if (!f.holds_every_node()) throw std::logic_error("AnimationSnapshot: keyframes with gaps need their timing");
    rbts_.insert(rbts_.end(), f.keys().begin(), f.keys().end());
  }
  block_ = per_frame_;
}

AnimationSnapshot::AnimationSnapshot(const std::vector<Keyframe>& keyframes, Interpolation mode)
    : per_frame_(keyframes.empty() ? 0 : keyframes.front().size()), count_(keyframes.size()), mode_(mode) {
  copy_in(keyframes);
}

AnimationSnapshot::AnimationSnapshot(const std::vector<Frame>& keyframes, Interpolation mode)
    : AnimationSnapshot(keyframes_of(keyframes), mode) {}

AnimationSnapshot::AnimationSnapshot(const std::vector<Frame>& keyframes, Interpolation mode,
                                     const SegmentTiming& timing, const Frame& rest)
    : AnimationSnapshot(keyframes_of(keyframes), mode, timing, rest) {}

AnimationSnapshot::AnimationSnapshot(const std::vector<Keyframe>& keyframes, Interpolation mode,
                                     const SegmentTiming& timing, const Frame& rest)
    : per_frame_(keyframes.empty() ? 0 : keyframes.front().size()), count_(keyframes.size()), mode_(mode) {
  // The nodes some keyframe leaves out: their keys go into their channels (a list without gaps has none).
  std::vector<std::size_t> held(per_frame_, 0);
  std::size_t every = 0;  // keyframes that hold every node
  for (const Keyframe& f : keyframes) {
    if (f.size() != per_frame_) throw std::logic_error("AnimationSnapshot: keyframes differ in size");
    if (f.holds_every_node()) {
      ++every;
      continue;
    }
    for (std::size_t i = 0; i < f.key_count(); ++i) ++held[f.key_node(i)];
  }
  if (every == count_) {
    copy_in(keyframes);
    return;
  }
  if (timing.n() != n()) throw std::logic_error("AnimationSnapshot: the timing is not of these keyframes");
  channel_of_.assign(per_frame_, -1);
  for (std::size_t node = 0; node < per_frame_; ++node) {
    if (held[node] + every == count_) {
      full_nodes_.push_back(node);
      continue;
    }
    channel_of_[node] = static_cast<std::int32_t>(channels_.size());
    channels_.push_back(Channel{node, {}, {}, node < rest.size() ? rest[node] : RigTForm()});
    channels_.back().keys.reserve(held[node] + every);
    channels_.back().values.reserve(held[node] + every);
  }
  block_ = full_nodes_.size();
  rbts_.reserve(count_ * block_);
  // Keyframe after keyframe, its keys in node order: a node without gaps into the block (in full_nodes_'s order),
  // a node with gaps into its channel.
  for (std::size_t f = 0; f < count_; ++f) {
    const Keyframe& keyframe = keyframes[f];
    for (std::size_t i = 0; i < keyframe.key_count(); ++i) {
      const std::int32_t c = channel_of_[keyframe.key_node(i)];
      if (c < 0) {
        rbts_.push_back(keyframe.key_value(i));
        continue;
      }
      Channel& channel = channels_[static_cast<std::size_t>(c)];
      channel.keys.push_back(static_cast<int>(f) - 1);
      channel.values.push_back(keyframe.key_value(i));
    }
  }
  timing_ = timing;
  for (Channel& c : channels_) {
    c.first_shown = static_cast<std::size_t>(std::lower_bound(c.keys.begin(), c.keys.end(), 0) - c.keys.begin());
    for (std::size_t i = c.first_shown; i < c.keys.size() && c.keys[i] < n(); ++i) {
      c.shown_steps.push_back(static_cast<double>(timing.keyframe_step(c.keys[i])));
    }
  }
}

std::size_t AnimationSnapshot::bytes() const {
  std::size_t total = rbts_.capacity() * sizeof(RigTForm) + channels_.capacity() * sizeof(Channel) +
                      full_nodes_.capacity() * sizeof(std::size_t) + channel_of_.capacity() * sizeof(std::int32_t);
  for (const Channel& c : channels_) {
    total += c.keys.capacity() * sizeof(int) + c.values.capacity() * sizeof(RigTForm) +
             c.shown_steps.capacity() * sizeof(double);
  }
  return total;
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
  const auto shown = [&](std::size_t i) { return &c.values[c.first_shown + i]; };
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
  const RigTForm& before = at.span == 0 ? *at.c0 : c.values[at.span - 1];
  const RigTForm& after = at.span + 2 >= c.keys.size() ? *at.c1 : c.values[at.span + 2];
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
  // Keyframe j's block holds node full_nodes_[m] at m.
  const std::size_t count = full_nodes_.size();
  if (i == n() - 1) {
    for (std::size_t m = 0; m < count; ++m) out[full_nodes_[m]] = key(i)[m];
    return;
  }
  if (mode_ == Interpolation::linear) {
    const RigTForm *c0 = key(i), *c1 = key(i + 1);
    for (std::size_t m = 0; m < count; ++m) out[full_nodes_[m]] = lerp(c0[m], c1[m], alpha);
    return;
  }
  const RigTForm *before = key(i - 1), *c0 = key(i), *c1 = key(i + 1), *after = key(i + 2);
  for (std::size_t m = 0; m < count; ++m) {
    out[full_nodes_[m]] = catmull_rom(before[m], c0[m], c1[m], after[m], alpha);
  }
}

Frame AnimationSnapshot::keyframe(int number) const {
  const RigTForm* k = key(number);
  if (!has_gaps()) return Frame(k, k + per_frame_);
  Frame out(per_frame_);
  for (std::size_t m = 0; m < full_nodes_.size(); ++m) out[full_nodes_[m]] = k[m];
  for (const Channel& c : channels_) {
    const auto it = std::lower_bound(c.keys.begin(), c.keys.end(), number);
    if (it != c.keys.end() && *it == number) {
      out[c.node] = c.values[static_cast<std::size_t>(it - c.keys.begin())];
    } else if (number >= 0 && number < n() && playable()) {
      out[c.node] = channel_value(c, static_cast<double>(timing_.keyframe_step(number)), timing_, nullptr);
    } else if (c.keys.empty()) {
      out[c.node] = c.rest;
    } else {
      out[c.node] = number < 0 ? c.values.front() : c.values.back();
    }
  }
  return out;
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
    prefetch(key(j), block_, 2);
  } else {
    prefetch(key(j - 1), block_, 4);
  }
}

void AnimationSnapshot::sample(double t, std::span<RigTForm> out) const {
  if (!playable()) throw std::logic_error("sample: fewer than 4 keyframes");
  if (out.size() != per_frame_) throw std::logic_error("sample: the output is not one RBT per node");
  if (has_gaps()) {
    sample_full_nodes(t, out);
    sample_channels(timing_.step_of(t > 0.0 ? std::min(t, last_t()) : 0.0), timing_, out);
    return;
  }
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
