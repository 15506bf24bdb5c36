// Reusing poses: mirror (x), copy (ctrl+c) and paste (ctrl+v).
#include "editor/editor.h"

#include "engine/anim/pose.h"
#include "engine/anim/scene_frame.h"

namespace kf {

std::optional<std::string> Editor::robot_holding(const SgRbtNode* node) const {
  for (const SgRbtNode* robot : {scene_.robot1.get(), scene_.robot2.get()}) {
    for (const SgRbtNode* n = node; n; n = parent_rbt_node(scene_.root, n)) {
      if (n == robot) return robot->name();
    }
  }
  return std::nullopt;
}

void Editor::key_mirror() {
  if (!scene_.robots()) {
    // A scene of your own: by left/right names, in the picked node's frame (nothing picked: the world's).
    const auto top = picked_ ? frame_index_of(scene_, picked_) : std::nullopt;
    Frame mirrored;
    try {
      mirrored = mirror_by_names(scene_, rest_, scene_frame(), top);
    } catch (const std::invalid_argument& e) {
      return say(std::string("x: refused: ") + e.what());
    }
    push_undo();
    frame_to_scene(mirrored, scene_.rbt_nodes);
    return say("mirrored " + (picked_ ? picked_->name() + "'s subtree" : std::string("the scene")) +
               " (left and right swapped by name)");
  }
  // The robot holding the picked part; with nothing picked, the robot that is the eye.
  std::optional<std::string> robot = picked_ ? robot_holding(picked_) : std::nullopt;
  if (!robot && eye_ != kSkyView) robot = robot_holding(eye_node());
  if (!robot) return say("x: pick a part of a robot (p) or look through a robot's eye (v) to mirror it");
  push_undo();
  Frame frame = scene_frame();
  mirror_robot(frame, robot_slots(scene_.node_names(), *robot));
  frame_to_scene(frame, scene_.rbt_nodes);
  say("mirrored " + *robot + "'s pose (left and right swapped)");
}

void Editor::key_copy_pose() {
  const Frame frame = scene_frame();
  if (!scene_.robots() && picked_) {
    // A scene of your own: the picked node's subtree, by name.
    PoseClip clip;
    clip.top = picked_->name();
    for (const std::size_t i : subtree_of(scene_, *frame_index_of(scene_, picked_)))
      clip.named.emplace_back(scene_.rbt_nodes[i]->name(), frame[i]);
    const std::size_t count = clip.named.size();
    clipboard_ = std::move(clip);
    return say("copied " + picked_->name() + "'s pose (its subtree: " + std::to_string(count) + " RBTs)");
  }
  if (const auto robot = picked_ ? robot_holding(picked_) : std::nullopt) {
    PoseClip clip{robot, {}};
    for (const std::size_t i : robot_slots(scene_.node_names(), *robot).joints) clip.rbts.push_back(frame[i]);
    clipboard_ = std::move(clip);
    return say("copied " + *robot + "'s pose (its nine joints)");
  }
  clipboard_ = PoseClip{std::nullopt, frame};
  say("copied the scene's pose (all " + std::to_string(frame.size()) + " RBTs)");
}

void Editor::key_paste_pose() {
  if (!clipboard_) return say("ctrl+v: nothing copied yet (ctrl+c copies a pose)");
  Frame frame = scene_frame();
  if (clipboard_->top) {
    // Onto the nodes of the same names; the subtree's top node keeps its RBT.
    push_undo();
    std::size_t pasted = 0;
    for (const auto& [name, rbt] : clipboard_->named) {
      if (name == *clipboard_->top) continue;
      if (const auto i = frame_index_of(scene_, name)) {
        frame[*i] = rbt;
        ++pasted;
      }
    }
    frame_to_scene(frame, scene_.rbt_nodes);
    return say("pasted " + *clipboard_->top + "'s pose (" + std::to_string(pasted) + " RBTs below it)");
  }
  if (!clipboard_->robot) {
    push_undo();
    frame_to_scene(clipboard_->rbts, scene_.rbt_nodes);
    return say("pasted the scene's pose (all " + std::to_string(frame.size()) + " RBTs)");
  }
  // Onto the robot holding the picked part, or the robot the pose came from; its torso stays where it is.
  const std::string robot = (picked_ ? robot_holding(picked_) : std::nullopt).value_or(*clipboard_->robot);
  const auto joints = robot_slots(scene_.node_names(), robot).joints;
  push_undo();
  for (std::size_t k = 0; k < joints.size(); ++k) frame[joints[k]] = clipboard_->rbts.at(k);
  frame_to_scene(frame, scene_.rbt_nodes);
  say("pasted " + *clipboard_->robot + "'s pose onto " + robot);
}

}  // namespace kf
