#pragma once
// A Frame: one RigTForm per RBT node of the scene, in pre-order (engine/anim/scene_frame.h moves one between a
// scene and a Frame).
#include <vector>

#include "engine/math/rigtform.h"

namespace kf {

using Frame = std::vector<RigTForm>;

Frame lerp(const Frame& a, const Frame& b, double alpha);

}  // namespace kf
