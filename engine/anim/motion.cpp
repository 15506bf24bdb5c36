#include "engine/anim/motion.h"

#include <glm/gtc/matrix_transform.hpp>

#include "engine/runtime/sampler.h"

namespace kf {

GhostPoser::GhostPoser() : scene_(make_robot_scene()) {}

void GhostPoser::append(const Frame& frame, const glm::dvec3& tint, std::vector<DrawItem>& out) {
  frame_to_scene(frame, scene_.rbt_nodes);
  collect_draw_list(scene_.root, scratch_);
  for (DrawItem item : scratch_) {
    if (item.owner == nullptr || item.owner == scene_.ground.get() || item.owner == scene_.sky.get()) continue;
    item.colour = tint;
    item.pick_id = 0;
    item.owner = nullptr;  // the ghost scene's nodes are nobody's to edit
    out.push_back(item);
  }
}

std::vector<int> rbt_parents(const RobotScene& scene) {
  std::vector<int> parents;
  parents.reserve(scene.rbt_nodes.size());
  for (const auto& node : scene.rbt_nodes) {
    const SgRbtNode* parent = parent_rbt_node(scene.root, node.get());
    int index = -1;
    for (std::size_t i = 0; parent && i < scene.rbt_nodes.size(); ++i) {
      if (scene.rbt_nodes[i].get() == parent) index = static_cast<int>(i);
    }
    parents.push_back(index);
  }
  return parents;
}

glm::dvec3 world_origin(const Frame& frame, const std::vector<int>& parents, std::size_t index) {
  RigTForm world = frame.at(index);
  for (int p = parents.at(index); p >= 0; p = parents.at(static_cast<std::size_t>(p))) {
    world = frame.at(static_cast<std::size_t>(p)) * world;
  }
  return world.t;
}

std::vector<MotionTrail> motion_trails(const AnimationSnapshot& snapshot, const SegmentTiming& timing, KeyRange range,
                                       const std::vector<std::size_t>& nodes, const std::vector<int>& parents) {
  std::vector<MotionTrail> trails(nodes.size());
  if (!snapshot.playable() || timing.n() != snapshot.n()) return {};
  const RangePlayback playback(timing, range, PlaybackMode::once);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    trails[i].node = nodes[i];
    trails[i].points.reserve(static_cast<std::size_t>(playback.total() + 1));
  }
  Sampler sampler(snapshot, timing);
  Frame frame(snapshot.nodes());
  for (std::int64_t k = playback.begin(); k <= playback.end(); ++k) {
    sampler.sample_step(k, frame);
    for (MotionTrail& trail : trails) trail.points.emplace_back(world_origin(frame, parents, trail.node));
  }
  for (int j = 0; j < snapshot.n(); ++j) {
    const Frame key = snapshot.keyframe(j);
    for (MotionTrail& trail : trails) trail.keys.push_back(world_origin(key, parents, trail.node));
  }
  return trails;
}

void append_trail_dots(const std::vector<MotionTrail>& trails, std::vector<DrawItem>& out) {
  for (const MotionTrail& trail : trails) {
    for (const glm::dvec3& p : trail.keys) {
      const glm::dmat4 model = glm::scale(glm::translate(glm::dmat4(1.0), p), glm::dvec3(kTrailDotRadius));
      out.push_back({ShapeKind::sphere, model, kTrailDotColour, 0, nullptr});
    }
  }
}

std::optional<std::size_t> frame_index_of(const RobotScene& scene, const std::string& name) {
  for (std::size_t i = 0; i < scene.rbt_nodes.size(); ++i) {
    if (scene.rbt_nodes[i]->name() == name) return i;
  }
  return std::nullopt;
}

}  // namespace kf
