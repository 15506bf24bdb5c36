#pragma once
// Poses reused across robots and sides (docs/manual.md, "Reusing poses"): a robot's pose mirrored through its own
// left-right plane, and the parts of a frame that belong to one robot.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "engine/runtime/frame.h"

namespace kf {

// The frame indices of one robot: its torso (the robot's base node) and the nine joints under it.
struct RobotSlots {
  std::size_t torso;
  std::vector<std::size_t> joints;
  std::vector<std::pair<std::size_t, std::size_t>> mirror_pairs;  // (right, left) joint indices
  std::vector<std::size_t> on_the_plane;                          // joints reflected in place (the head)
};
// From the frame's node names: `robot` is the base node's name ("robot1"); its joints are named robot_JOINT.
RobotSlots robot_slots(const std::vector<std::string>& node_names, const std::string& robot);

// An RBT reflected through its parent's x = 0 plane: t -> (-tx, ty, tz), q = (w, x, y, z) -> (w, x, -y, -z).
RigTForm reflected(const RigTForm& rbt);
// Each left/right pair swaps RBTs, each reflected; joints on the plane are reflected in place; the torso stays.
// Applied twice it gives the frame back bit for bit.
void mirror_robot(Frame& frame, const RobotSlots& robot);

}  // namespace kf

#include <functional>

#include "engine/scene/scene.h"

namespace kf {

// A scene of your own (docs/manual.md, "A scene of your own"): the name of `name`'s left/right pair, where one
// marker (L / R, l / r, Left / Right, left / right, standing alone between separators . _ - space or an end) swapped
// gives a name `exists` knows (the last such marker first); nothing when it has none.
std::optional<std::string> mirror_name(const std::string& name, const std::function<bool(const std::string&)>& exists);

// `x` on a scene of your own: every node of `top`'s subtree (every node but the sky and the ground when nothing is
// picked) takes its pair's world motion from rest reflected through the top node's x = 0 plane (the world's
// when nothing is picked); the top node stays. Rest is the subtree's rest pose hung from the top node as it is now,
// so the motion counts from the top node (it is the world rest when the top node rests). Applied twice it gives the
// pose back (to rounding). Throws std::invalid_argument naming a node whose scale is not uniform on the way.
Frame mirror_by_names(const Scene& scene, const Frame& rest, const Frame& pose, std::optional<std::size_t> top);

// The frame indices of `top`'s subtree, top first (pre-order: the frame's order).
std::vector<std::size_t> subtree_of(const Scene& scene, std::size_t top);

}  // namespace kf
