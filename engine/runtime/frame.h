#pragma once
// A Frame: one RigTForm per RBT node of the scene, in pre-order.
#include <memory>
#include <span>
#include <vector>

#include "engine/math/rigtform.h"
#include "engine/scene/scene_graph.h"

namespace kf {

using Frame = std::vector<RigTForm>;

Frame frame_from_scene(const std::vector<std::shared_ptr<SgRbtNode>>& nodes);
// The frame must have one RBT per node.
void frame_to_scene(std::span<const RigTForm> frame, const std::vector<std::shared_ptr<SgRbtNode>>& nodes);

Frame lerp(const Frame& a, const Frame& b, double alpha);

}  // namespace kf
