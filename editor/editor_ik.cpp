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
  ik_.on = !ik_.on;
  say(std::string("IK posing: ") +
      (ik_.on ? (scene_.robots() ? "on (drag a picked lower arm or lower leg by its end; the limb bends to follow)"
                                 : "on (drag a picked node by its origin; its parent and grandparent bend to follow)")
              : "off"));
}

// An end dragged (docs/manual.md, "Posing by the end"): every move solves again from the pose at the press, so the
// pose depends only on where the mouse is; one undo step, taken by the first move.
class Editor::IkGesture : public Gesture {
 public:
  IkGesture(Editor& editor, int x, int y) : e_(editor), x_(x), y_(editor.height_ - 1 - y) {}
  void move(int x, int y) override;
  bool release(MouseButton button) override { return button == MouseButton::left; }
  void add_overlay(FrameDesc& desc) const override;
  bool holds_list() const override { return true; }

  std::size_t a = 0, b = 0;  // frame indices of A and B
  Frame at_press;
  TwoBoneChain chain;
  Vec3 pole, x_axis, y_axis, target;
  double scale = 0.0;

 private:
  Editor& e_;
  int x_, y_;                                    // the last position, y up
  int dx_ = 0, dy_ = 0;                          // since the press, pixels, y up
  std::vector<glm::vec3> line_;                  // A, B, the end: drawn while dragging
  std::array<std::vector<glm::vec3>, 3> cross_;  // the target's cross
  UndoOnce undo_;
};

bool Editor::ik_press(int x, int y) {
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
      const Vec3& s = bad->scale();
      say("IK: refused: " + bad->name() + " above " + scene_.rbt_nodes[n]->name() + " has a " +
          (s.x == 0 || s.y == 0 || s.z == 0 ? "zero scale: what is below it is hidden" : "non-uniform scale"));
      return false;
    }
  }
  auto drag = std::make_unique<IkGesture>(*this, x, y);
  IkGesture& d = *drag;
  d.a = *a;
  d.b = *b;
  d.at_press = scene_frame();
  const RigTForm wa = node_world(scene_.rbt_nodes[*a].get());
  const RigTForm wb = node_world(scene_.rbt_nodes[*b].get());
  const Vec3 end = c ? node_world(scene_.rbt_nodes[*c].get()).t : wb.apply_to_point(end_in_b);
  d.chain = {wa.t, wb.t, end, wa.r, wb.r};
  d.pole = chain_pole(d.chain);
  const RigTForm eye = eye_world();
  d.x_axis = eye.r * Vec3(1, 0, 0);
  d.y_axis = eye.r * Vec3(0, 1, 0);
  const double s = arcball_scale(d.chain.c);
  d.scale = s > 0.0 ? s : 0.02;  // behind the eye: the scale of a drag without an arcball
  gesture_ = std::move(drag);
  return true;
}

void Editor::IkGesture::move(int x, int y) {
  const int my = e_.height_ - 1 - y;
  if (x == x_ && my == y_) return;
  dx_ += x - x_;
  dy_ += my - y_;
  x_ = x;
  y_ = my;
  target = chain.c + scale * (static_cast<double>(dx_) * x_axis + static_cast<double>(dy_) * y_axis);
  // Always from the pose at the press: the pose depends only on where the mouse is.
  Scene& scene = e_.scene_;
  frame_to_scene(at_press, scene.rbt_nodes);
  const TwoBonePose pose = solve_two_bone(chain, target, pole);
  SgRbtNode* na = scene.rbt_nodes[a].get();
  SgRbtNode* nb = scene.rbt_nodes[b].get();
  // A's parent's world rotation from A's world and local ones at the press; B hangs from A.
  const Quat parent = chain.ra * inv(na->rbt().r);
  undo_.take([&] { e_.push_undo(); });
  na->set_rbt(RigTForm(na->rbt().t, glm::normalize(inv(parent) * pose.ra)));
  nb->set_rbt(RigTForm(nb->rbt().t, glm::normalize(inv(pose.ra) * pose.rb)));
  line_ = {glm::vec3(chain.a), glm::vec3(chain.a + (pose.ra * inv(chain.ra)) * (chain.b - chain.a)),
           glm::vec3(pose.end)};
  constexpr double kCross = 0.08;  // half the cross's size, world units
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 half(0.0);
    half[axis] = kCross;
    cross_[static_cast<std::size_t>(axis)] = {glm::vec3(target - half), glm::vec3(target + half)};
  }
}

void Editor::IkGesture::add_overlay(FrameDesc& desc) const {
  if (line_.empty()) return;
  // Over the scene, in green: the chain's line (A, B, the end) and the target as a small three-axis cross.
  desc.lines.push_back({&line_, kIkColour, true});
  for (const std::vector<glm::vec3>& arm : cross_) desc.lines.push_back({&arm, kIkColour, true});
}

}  // namespace kf
