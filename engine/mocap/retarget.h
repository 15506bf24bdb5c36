#pragma once
// Motion capture onto a scene's nodes (docs/manual.md, "Motion capture"). For a joint j that drives node m, with
// world rotations W and both sides' rests: D_j = W_j inv(W_j rest) is the joint's world turn from its rest, A_m
// the shortest rotation taking m's rest bone direction to j's (from the joint's world origin to its first mapped
// child's), and m's world rotation is D_j A_m W_m rest; nodes nothing drives keep their local rest rotations, and
// local rotations follow top-down. The node the take's root drives also moves: its rest position plus h times the
// root's displacement, h the ratio of the two sides' rest heights (node above the scene's lowest rest point, root
// above the take's lowest joint or end site). Step k (60 a second) shows the take at k / 60 s.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/mocap/motion_take.h"
#include "engine/scene/scene.h"

namespace kf {

struct RetargetOptions {
  // BVH joint -> scene node; nothing: each joint drives the node of its own name.
  std::optional<std::map<std::string, std::string>> map;
  double turn_degrees = 0;  // the whole take turned about +y first
};

struct Retargeted {
  std::vector<std::size_t> nodes;   // the frame indices of the driven nodes, in frame order
  std::vector<std::size_t> joints;  // for each, the joint that drives it
  std::size_t steps = 0;            // steps 0 .. steps - 1
  std::vector<RigTForm> locals;     // steps x nodes.size(), step by step: each driven node's local RBT
  double height_ratio = 1.0;        // h
  std::vector<std::string> notes;   // one line each: joints that drive nothing, names the scene lacks

  const RigTForm& local(std::size_t step, std::size_t driven) const { return locals[step * nodes.size() + driven]; }
};

// The most keys (steps x driven nodes) a take may give, so a hostile file cannot exhaust memory.
inline constexpr std::size_t kMaxRetargetKeys = 20'000'000;

// Throws MotionFileError naming `take_path` when no joint drives a node, two joints drive one node, or the take is
// longer than Keyframer plays.
Retargeted retarget(const MotionTake& take, const Scene& scene, const RetargetOptions& options,
                    const std::string& take_path);

// A map file: a JSON object {"BVH joint": "scene node", ...}. Throws MotionFileError: "PATH: problem".
std::map<std::string, std::string> read_joint_map(const std::string& path);

}  // namespace kf
