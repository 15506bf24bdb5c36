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
