#include "engine/anim/pose.h"

#include <algorithm>
#include <stdexcept>

namespace kf {

RobotSlots robot_slots(const std::vector<std::string>& node_names, const std::string& robot) {
  RobotSlots slots{};
  const auto index_of = [&](const std::string& name) -> std::optional<std::size_t> {
    const auto it = std::find(node_names.begin(), node_names.end(), name);
    if (it == node_names.end()) return std::nullopt;
    return static_cast<std::size_t>(it - node_names.begin());
  };
  const auto torso = index_of(robot);
  if (!torso) throw std::invalid_argument("no node named " + robot);
  slots.torso = *torso;
  const std::string prefix = robot + "_";
  for (std::size_t i = 0; i < node_names.size(); ++i) {
    const std::string& name = node_names[i];
    if (name.rfind(prefix, 0) != 0) continue;
    slots.joints.push_back(i);
    if (const auto r = name.find("_right_"); r != std::string::npos) {
      std::string partner = name;
      partner.replace(r, 7, "_left_");
      if (const auto left = index_of(partner)) slots.mirror_pairs.emplace_back(i, *left);
    } else if (name.find("_left_") == std::string::npos) {
      slots.on_the_plane.push_back(i);
    }
  }
  return slots;
}

RigTForm reflected(const RigTForm& rbt) {
  RigTForm out = rbt;
  out.t.x = -rbt.t.x;
  out.r.y = -rbt.r.y;
  out.r.z = -rbt.r.z;
  return out;
}

void mirror_robot(Frame& frame, const RobotSlots& robot) {
  for (const auto& [right, left] : robot.mirror_pairs) {
    const RigTForm r = frame.at(right);
    frame[right] = reflected(frame.at(left));
    frame[left] = reflected(r);
  }
  for (const std::size_t i : robot.on_the_plane) frame.at(i) = reflected(frame.at(i));
}

}  // namespace kf
