#include "engine/mocap/retarget.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "engine/anim/animation_file.h"
#include "engine/anim/scene_frame.h"
#include "engine/runtime/playback_clock.h"
#include "engine/scene/gltf_scene.h"

namespace kf {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw MotionFileError(path + ": " + what); }

// "a, b and c", each name quoted, at most `most` of them (then "and N more").
std::string name_list(const std::vector<std::string>& names, std::size_t most = 12) {
  std::string out;
  const std::size_t shown = std::min(names.size(), most);
  for (std::size_t i = 0; i < shown; ++i) {
    if (i > 0) out += i + 1 == shown && shown == names.size() ? " and " : ", ";
    out += "'";
    out += cut_for_message(names[i]);
    out += "'";
  }
  if (shown < names.size()) {
    out += " and ";
    out += std::to_string(names.size() - shown);
    out += " more";
  }
  return out;
}

}  // namespace

std::map<std::string, std::string> read_joint_map(const std::string& path) {
  const std::string text = read_motion_bytes(path);
  std::map<std::string, std::string> map;
  std::string twice;
  // Keys of the top object, to refuse one given twice (a JSON reader keeps only the last).
  std::set<std::string> keys;
  auto callback = [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& value) {
    if (depth == 1 && event == nlohmann::json::parse_event_t::key && value.is_string()) {
      if (!keys.insert(value.get<std::string>()).second && twice.empty()) twice = value.get<std::string>();
    }
    return true;
  };
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text, callback);
  } catch (const nlohmann::json::exception& e) {
    fail(path, std::string("not JSON: ") + e.what());
  }
  if (!json.is_object()) fail(path, "a map is a JSON object {\"BVH joint\": \"scene node\", ...}");
  if (!twice.empty()) fail(path, "joint '" + cut_for_message(twice) + "' is mapped twice");
  for (const auto& [joint, node] : json.items()) {
    if (!node.is_string())
      fail(path, "joint '" + cut_for_message(joint) + "' maps to something that is not a node name");
    map.emplace(joint, node.get<std::string>());
  }
  return map;
}

