#include "engine/anim/scene_frame.h"

#include <stdexcept>

namespace kf {

Frame frame_from_scene(const std::vector<std::shared_ptr<SgRbtNode>>& nodes) {
  Frame frame;
  frame.reserve(nodes.size());
  for (const auto& node : nodes) frame.push_back(node->rbt());
  return frame;
}

void frame_to_scene(std::span<const RigTForm> frame, const std::vector<std::shared_ptr<SgRbtNode>>& nodes) {
  if (frame.size() != nodes.size()) throw std::logic_error("frame_to_scene: frame and scene differ in size");
  for (std::size_t i = 0; i < nodes.size(); ++i) nodes[i]->set_rbt(frame[i]);
}

Rig rig_of(const Scene& scene) {
  Rig rig{scene.parents, {}};
  rig.scales.reserve(scene.rbt_nodes.size());
  for (const auto& node : scene.rbt_nodes) rig.scales.push_back(node->scale());
  return rig;
}

}  // namespace kf
