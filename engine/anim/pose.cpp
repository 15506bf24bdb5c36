#include "engine/anim/pose.h"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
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

namespace kf {

namespace {

bool separator(char c) { return c == '.' || c == '_' || c == '-' || c == ' '; }

glm::dmat4 matrix_of(const RigTForm& r) { return rigtform_to_matrix(r); }

RigTForm rigid_of(const glm::dmat4& m) { return RigTForm(Vec3(m[3]), glm::normalize(glm::quat_cast(glm::dmat3(m)))); }

}  // namespace

std::optional<std::string> mirror_name(const std::string& name, const std::function<bool(const std::string&)>& exists) {
  static const std::pair<const char*, const char*> kMarkers[] = {
      {"L", "R"}, {"l", "r"}, {"Left", "Right"}, {"left", "right"}};
  // The tokens between separators, from the last.
  std::vector<std::pair<std::size_t, std::size_t>> tokens;  // start, length
  std::size_t start = 0;
  for (std::size_t i = 0; i <= name.size(); ++i) {
    if (i == name.size() || separator(name[i])) {
      if (i > start) tokens.emplace_back(start, i - start);
      start = i + 1;
    }
  }
  for (auto it = tokens.rbegin(); it != tokens.rend(); ++it) {
    const std::string token = name.substr(it->first, it->second);
    for (const auto& [a, b] : kMarkers) {
      const char* other = token == a ? b : token == b ? a : nullptr;
      if (!other) continue;
      std::string pair = name;
      pair.replace(it->first, it->second, other);
      if (exists(pair)) return pair;
    }
  }
  return std::nullopt;
}

std::vector<std::size_t> subtree_of(const Scene& scene, std::size_t top) {
  std::vector<std::size_t> out{top};
  std::vector<bool> in(scene.rbt_nodes.size(), false);
  in[top] = true;
  for (std::size_t i = top + 1; i < scene.rbt_nodes.size(); ++i) {  // pre-order: a subtree is a run after its top
    const int p = scene.parents[i];
    if (p < 0 || !in[static_cast<std::size_t>(p)]) break;
    in[i] = true;
    out.push_back(i);
  }
  return out;
}

Frame mirror_by_names(const Scene& scene, const Frame& rest, const Frame& pose, std::optional<std::size_t> top) {
  std::vector<std::size_t> nodes;
  if (top) {
    nodes = subtree_of(scene, *top);
  } else {
    for (std::size_t i = 2; i < scene.rbt_nodes.size(); ++i) nodes.push_back(i);
  }
  // The rest pose of the subtree hung from the top node where it is now (the motion is measured from the top).
  Frame hung = pose;
  for (const std::size_t n : nodes) {
    if (!top || n != *top) hung[n] = rest.at(n);
  }
  std::vector<WorldPlacement> now, at_rest;
  world_placements(scene, pose, now);
  world_placements(scene, hung, at_rest);
  for (const std::size_t n : nodes) {
    if (now[n].non_uniform) {
      throw std::invalid_argument(now[n].non_uniform->name() + " has a non-uniform scale");
    }
  }
  // X: x -> -x in the top node's frame (as it is now; it does not move), else the world's.
  const glm::dmat4 frame = top ? matrix_of(now[*top].rigid) : glm::dmat4(1.0);
  const glm::dmat4 x = frame * glm::scale(glm::dmat4(1.0), glm::dvec3(-1, 1, 1)) * glm::inverse(frame);
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < scene.rbt_nodes.size(); ++i) index[scene.rbt_nodes[i]->name()] = i;
  std::vector<glm::dmat4> world(scene.rbt_nodes.size());
  for (std::size_t i = 0; i < world.size(); ++i) world[i] = matrix_of(now[i].rigid);
  for (const std::size_t n : nodes) {
    if (top && n == *top) continue;
    const std::string& name = scene.rbt_nodes[n]->name();
    const auto pair = mirror_name(name, [&](const std::string& s) {
      const auto it = index.find(s);
      return it != index.end() && std::find(nodes.begin(), nodes.end(), it->second) != nodes.end();
    });
    const std::size_t m = pair ? index.at(*pair) : n;
    // D_n = W_n inv(W_n rest); W'_m = (X D_n X) W_m rest.
    const glm::dmat4 d = matrix_of(now[n].rigid) * glm::inverse(matrix_of(at_rest[n].rigid));
    world[m] = x * d * x * matrix_of(at_rest[m].rigid);
  }
  // Each node's local RBT from the world ones, top down (parents come first in the frame), the parent's uniform
  // scale taken out of the offset.
  Frame out = pose;
  for (const std::size_t n : nodes) {
    if (top && n == *top) continue;
    const int p = scene.parents[n];
    const glm::dmat4 parent = p < 0 ? glm::dmat4(1.0) : world[static_cast<std::size_t>(p)];
    RigTForm local = rigid_of(glm::inverse(parent) * world[n]);
    const double s = p < 0 ? 1.0 : now[static_cast<std::size_t>(p)].scale;
    if (s != 1.0) local.t /= s;
    out[n] = local;
  }
  return out;
}

}  // namespace kf
