#include "engine/runtime/frame.h"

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

Frame lerp(const Frame& a, const Frame& b, double alpha) {
  Frame out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = lerp(a[i], b[i], alpha);
  return out;
}

}  // namespace kf
