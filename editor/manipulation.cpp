// Mouse manipulation (docs/manual.md, "The mouse"): which node a drag moves, about which frame, and how.
#include <cmath>

#include "editor/editor.h"
#include "engine/math/arcball.h"

namespace kf {

namespace {
constexpr double kScaleWithoutArcball = 0.02;
}

std::optional<Editor::DragFrame> Editor::drag_frame() const {
  const RigTForm eye = eye_world();
  SgRbtNode* eye_n = eye_node();
  DragFrame f;
  if (picked_ && picked_ != eye_n) {
    if (picked_ == scene_.sky.get()) return std::nullopt;  // the sky camera cannot move while a robot is the eye
    const RigTForm world = node_world(picked_);
    f.target = picked_;
    f.aux = RigTForm(world.t, eye.r);
    f.arcball_centre = world.t;
    return f;
  }
  f.target = eye_n;
  if (eye_ == kSkyView && world_sky_) {
    f.aux = RigTForm(Vec3(0.0), eye.r);
    f.arcball_centre = Vec3(0.0);
    f.invert_all = true;
  } else {
    f.aux = eye;  // T(eye's own translation) R(eye's rotation): ego motion, sky-sky included
    f.invert_rotation = true;
  }
  return f;
}

// World units per pixel at the arcball centre's depth; 0 when the centre is not in front of the eye.
double Editor::arcball_scale(const Vec3& centre_world) const {
  const Vec3 c = inv(eye_world()).apply_to_point(centre_world);
  if (c.z >= 0.0) return 0.0;
  return screen_to_eye_scale(c.z, frustum_fovy_degrees(width_, height_), height_);
}

// Turns and moves with the mouse's buttons (docs/manual.md, "The mouse"): left turns, right moves in x and y,
// middle, left+right or shift+left move in z. More buttons may join while one is held; the drag is one undo step,
// taken when it first moves something.
class Editor::ShapeDrag : public Gesture {
 public:
  ShapeDrag(Editor& editor, MouseButton button, int x, int y, bool shift) : e_(editor) {
    press_at(button, x, y, shift);
  }

  void press(MouseButton button, int x, int y, bool shift) override { press_at(button, x, y, shift); }
  void move(int x, int y) override {
    const int my = e_.height_ - 1 - y;
    const int dx = x - x_, dy = my - y_;
    x_ = x;
    y_ = my;
    if (dx != 0 || dy != 0) apply(dx, dy);
  }
  bool release(MouseButton button) override {
    held(button) = false;
    frozen_scale_.reset();  // the ball snaps back to its size on release
    return !left_ && !right_ && !middle_;
  }
  std::optional<double> held_arcball_scale() const override { return frozen_scale_; }

 private:
  bool& held(MouseButton button) {
    return button == MouseButton::left ? left_ : button == MouseButton::right ? right_ : middle_;
  }
  bool z_drag() const { return middle_ || (left_ && right_) || (left_ && shift_); }
  void press_at(MouseButton button, int x, int y, bool shift);
  void apply(int dx, int dy);