Retargeted retarget(const MotionTake& take, const Scene& scene, const RetargetOptions& options,
                    const std::string& take_path) {
  Retargeted out;
  const std::size_t nj = take.joints.size();
  const std::size_t nn = scene.rbt_nodes.size();

  // Who drives whom.
  std::vector<int> node_of_joint(nj, -1);
  std::vector<int> joint_of_node(nn, -1);
  std::vector<std::string> idle, missing;
  std::set<std::string> take_names;
  for (std::size_t j = 0; j < nj; ++j) {
    const std::string& name = take.joints[j].name;
    take_names.insert(name);
    std::string target = name;
    if (options.map) {
      const auto it = options.map->find(name);
      if (it == options.map->end()) {
        idle.push_back(name);
        continue;
      }
      target = it->second;
    }
    const std::optional<std::size_t> m = frame_index_of(scene, target);
    if (!m || *m < 2) {  // not the sky or the ground
      if (options.map) missing.push_back(target);
      else idle.push_back(name);
      continue;
    }
    if (joint_of_node[*m] >= 0)
      fail(take_path, "joints '" + cut_for_message(take.joints[static_cast<std::size_t>(joint_of_node[*m])].name) +
                          "' and '" + cut_for_message(name) + "' both drive node '" + cut_for_message(target) + "'");
    node_of_joint[j] = static_cast<int>(*m);
    joint_of_node[*m] = static_cast<int>(j);
  }
  if (options.map) {
    std::vector<std::string> unknown;
    for (const auto& [joint, node] : *options.map)
      if (take_names.count(joint) == 0) unknown.push_back(joint);
    if (!unknown.empty()) out.notes.push_back("the map names joints the take lacks: " + name_list(unknown));
  }
  if (!idle.empty()) out.notes.push_back("joints that drive no node: " + name_list(idle));
  if (!missing.empty()) out.notes.push_back("mapped names the scene lacks: " + name_list(missing));
  for (std::size_t m = 0; m < nn; ++m) {
    if (joint_of_node[m] < 0) continue;
    out.nodes.push_back(m);
    out.joints.push_back(static_cast<std::size_t>(joint_of_node[m]));
  }
  if (out.nodes.empty()) {
    std::vector<std::string> names;
    for (const MotionJoint& j : take.joints) names.push_back(j.name);
    fail(take_path,
         "no joint drives a node of the scene (joints are matched by name, or --map); its joints: " + name_list(names));
  }

  // Time: step k shows the take at k / 60 s, up to the last step not after the last frame.
  const double last = static_cast<double>(take.frames - 1) * take.frame_time * PlaybackClock::kStepsPerSecond;
  if (!(last < static_cast<double>(kMaxKeyframes - 3)))
    fail(take_path, "longer than Keyframer plays (" + std::to_string(kMaxKeyframes - 3) + " steps)");
  out.steps = static_cast<std::size_t>(std::floor(last + 1e-6)) + 1;  // a frame time read as 1/30 lands on its step
  if (out.steps > kMaxRetargetKeys / out.nodes.size())
    fail(take_path, std::to_string(out.steps) + " steps of " + std::to_string(out.nodes.size()) + " nodes: more than " +
                        std::to_string(kMaxRetargetKeys) + " keys");

  // The take's rest, turned.
  const Quat turn = quat_from_axis_angle(Vec3(0, 1, 0), options.turn_degrees);
  std::vector<RigTForm> take_rest;
  take.world(take.rest(), take_rest);
  for (RigTForm& w : take_rest) w = RigTForm(turn) * w;

  // The scene's rest: local and world rotations (rotation parts), world positions.
  const Frame rest = frame_from_scene(scene.rbt_nodes);
  std::vector<WorldPlacement> placements;
  world_placements(scene, placements);
  std::vector<Quat> scene_rest_world(nn);
  for (std::size_t m = 0; m < nn; ++m) {
    const int p = scene.parents[m];
    scene_rest_world[m] = p < 0 ? rest[m].r : scene_rest_world[static_cast<std::size_t>(p)] * rest[m].r;
  }
  auto position = [&](std::size_t m) { return Vec3(placements[m].matrix[3]); };

  // A_m: from m's rest bone direction to j's.
  std::vector<Quat> align(nn, Quat(1, 0, 0, 0));
  for (std::size_t i = 0; i < out.nodes.size(); ++i) {
    const std::size_t m = out.nodes[i], j = out.joints[i];
    std::optional<std::size_t> scene_child, take_child;
    for (std::size_t c = m + 1; c < nn && !scene_child; ++c)
      if (scene.parents[c] == static_cast<int>(m) && joint_of_node[c] >= 0) scene_child = c;
    for (std::size_t c = j + 1; c < nj && !take_child; ++c)
      if (take.joints[c].parent == static_cast<int>(j) && node_of_joint[c] >= 0) take_child = c;
    if (!scene_child || !take_child) continue;
    align[m] = shortest_rotation(position(*scene_child) - position(m), take_rest[*take_child].t - take_rest[j].t);
  }

  // The root: the node the take's first root drives moves by h times the root's displacement.
  const std::size_t root = take.root;
  const int root_node = node_of_joint.empty() ? -1 : node_of_joint[root];
  if (root_node >= 0) {
    glm::dvec3 lo, hi;
    scene_bounds(scene, lo, hi);
    const double node_height = position(static_cast<std::size_t>(root_node)).y - lo.y;
    const double root_height = take_rest[root].t.y - take.lowest_rest_y();
    if (root_height > 1e-12 && node_height > 0) {
      out.height_ratio = node_height / root_height;
    } else {
      out.notes.push_back("the take's root or its node is not above its lowest rest point: h = 1");
    }
  }

  // The root node's parent frame, for its local translation: its rest placement, unless a node above it is driven
  // (then it is posed again each step).
  bool above_driven = false;
  if (root_node >= 0)
    for (int a = scene.parents[static_cast<std::size_t>(root_node)]; a >= 0 && !above_driven;
         a = scene.parents[static_cast<std::size_t>(a)])
      above_driven = joint_of_node[static_cast<std::size_t>(a)] >= 0;

  // Each step.
  out.locals.resize(out.steps * out.nodes.size());
  std::vector<RigTForm> local, world;
  std::vector<Quat> posed(nn);
  Frame frame = rest;
  std::vector<WorldPlacement> posed_places;
  for (std::size_t k = 0; k < out.steps; ++k) {
    take.sample(static_cast<double>(k) / PlaybackClock::kStepsPerSecond, local);
    take.world(local, world);
    for (RigTForm& w : world) w = RigTForm(turn) * w;
    for (std::size_t m = 0; m < nn; ++m) {
      const int p = scene.parents[m];
      const Quat above = p < 0 ? Quat(1, 0, 0, 0) : posed[static_cast<std::size_t>(p)];
      const int j = joint_of_node[m];
      if (j < 0) {  // its local rest, which `frame` holds from the start
        posed[m] = above * rest[m].r;
        continue;
      }
      const std::size_t ju = static_cast<std::size_t>(j);
      const Quat d = world[ju].r * inv(take_rest[ju].r);
      posed[m] = glm::normalize(d * align[m] * scene_rest_world[m]);
      frame[m].r = glm::normalize(inv(above) * posed[m]);
    }
    if (root_node >= 0) {
      const std::size_t m = static_cast<std::size_t>(root_node);
      const Vec3 target = position(m) + out.height_ratio * (world[root].t - take_rest[root].t);
      const int p = scene.parents[m];
      if (p < 0) {
        frame[m].t = target;
      } else {
        if (above_driven) world_placements(scene, frame, posed_places);
        const glm::dmat4& parent = (above_driven ? posed_places : placements)[static_cast<std::size_t>(p)].matrix;
        frame[m].t = Vec3(glm::inverse(parent) * glm::dvec4(target, 1.0));
      }
    }
    for (std::size_t i = 0; i < out.nodes.size(); ++i) out.locals[k * out.nodes.size() + i] = frame[out.nodes[i]];
  }
  return out;
}

}  // namespace kf
