#include "engine/anim/motion.h"

#include <glm/gtc/matrix_transform.hpp>

#include "engine/anim/scene_frame.h"
#include "engine/runtime/sampler.h"

namespace kf {

GhostPoser::GhostPoser(const Scene& scene) : scene_(scene.clone()) {}

void GhostPoser::append(const Frame& frame, const glm::dvec3& tint, std::vector<DrawItem>& out,
                        std::vector<MeshDraw>& meshes, std::vector<glm::mat4>& joint_matrices) {
  frame_to_scene(frame, scene_.rbt_nodes);
  collect_scene_draws(scene_, scratch_);
  for (DrawItem item : scratch_.items) {
    if (item.owner == nullptr || item.owner == scene_.ground.get() || item.owner == scene_.sky.get()) continue;
    item.colour = tint;
    item.pick_id = 0;
    item.owner = nullptr;  // the ghost scene's nodes are nobody's to edit
    out.push_back(item);
  }
  const auto base = static_cast<std::uint32_t>(joint_matrices.size());
  joint_matrices.insert(joint_matrices.end(), scratch_.joint_matrices.begin(), scratch_.joint_matrices.end());
  for (MeshDraw draw : scratch_.meshes) {
    draw.joint_base += base;
    draw.pick_base = 0;
    draw.tint = glm::vec4(glm::vec3(tint), 1.0f);
    draw.ghost = true;
    meshes.push_back(draw);
  }
}

glm::dvec3 world_origin(const Frame& frame, const Scene& scene, std::size_t index) {
  // Up the chain: a point in node a's frame is t_a + r_a (s_a * x) in its parent's (T R S, as glTF has it).
  Vec3 x = frame.at(index).t;
  for (int p = scene.parents.at(index); p >= 0; p = scene.parents.at(static_cast<std::size_t>(p))) {
    const auto a = static_cast<std::size_t>(p);
    x = frame.at(a).t + frame.at(a).r * (scene.rbt_nodes[a]->scale() * x);
  }
  return x;
}

std::vector<MotionTrail> motion_trails(const AnimationSnapshot& snapshot, const SegmentTiming& timing, KeyRange range,
                                       const std::vector<std::size_t>& nodes, const Scene& scene, bool own_keys) {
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
    for (MotionTrail& trail : trails) trail.points.emplace_back(world_origin(frame, scene, trail.node));
  }
  for (int j = 0; j < snapshot.n(); ++j) {
    const Frame key = snapshot.keyframe(j);
    for (MotionTrail& trail : trails) {
      if (!own_keys || snapshot.has_key(j, trail.node)) trail.keys.push_back(world_origin(key, scene, trail.node));
    }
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

}  // namespace kf
