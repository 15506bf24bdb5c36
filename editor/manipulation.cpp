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

void Editor::mouse_down(MouseButton button, int x, int y, bool shift) {
  const int my = height_ - 1 - y;
  // The curve panel's handles first: such a press neither picks nor turns anything.
  if (button == MouseButton::left && curve_panel_press(x, y)) return;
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
  const bool was_dragging = left_ || right_ || middle_;
  // IK posing: a plain left drag moves the picked end (other drags act as before).
  if (ik_ && button == MouseButton::left && !was_dragging && !shift) {
    if (!ik_press()) return;  // not an end: the drag moves nothing
    mouse_x_ = x;
    mouse_y_ = my;
    left_ = true;
    dragging_ = true;
    drag_undo_pending_ = true;
    return;
  }
  if (button == MouseButton::left) left_ = true;
  if (button == MouseButton::right) right_ = true;
  if (button == MouseButton::middle) middle_ = true;
  if (button == MouseButton::left) shift_drag_ = shift;
  mouse_x_ = x;
  mouse_y_ = my;
  if (!was_dragging) {
    // The undo step is taken when the drag first moves something: a press without motion leaves no step.
    drag_undo_pending_ = true;
    dragging_ = true;
  }
  const bool z_drag = middle_ || (left_ && right_) || (left_ && shift_drag_);
  frozen_scale_.reset();
  if (z_drag) {
    if (auto f = drag_frame(); f && f->arcball_centre) frozen_scale_ = arcball_scale(*f->arcball_centre);
  }
  if (auto f = drag_frame(); !f) {
    say("drag: the sky camera cannot be moved while the eye is " + eye_name());
  } else if (const SgRbtNode* bad = non_uniform_above(f->target)) {
    const Vec3& s = bad->scale();
    say("drag: refused: " + bad->name() + " above " + f->target->name() + " has a non-uniform scale (" +
        format_double(s.x) + ", " + format_double(s.y) + ", " + format_double(s.z) + ")");
  }
}

void Editor::mouse_up(MouseButton button, int x, int y) {
  (void)x;
  (void)y;
  if (button == MouseButton::left && ik_drag_) ik_drag_.reset();
  if (button == MouseButton::left && grabbed_handle_) {
    grabbed_handle_.reset();
    if (curve_undo_taken_) say(segment_text(grabbed_segment_));
    return;
  }
  if (button == MouseButton::left) left_ = false;
  if (button == MouseButton::right) right_ = false;
  if (button == MouseButton::middle) middle_ = false;
  if (!left_ && !right_ && !middle_) {
    dragging_ = false;
    shift_drag_ = false;
    drag_undo_pending_ = false;
  }
  frozen_scale_.reset();  // the ball snaps back to its size on release
}

void Editor::mouse_move(int x, int y) {
  if (grabbed_handle_) return drag_curve_handle(x, y);
  const int my = height_ - 1 - y;
  const int dx = x - mouse_x_, dy = my - mouse_y_;
  mouse_x_ = x;
  mouse_y_ = my;
  if (!dragging_ || (dx == 0 && dy == 0)) return;
  if (ik_drag_) return ik_move(dx, dy);
  apply_drag(dx, dy);
}

const SgRbtNode* Editor::non_uniform_above(const SgRbtNode* node) const {
  const int p = scene_.parents[*frame_index_of(scene_, node)];
  return p < 0 ? nullptr : world_placement(scene_, static_cast<std::size_t>(p)).non_uniform;
}

void Editor::apply_drag(int dx, int dy) {
  const auto f = drag_frame();
  if (!f || non_uniform_above(f->target)) return;
  const bool z_drag = middle_ || (left_ && right_) || (left_ && shift_drag_);
  const bool rotate = left_ && !z_drag;
  const bool translate_xy = right_ && !left_;

  double scale = kScaleWithoutArcball;
  std::optional<glm::dvec2> centre_screen;
  if (f->arcball_centre) {
    const Vec3 c = inv(eye_world()).apply_to_point(*f->arcball_centre);
    const double s = frozen_scale_ ? *frozen_scale_ : arcball_scale(*f->arcball_centre);
    if (s > 0.0) scale = s;
    centre_screen = eye_to_screen(c, frustum_fovy_degrees(width_, height_), width_, height_);
  }

  RigTForm m;
  if (rotate) {
    if (f->arcball_centre) {
      if (centre_screen) {
        const glm::dvec2 p1(mouse_x_, mouse_y_), p0(mouse_x_ - dx, mouse_y_ - dy);
        m = RigTForm(arcball_rotation(*centre_screen, arcball_screen_radius(width_, height_), p0, p1));
      }  // behind the eye: the identity
    } else {
      m = RigTForm(quat_from_axis_angle(Vec3(1, 0, 0), -dy) * quat_from_axis_angle(Vec3(0, 1, 0), dx));
    }
  } else if (translate_xy) {
    m = RigTForm(Vec3(dx, dy, 0) * scale);
  } else if (z_drag) {
    m = RigTForm(Vec3(0, 0, -dy) * scale);
  } else {
    return;
  }
  if (f->invert_all) m = inv(m);
  if (f->invert_rotation) m.r = inv(m.r);

  // In the parent's frame with its uniform scale taken out (docs/manual.md, "A scene of your own"): the node's
  // offset is stretched by that scale in the world, so the motion acts on the stretched offset and is undone after.
  const int p = scene_.parents[*frame_index_of(scene_, f->target)];
  const WorldPlacement parent = p < 0 ? WorldPlacement{} : world_placement(scene_, static_cast<std::size_t>(p));
  const RigTForm as = inv(parent.rigid) * f->aux;
  RigTForm local = f->target->rbt();
  if (parent.scale != 1.0) local.t *= parent.scale;
  RigTForm l = as * m * inv(as) * local;
  if (parent.scale != 1.0) l.t /= parent.scale;
  l.r = glm::normalize(l.r);
  if (drag_undo_pending_) {
    push_undo();
    drag_undo_pending_ = false;
  }
  f->target->set_rbt(l);
}

}  // namespace kf
