#pragma once
// A Frame: one RigTForm per RBT node of the scene, in pre-order (engine/anim/scene_frame.h moves one between a
// scene and a Frame).
//
// A keyframe is a Frame too, and may leave nodes out (docs/manual.md, "Keys of one node at a time"): the slot of a
// node it holds no key for is kNoKey, whose translation is NaN. No pose a person makes has one (every RBT is
// finite), so the slot says "no key" without a second array, and a list whose keyframes hold every node is laid out,
// copied, undone and sampled exactly as before. Only a keyframe list's frames hold kNoKey; what sampling gives, and
// what goes into the scene, never does.
#include <cmath>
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

}  // namespace kf
