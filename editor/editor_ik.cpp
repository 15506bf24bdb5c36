// Posing by the end ('k', docs/manual.md "Posing by the end"): a left drag on a chain's end moves the end and bends
// its two-bone chain with engine/math/two_bone_ik.h, solved again from the pose at the press on every move.
#include "editor/editor.h"
#include "engine/anim/scene_frame.h"
#include "engine/math/arcball.h"
#include "engine/math/two_bone_ik.h"

namespace kf {

namespace {

// On the robot scene: a lower limb is an end; its far end in its own frame, and the upper limb that is A.
struct RobotEnd {
  const char* lower;
  const char* upper;
  Vec3 end;
};
constexpr RobotEnd kRobotEnds[] = {
    {"lower_right_arm", "upper_right_arm", {0.7, 0, 0}},
    {"lower_left_arm", "upper_left_arm", {-0.7, 0, 0}},
    {"lower_right_leg", "upper_right_leg", {0, -1, 0}},
    {"lower_left_leg", "upper_left_leg", {0, -1, 0}},
};

}  // namespace

void Editor::key_ik() {
  ik_ = !ik_;
  say(std::string("IK posing: ") +
      (ik_ ? (scene_.robots() ? "on (drag a picked lower arm or lower leg by its end; the limb bends to follow)"
                              : "on (drag a picked node by its origin; its parent and grandparent bend to follow)")
           : "off"));
}

bool Editor::ik_press() {
  const bool robots = scene_.robots();
  const char* what = robots ? "a lower arm or a lower leg" : "a node with a parent and a grandparent";
  if (!picked_) {
    say(std::string("IK: nothing picked; pick ") + what + ", whose end the drag moves");
    return false;
  }
  const std::string name = picked_->name();
  // The chain: A, B (frame indices) and the end point in B's frame (robots), or the picked node's origin C with
  // B its parent and A its grandparent (a scene of your own).
  std::optional<std::size_t> a, b, c;
  Vec3 end_in_b(0.0);
  if (robots) {
    const auto robot = robot_holding(picked_);
    for (const RobotEnd& end : kRobotEnds) {
      if (!robot || name != *robot + "_" + end.lower) continue;
      b = frame_index_of(scene_, name);
      a = frame_index_of(scene_, *robot + "_" + end.upper);
      end_in_b = end.end;
    }
  } else if (const auto picked = frame_index_of(scene_, picked_)) {
    const int parent = scene_.parents[*picked];
    const int grandparent = parent < 0 ? -1 : scene_.parents[static_cast<std::size_t>(parent)];
    if (grandparent >= 2) {  // both nodes of the file's scene (not the sky or the ground)
      c = picked;
      b = static_cast<std::size_t>(parent);
      a = static_cast<std::size_t>(grandparent);
    }
  }
  if (!a || !b) {
    say("IK: " + name + " is not the end of a two-bone chain; pick " + what);
    return false;
  }
  for (const std::size_t n : {*a, *b}) {
    if (const SgRbtNode* bad = non_uniform_above(scene_.rbt_nodes[n].get())) {
      say("IK: refused: " + bad->name() + " above " + scene_.rbt_nodes[n]->name() + " has a non-uniform scale");
      return false;
    }
  }
  IkDrag drag;
  drag.a = *a;
  drag.b = *b;
  drag.at_press = scene_frame();
  const RigTForm wa = node_world(scene_.rbt_nodes[*a].get());
  const RigTForm wb = node_world(scene_.rbt_nodes[*b].get());
  const Vec3 end = c ? node_world(scene_.rbt_nodes[*c].get()).t : wb.apply_to_point(end_in_b);
  drag.chain = {wa.t, wb.t, end, wa.r, wb.r};
  drag.pole = chain_pole(drag.chain);
  const RigTForm eye = eye_world();
  drag.x_axis = eye.r * Vec3(1, 0, 0);
  drag.y_axis = eye.r * Vec3(0, 1, 0);
  const double s = arcball_scale(drag.chain.c);
  drag.scale = s > 0.0 ? s : 0.02;  // behind the eye: section 4's scale without an arcball
  ik_drag_ = std::move(drag);
  return true;
}

void Editor::ik_move(int dx, int dy) {
  IkDrag& d = *ik_drag_;
  d.dx += dx;
  d.dy += dy;
  d.target = d.chain.c + d.scale * (static_cast<double>(d.dx) * d.x_axis + static_cast<double>(d.dy) * d.y_axis);
  // Always from the pose at the press: the pose depends only on where the mouse is.
  frame_to_scene(d.at_press, scene_.rbt_nodes);
  const TwoBonePose pose = solve_two_bone(d.chain, d.target, d.pole);
  SgRbtNode* a = scene_.rbt_nodes[d.a].get();
  SgRbtNode* b = scene_.rbt_nodes[d.b].get();
  // A's parent's world rotation from A's world and local ones at the press; B hangs from A.
  const Quat parent = d.chain.ra * inv(a->rbt().r);
  if (drag_undo_pending_) {
    push_undo();
    drag_undo_pending_ = false;
  }
  a->set_rbt(RigTForm(a->rbt().t, glm::normalize(inv(parent) * pose.ra)));
  b->set_rbt(RigTForm(b->rbt().t, glm::normalize(inv(pose.ra) * pose.rb)));
  d.line = {glm::vec3(d.chain.a), glm::vec3(d.chain.a + (pose.ra * inv(d.chain.ra)) * (d.chain.b - d.chain.a)),
            glm::vec3(pose.end)};
  constexpr double kCross = 0.08;  // half the cross's size, world units
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 half(0.0);
    half[axis] = kCross;
    d.cross[static_cast<std::size_t>(axis)] = {glm::vec3(d.target - half), glm::vec3(d.target + half)};
  }
}

void Editor::add_ik_overlay(FrameDesc& desc) {
  if (!ik_drag_ || ik_drag_->line.empty()) return;
  // Over the scene, in green: the chain's line (A, B, the end) and the target as a small three-axis cross.
  desc.lines.push_back({&ik_drag_->line, kIkColour, true});
  for (const std::vector<glm::vec3>& arm : ik_drag_->cross) desc.lines.push_back({&arm, kIkColour, true});
}

}  // namespace kf
