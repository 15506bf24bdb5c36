#pragma once
// Seeing motion (docs/manual.md, "Seeing motion"): the robots posed as onion-skin ghosts, and motion trails, the
// world positions of chosen nodes at every playback step of a range. Both are computed here, apart from drawing,
// so the editor and keyframer-render show the same, and tests can check them without a device.
#include <cstddef>
#include <vector>

#include "engine/runtime/animation_snapshot.h"
#include "engine/runtime/frame.h"
#include "engine/runtime/playback_range.h"
#include "engine/runtime/segment_timing.h"
#include "engine/scene/robot_scene.h"

namespace kf {

// Ghost tints: the keyframe before (or the segment's start) warm, the one after cool; drawn at kGhostAlpha.
inline constexpr glm::dvec3 kOnionPreviousTint{1.0, 0.3, 0.0};
inline constexpr glm::dvec3 kOnionNextTint{0.0, 0.7, 1.0};
inline constexpr double kGhostAlpha = 0.6;
inline constexpr glm::dvec3 kTrailColour{1.0, 0.9, 0.2};
inline constexpr glm::dvec3 kTrailDotColour{1.0, 0.45, 0.0};
inline constexpr double kTrailDotRadius = 0.06;
inline constexpr glm::dvec3 kIkColour{0.2, 1.0, 0.3};  // an IK drag's chain and target

// Poses frames in a copy of a scene and lists what it draws (not the ground, not the sky) in one tint, pick id 0:
// ghosts are never picked. The shapes go into `out`; the meshes of a scene of your own into `meshes`, with the
// matrices they are skinned by appended to `joint_matrices`.
class GhostPoser {
 public:
  explicit GhostPoser(const Scene& scene);
  void append(const Frame& frame, const glm::dvec3& tint, std::vector<DrawItem>& out, std::vector<MeshDraw>& meshes,
              std::vector<glm::mat4>& joint_matrices);

 private:
  Scene scene_;
  SceneDraws scratch_;
};

// The world position of node `index`'s frame origin in `frame`, with the scene's parents and file scales.
glm::dvec3 world_origin(const Frame& frame, const Scene& scene, std::size_t index);

struct MotionTrail {
  std::size_t node = 0;           // frame index
  std::vector<glm::vec3> points;  // one per playback step of the range, first keyframe to last
  std::vector<glm::dvec3> keys;   // at keyframes 0 .. n-1 (with own_keys, those that hold a key of the node)
};
// The trails of `nodes` over `range`; `snapshot` must be playable. Costs one frame evaluation a step. With
// `own_keys` (a followed node), a trail's dots stand only at the keyframes that hold a key of its node.
std::vector<MotionTrail> motion_trails(const AnimationSnapshot& snapshot, const SegmentTiming& timing, KeyRange range,
                                       const std::vector<std::size_t>& nodes, const Scene& scene,
                                       bool own_keys = false);
// The trail dots as small spheres (not pickable), in kTrailDotColour.
void append_trail_dots(const std::vector<MotionTrail>& trails, std::vector<DrawItem>& out);

}  // namespace kf