  Editor& e_;
  bool left_ = false, right_ = false, middle_ = false, shift_ = false;
  int x_ = 0, y_ = 0;                   // the last position, y up
  std::optional<double> frozen_scale_;  // during a z drag
  UndoOnce undo_;
};

void Editor::ShapeDrag::press_at(MouseButton button, int x, int y, bool shift) {
  held(button) = true;
  if (button == MouseButton::left) shift_ = shift;
  x_ = x;
  y_ = e_.height_ - 1 - y;
  frozen_scale_.reset();
  if (z_drag()) {
    if (auto f = e_.drag_frame(); f && f->arcball_centre) frozen_scale_ = e_.arcball_scale(*f->arcball_centre);
  }
  if (auto f = e_.drag_frame(); !f) {
    e_.say("drag: the sky camera cannot be moved while the eye is " + e_.eye_name());
  } else if (const SgRbtNode* bad = e_.non_uniform_above(f->target)) {
    const Vec3& s = bad->scale();
    const bool zero = s.x == 0 || s.y == 0 || s.z == 0;
    e_.say("drag: refused: " + bad->name() + " above " + f->target->name() + " has a " +
           (zero ? "zero" : "non-uniform") + " scale (" + format_double(s.x) + ", " + format_double(s.y) + ", " +
           format_double(s.z) + ")" + (zero ? ": what is below it is hidden" : ""));
  }
}

void Editor::mouse_down(MouseButton button, int x, int y, bool shift) {
  // The curve panel's handles first: such a press neither picks nor turns anything.
  if (button == MouseButton::left && curve_panel_press(x, y)) return;
  if (button == MouseButton::left && dope_sheet_press(x, y)) return;  // a name or a key in the dope sheet
  if (button == MouseButton::left && picking_armed_) {
    picking_armed_ = false;
    // With bones shown, the nearest joint's dot within 6 pixels first; then the id pass.
    picked_ = bone_at(x, y);
    if (!picked_) {
      std::uint32_t id = 0;
      if (renderer_) id = renderer_->pick(frame_desc(), x, y);
      picked_ = const_cast<SgRbtNode*>(picked_node(scene_, draws_, id));
    }
    say(picked_ ? "picked " + picked_->name() : std::string("picked nothing"));
    return;
  }
  if (clock_.playing()) {
    say("drag: refused while playback is running (press y to stop)");
    return;
  }
  if (gesture_) return gesture_->press(button, x, y, shift);
  // IK posing: a plain left drag moves the picked end (other drags act as before).
  if (ik_.on && button == MouseButton::left && !shift) {
    (void)ik_press(x, y);  // not an end: the drag moves nothing
    return;
  }
  gesture_ = std::make_unique<ShapeDrag>(*this, button, x, y, shift);
}

void Editor::mouse_up(MouseButton button, int x, int y) {
  (void)x;
  (void)y;
  if (gesture_ && gesture_->release(button)) gesture_.reset();
}

void Editor::mouse_move(int x, int y) {
  if (gesture_) gesture_->move(x, y);
}

const SgRbtNode* Editor::non_uniform_above(const SgRbtNode* node) const {
  const int p = scene_.parents[*frame_index_of(scene_, node)];
  return p < 0 ? nullptr : world_placement(scene_, static_cast<std::size_t>(p)).non_uniform;
}

void Editor::ShapeDrag::apply(int dx, int dy) {
  const auto f = e_.drag_frame();
  if (!f || e_.non_uniform_above(f->target)) return;
  const bool z = z_drag();
  const bool rotate = left_ && !z;
  const bool translate_xy = right_ && !left_;
  const int width = e_.width_, height = e_.height_;

  double scale = kScaleWithoutArcball;
  std::optional<glm::dvec2> centre_screen;
  if (f->arcball_centre) {
    const Vec3 c = inv(e_.eye_world()).apply_to_point(*f->arcball_centre);
    const double s = frozen_scale_ ? *frozen_scale_ : e_.arcball_scale(*f->arcball_centre);
    if (s > 0.0) scale = s;
    centre_screen = eye_to_screen(c, frustum_fovy_degrees(width, height), width, height);
  }

  RigTForm m;
  if (rotate) {
    if (f->arcball_centre) {
      if (centre_screen) {
        const glm::dvec2 p1(x_, y_), p0(x_ - dx, y_ - dy);
        m = RigTForm(arcball_rotation(*centre_screen, arcball_screen_radius(width, height), p0, p1));
      }  // behind the eye: the identity
    } else {
      m = RigTForm(quat_from_axis_angle(Vec3(1, 0, 0), -dy) * quat_from_axis_angle(Vec3(0, 1, 0), dx));
    }
  } else if (translate_xy) {
    m = RigTForm(Vec3(dx, dy, 0) * scale);
  } else if (z) {
    m = RigTForm(Vec3(0, 0, -dy) * scale);
  } else {
    return;
  }
  if (f->invert_all) m = inv(m);
  if (f->invert_rotation) m.r = inv(m.r);

  // In the parent's frame with its uniform scale taken out (docs/manual.md, "A scene of your own"): the node's
  // offset is stretched by that scale in the world, so the motion acts on the stretched offset and is undone after.
  const Scene& scene = e_.scene_;
  const int p = scene.parents[*frame_index_of(scene, f->target)];
  const WorldPlacement parent = p < 0 ? WorldPlacement{} : world_placement(scene, static_cast<std::size_t>(p));
  const RigTForm as = inv(parent.rigid) * f->aux;
  RigTForm local = f->target->rbt();
  if (parent.scale != 1.0) local.t *= parent.scale;
  RigTForm l = as * m * inv(as) * local;
  if (parent.scale != 1.0) l.t /= parent.scale;
  l.r = glm::normalize(l.r);
  undo_.take([&] { e_.push_undo(); });
  f->target->set_rbt(l);
}

}  // namespace kf
