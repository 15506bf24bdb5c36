#pragma once
// A Frame: one RigTForm per RBT node of the scene, in pre-order (engine/anim/scene_frame.h moves one between a
// scene and a Frame). A Keyframe: what a keyframe of the list holds, a key per node or some nodes left out.
//
// A keyframe may leave nodes out (docs/manual.md, "Keys of one node at a time"). Where a keyframe is written as a
// Frame (a file's keyframe as read, an edit's values), the slot of a node it holds no key for is kNoKey, whose
// translation is NaN: no pose a person makes has one (every RBT is finite). A Keyframe keeps only the keys it holds,
// so a list's memory is in proportion to its keys; one that holds every node is laid out as a Frame is (its keys in
// node order, nothing else), so a list whose keyframes hold every node is copied and sampled exactly as before.
// What sampling gives, and what goes into the scene, never has kNoKey.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/math/rigtform.h"

namespace kf {

using Frame = std::vector<RigTForm>;

Frame lerp(const Frame& a, const Frame& b, double alpha);

inline const RigTForm kNoKey{Vec3(std::numeric_limits<double>::quiet_NaN())};
inline bool is_key(const RigTForm& slot) { return !std::isnan(slot.t.x); }
// Whether the keyframe holds a key for every node.
bool holds_every_node(const Frame& keyframe);
// How many keys it holds.
std::size_t key_count(const Frame& keyframe);

class Keyframe {
 public:
  Keyframe() = default;
  // From a slot per node: each slot of kNoKey left out. Implicit, so a Frame is a keyframe that holds what it holds.
  Keyframe(const Frame& slots);  // NOLINT(google-explicit-constructor)
  Keyframe(Frame&& slots);       // NOLINT(google-explicit-constructor)

  // Nodes of the scene (held or not).
  std::size_t size() const { return size_; }
  bool holds_every_node() const { return keys_.size() == size_; }
  std::size_t key_count() const { return keys_.size(); }
  bool has(std::size_t node) const { return is_key((*this)[node]); }
  // Node `node`'s key, or kNoKey where the keyframe holds none.
  const RigTForm& operator[](std::size_t node) const;
  // Key i of key_count() (node order): its node and its value.
  std::size_t key_node(std::size_t i) const { return holds_every_node() ? i : nodes_[i]; }
  const RigTForm& key_value(std::size_t i) const { return keys_[i]; }
  // Every key's value, in node order (one per node where it holds every node).
  const std::vector<RigTForm>& keys() const { return keys_; }
  // Sets node `node`'s key; kNoKey takes it out.
  void set(std::size_t node, const RigTForm& value);
  // A slot per node, kNoKey where there is no key; implicitly where a Frame is read (a copy: edits and one-off
  // reads, never a sample's path).
  Frame frame() const;
  operator Frame() const { return frame(); }  // NOLINT(google-explicit-constructor)
  // The heap memory it holds.
  std::size_t bytes() const { return keys_.capacity() * sizeof(RigTForm) + nodes_.capacity() * sizeof(std::uint32_t); }

  friend bool operator==(const Keyframe& a, const Keyframe& b) {
    return a.size_ == b.size_ && a.nodes_ == b.nodes_ && a.keys_ == b.keys_;
  }

 private:
  std::size_t size_ = 0;
  std::vector<RigTForm> keys_;        // the keys held, in node order
  std::vector<std::uint32_t> nodes_;  // each key's node, where some node is left out (empty otherwise)
};

// A list's keyframes from a slot per node each, and back.
std::vector<Keyframe> keyframes_of(const std::vector<Frame>& frames);
std::vector<Frame> frames_of(const std::vector<Keyframe>& keyframes);

}  // namespace kf
