#pragma once
// Between a scene graph and the runtime's plain data: a Frame read from or written to the scene's RBT nodes, and
// the Rig (parents, file scales) that LocalToWorld takes a pose's world matrices down. The runtime knows no scene
// graph; this is where they meet.
#include <memory>
#include <span>
#include <vector>

#include "engine/runtime/frame.h"
#include "engine/runtime/sampler.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_graph.h"

namespace kf {

Frame frame_from_scene(const std::vector<std::shared_ptr<SgRbtNode>>& nodes);
// The frame must have one RBT per node.
void frame_to_scene(std::span<const RigTForm> frame, const std::vector<std::shared_ptr<SgRbtNode>>& nodes);

// The scene's RBT nodes' parents and file scales, in frame order.
Rig rig_of(const Scene& scene);

}  // namespace kf
