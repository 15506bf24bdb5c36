#include "engine/runtime/frame.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

namespace kf {

Frame lerp(const Frame& a, const Frame& b, double alpha) {
  Frame out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = lerp(a[i], b[i], alpha);
  return out;
}

bool holds_every_node(const Frame& keyframe) { return std::all_of(keyframe.begin(), keyframe.end(), is_key); }

std::size_t key_count(const Frame& keyframe) {
  return static_cast<std::size_t>(std::count_if(keyframe.begin(), keyframe.end(), is_key));
}

Keyframe::Keyframe(const Frame& slots) : size_(slots.size()) {
  if (kf::holds_every_node(slots)) {
    keys_ = slots;
    return;
  }
  const std::size_t held = kf::key_count(slots);
  keys_.reserve(held);
  nodes_.reserve(held);
  for (std::size_t node = 0; node < slots.size(); ++node) {
    if (!is_key(slots[node])) continue;
    keys_.push_back(slots[node]);
    nodes_.push_back(static_cast<std::uint32_t>(node));
  }
}

Keyframe::Keyframe(Frame&& slots) : size_(slots.size()) {
  if (kf::holds_every_node(slots)) {
    keys_ = std::move(slots);
    return;
  }
  *this = Keyframe(static_cast<const Frame&>(slots));
}

const RigTForm& Keyframe::operator[](std::size_t node) const {
  if (node >= size_) throw std::out_of_range("Keyframe: no such node");
  if (holds_every_node()) return keys_[node];
  const auto it = std::lower_bound(nodes_.begin(), nodes_.end(), node);
  if (it == nodes_.end() || *it != node) return kNoKey;
  return keys_[static_cast<std::size_t>(it - nodes_.begin())];
}

void Keyframe::set(std::size_t node, const RigTForm& value) {
  if (node >= size_) throw std::out_of_range("Keyframe: no such node");
  if (holds_every_node() && is_key(value)) {
    keys_[node] = value;
    return;
  }
  if (holds_every_node()) {  // the first node left out: every other node's index written down
    nodes_.resize(size_);
    for (std::size_t n = 0; n < size_; ++n) nodes_[n] = static_cast<std::uint32_t>(n);
  }
  const auto it = std::lower_bound(nodes_.begin(), nodes_.end(), node);
  const auto at = it - nodes_.begin();
  const bool held = it != nodes_.end() && *it == node;
  if (held && is_key(value)) {
    keys_[static_cast<std::size_t>(at)] = value;
  } else if (held) {
    nodes_.erase(it);
    keys_.erase(keys_.begin() + at);
  } else if (is_key(value)) {
    nodes_.insert(it, static_cast<std::uint32_t>(node));
    keys_.insert(keys_.begin() + at, value);
  }
  if (keys_.size() == size_) std::vector<std::uint32_t>().swap(nodes_);  // every node held again: as a Frame is
}

Frame Keyframe::frame() const {
  if (holds_every_node()) return keys_;
  Frame out(size_, kNoKey);
  for (std::size_t i = 0; i < keys_.size(); ++i) out[nodes_[i]] = keys_[i];
  return out;
}

std::vector<Keyframe> keyframes_of(const std::vector<Frame>& frames) { return {frames.begin(), frames.end()}; }

std::vector<Frame> frames_of(const std::vector<Keyframe>& keyframes) {
  std::vector<Frame> out;
  out.reserve(keyframes.size());
  for (const Keyframe& f : keyframes) out.push_back(f.frame());
  return out;
}

}  // namespace kf
