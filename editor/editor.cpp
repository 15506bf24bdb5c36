// The Editor's keys, view and frame: the key table and the rules of the keys that edit the list one frame at a time.
// Undo lives in editor_undo.cpp, timing and playback in editor_timing.cpp, files in editor_files.cpp, poses in
// editor_poses.cpp, seeing motion (onion skins, trails, playback modes and ranges, the stepped playhead) in
// editor_motion.cpp.
#include "editor/editor.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "editor/display_names.h"
#include "engine/anim/scene_frame.h"
#include "engine/image/image.h"
#include "engine/math/arcball.h"

namespace kf {

Editor::Editor(EditorOptions options, std::ostream& out, FrameRenderer* renderer)
    : options_(std::move(options)),
      out_(out),
      renderer_(renderer),
      scene_(load_scene(options_.scene_path)),
      width_(options_.width),
      height_(options_.height) {
  find_bone_joints();
}

void Editor::say(const std::string& line) { out_ << line << '\n' << std::flush; }

std::string Editor::eye_name() const { return eye_ == kSkyView ? std::string("sky camera") : view_name(scene_, eye_); }

const std::vector<KeyBinding>& Editor::key_table() {
  using G = KeyGroup;
  static const std::vector<KeyBinding> table = {
      {"v", true, &Editor::key_view, "view (whose eye)", G::view},
      {"f", true, &Editor::key_shading, "shading", G::view},
      {"p", false, &Editor::key_pick, "pick", G::posing},
      {"m", false, &Editor::key_sky_frame, "world-sky/sky-sky", G::posing},
      {"a", false, &Editor::key_arcball, "arcball", G::posing},
      {"space", false, &Editor::key_copy_to_scene, "copy keyframe to scene", G::keyframes},
      {"u", false, &Editor::key_update, "update", G::keyframes},
      {"n", false, &Editor::key_new, "new", G::keyframes},
      {"d", false, &Editor::key_delete, "delete", G::keyframes},
      {"K", false, &Editor::key_key, "key picked node", G::keyframes},
      {"D", false, &Editor::key_unkey, "unkey picked node", G::keyframes},
      {"r", true, &Editor::key_dope_sheet, "dope sheet", G::keyframes},
      {">", false, &Editor::key_next, "next", G::keyframes},
      {"<", false, &Editor::key_previous, "previous", G::keyframes},
      {"i", false, &Editor::key_read, "read", G::files},
      {"w", false, &Editor::key_write, "write", G::files},
      {"y", true, &Editor::key_play, "play/stop", G::playback},
      {"+", true, &Editor::key_faster, "faster", G::timing},
      {"-", true, &Editor::key_slower, "slower", G::timing},
      {"}", false, &Editor::key_lengthen, "segment +10 steps", G::timing},
      {"{", false, &Editor::key_shorten, "segment -10 steps", G::timing},
      {"e", false, &Editor::key_ease, "segment ease", G::timing},
      {"c", false, &Editor::key_interpolation, "linear/Catmull-Rom", G::timing},
      {"g", true, &Editor::key_curve_panel, "curve panel", G::timing},
      {"x", false, &Editor::key_mirror, "mirror pose", G::posing},
      {"k", false, &Editor::key_ik, "IK posing", G::posing},
      {"b", true, &Editor::key_bones, "bones", G::view},
      {"o", true, &Editor::key_onion, "onion skins", G::view},
      {"t", true, &Editor::key_trail, "motion trail", G::view},
      {"l", true, &Editor::key_mode, "once/loop/ping-pong", G::playback},
      {"[", false, &Editor::key_range_start, "range start", G::playback},
      {"]", false, &Editor::key_range_end, "range end", G::playback},
      {",", false, &Editor::key_step_back, "step back", G::playback},
      {".", false, &Editor::key_step_forward, "step forward", G::playback},
      {"ctrl+c", true, &Editor::key_copy_pose, "copy pose", G::posing},
      {"ctrl+v", false, &Editor::key_paste_pose, "paste pose", G::posing},
      {"ctrl+z", false, &Editor::undo, "undo", G::keyframes, "undo/redo"},
      {"ctrl+shift+z", false, &Editor::redo, "redo", G::keyframes, "undo/redo"},
      {"ctrl+y", false, &Editor::redo, "", G::keyframes, "undo/redo"},
      {"s", true, &Editor::key_screenshot, "screenshot", G::files},
      {"f12", true, &Editor::key_frame_capture, "RenderDoc capture", G::files},
      {"h", true, &Editor::key_help, "help", G::view},
      {"esc", true, &Editor::key_escape, "quit", G::files},
  };
  return table;
}

const std::vector<std::string>& named_keys() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const KeyBinding& b : Editor::key_table()) {
      std::string name = b.key;
      for (const char* modifier : {"ctrl+", "shift+"}) {
        if (name.rfind(modifier, 0) == 0) name = name.substr(std::char_traits<char>::length(modifier));
      }
      if (name.size() > 1 && std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
    }
    return out;
  }();
  return names;
}

const KeyBinding* binding_named(const std::string& name) {
  for (const KeyBinding& b : Editor::key_table()) {
    if (name == b.key) return &b;
  }
  return nullptr;
}

namespace {

// An upper-case letter with ctrl is that letter shifted (GLFW and scripts may report either).
std::string ctrl_key(const KeyPress& press, bool& shift) {
  std::string key = press.key;
  shift = press.shift;
  if (key.size() == 1 && key[0] >= 'A' && key[0] <= 'Z') {
    key[0] = static_cast<char>(key[0] - 'A' + 'a');
    shift = true;
  }
  return key;
}

}  // namespace

std::string key_name(const KeyPress& press) {
  if (!press.ctrl) return press.key;
  bool shift = false;
  const std::string key = ctrl_key(press, shift);
  if (shift && binding_named("ctrl+shift+" + key)) return "ctrl+shift+" + key;
  return "ctrl+" + key;
}

const char* key_group_name(KeyGroup group) {
  switch (group) {
    case KeyGroup::view: return "view";
    case KeyGroup::posing: return "posing";
    case KeyGroup::keyframes: return "keyframes";
    case KeyGroup::playback: return "playback";
    case KeyGroup::timing: return "timing";
    case KeyGroup::files: return "files";
  }
  return "";
}

std::vector<HelpEntry> Editor::help_entries() {
  std::vector<HelpEntry> entries;
  for (const KeyGroup group : kKeyGroups) {
    for (const KeyBinding& b : key_table()) {
      if (b.group != group) continue;
      // A row with empty words joins the row before it.
      if (*b.help == '\0' && !entries.empty() && entries.back().group == group) {
        entries.back().keys += std::string(" / ") + b.key;
      } else {
        entries.push_back({group, b.key, b.help});
      }
    }
  }
  return entries;
}

std::string Editor::help_text() {
  // "keys: view: v view (whose eye), f shading, ...; posing: p pick, ...; mouse: ...".
  std::string s = "keys:";
  std::optional<KeyGroup> group;
  for (const HelpEntry& e : help_entries()) {
    if (e.group != group) {
      s += std::string(group ? "; " : " ") + key_group_name(e.group) + ": ";
      group = e.group;
    } else {
      s += ", ";
    }
    s += e.keys + " " + e.words;
  }
  return s + "; mouse: " + kMouseHelp;
}

std::string Editor::position_text() const {
  const auto i = keyframes_.current_index();
  if (!i) return "no keyframes";
  return "keyframe " + std::to_string(*i + 1) + " of " + std::to_string(keyframes_.size());
}

bool Editor::refuse_while_playing(const std::string& what) {
  if (!clock_.playing()) return false;
  say(what + ": refused while playback is running (press y to stop)");
  return true;
}

void Editor::show_current() {
  if (const auto i = keyframes_.current_index()) frame_to_scene(keyframe_values(*i), scene_.rbt_nodes);
}

void Editor::key(const KeyPress& k) {
  if (!k.ctrl && k.key != "esc")
    document_.quit_warned = false;  // a ctrl shortcut keeps the quit warning, as it always has
  const std::string name = key_name(k);
  const KeyBinding* b = binding_named(name);
  // A key that does nothing says so, playing or not: it is not refused, there is nothing to refuse.
  if (!b)
    return say(k.ctrl ? name + ": not a shortcut (press h for help)"
                      : "key " + name + ": not bound (press h for help)");
  if (!b->while_playing && refuse_while_playing(b->refused_as ? b->refused_as : "key " + name)) return;
  const std::uint64_t revision = keyframes_.revision();
  const bool was_playing = clock_.playing();
  (this->*b->handler)();
  // A drag that holds on to the list ends when the key changed the list or started playback under it.
  if (gesture_ && gesture_->holds_list() && (keyframes_.revision() != revision || (!was_playing && clock_.playing()))) {
    gesture_.reset();
    say("drag ended: key " + name + " changed what it was dragging");
  }
}

void Editor::key_view() {
  eye_ = (eye_ + 1) % scene_.eyes.size();
  say("view: " + eye_name());
}

void Editor::key_shading() {
  solid_ = !solid_;
  say(std::string("shading: ") + (solid_ ? "solid" : "diffuse"));
}

std::string Editor::request_frame_capture(const std::string& what) const {
  if (frame_capture_) return frame_capture_();
  return what + ": RenderDoc captures presented frames; run the script in the window (without --headless)";
}

void Editor::key_help() {
  panels_.help = !panels_.help;
  say(help_text());
}

void Editor::key_pick() {
  picking_armed_ = true;
  say(scene_.robots() ? "picking: click a part of a robot to pick it" : "picking: click a part to pick it");
}

void Editor::key_arcball() {
  show_arcball_ = !show_arcball_;
  say(std::string("arcball: ") + (show_arcball_ ? "shown" : "hidden"));
}

void Editor::key_sky_frame() {
  world_sky_ = !world_sky_;
  say(std::string("sky camera moves about: ") + (world_sky_ ? "world-sky frame" : "sky-sky frame"));
}

void Editor::key_interpolation() {
  push_undo();
  interpolation_ = interpolation_ == Interpolation::linear ? Interpolation::catmull_rom : Interpolation::linear;
  document_.dirty = true;
  say(std::string("interpolation: ") + interpolation_display_name(interpolation_));
}

void Editor::key_copy_to_scene() {
  if (keyframes_.empty()) return say("space: no keyframes to copy to the scene");
  push_undo();
  show_current();
  say("copied " + position_text() + " to the scene");
}

void Editor::key_update() {
  if (const auto i = keyframes_.current_index()) {
    push_undo({ListEdit::Kind::overwrite, *i, {keyframes_.at(*i)}});
  } else {
    push_undo({ListEdit::Kind::erase, 0, {}});
  }
  if (keyframes_.update_current(scene_frame())) {
    document_.dirty = true;
    return say("u: the list was empty, so a new keyframe was made: " + position_text());
  }
  document_.dirty = true;
  say("updated " + position_text() + " from the scene");
}

void Editor::key_advance(bool forward) {
  if (keyframes_.empty()) return say(std::string(forward ? ">" : "<") + ": no keyframes");
  UndoStep before = step_before({});
  if (!(forward ? keyframes_.advance() : keyframes_.retreat())) {
    return say(forward ? ">: already at the last keyframe" : "<: already at the first keyframe");
  }
  push_step(std::move(before));
  show_current();
  say("now at " + position_text());
}

void Editor::key_delete() {
  if (keyframes_.empty()) return say("d: no keyframes to delete");
  const std::size_t index = *keyframes_.current_index();
  push_undo({ListEdit::Kind::insert, index, {keyframes_.at(index)}, {keyframes_.timing_at(index)}});
  keyframes_.delete_current();
  document_.dirty = true;
  show_current();
  say("deleted; " + (keyframes_.empty() ? std::string("the list is empty") : "now at " + position_text()));
}

void Editor::key_new() {
  push_undo({ListEdit::Kind::erase, keyframes_.empty() ? 0 : *keyframes_.current_index() + 1, {}});
  keyframes_.insert_after_current(scene_frame());
  document_.dirty = true;
  say("new " + position_text());
}

void Editor::key_escape() {
  if (document_.dirty && !document_.quit_warned) {
    document_.quit_warned = true;
    return say("unsaved changes: press esc again to quit without writing, or w to write " + write_path());
  }
  quit_ = true;
  remove_autosave();  // a clean quit: what was not written was given up with the second esc
  say("quit");
}

void Editor::key_screenshot() {
  if (!renderer_) return say("s: no renderer, no screenshot");
  std::string name;
  for (int i = 1;; ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "screenshot_%04d.png", i);
    if (!std::filesystem::exists(buf)) {
      name = buf;
      break;
    }
  }
  try {
    write_png(name, renderer_->render(frame_desc()));
  } catch (const DeviceError&) {
    throw;  // a lost device is the app's to handle
  } catch (const std::runtime_error& e) {
    return say(std::string("s: ") + e.what());
  }
  say("screenshot written to " + name);
}

void Editor::select_keyframe(std::size_t index) {
  if (refuse_while_playing("timeline")) return;
  if (index >= keyframes_.size() || keyframes_.current_index() == index) return;
  push_undo();
  keyframes_.set_current_index(index);
  show_current();
  say("now at " + position_text());
}

bool Editor::scrub(double t) {
  if (clock_.playing() || keyframes_.size() < 4) return false;
  if (!keyframes_.has_gaps()) {
    // A list whose keyframes hold every node: the pose at t is made of the (at most) four keyframes around it, so
    // the snapshot of just those gives it, bit for bit, whatever the list's length (a step after an edit costs
    // what the edit changed, not the list).
    const double last = static_cast<double>(keyframes_.size()) - 3.0;  // n - 1
    if (!(t > 0.0)) t = 0.0;
    if (t > last) t = last;
    const auto first = static_cast<std::size_t>(std::min(std::floor(t), last - 1.0));  // keyframe number first - 1
    const auto begin = keyframes_.frames().begin() + static_cast<std::ptrdiff_t>(first);
    const AnimationSnapshot around(std::vector<Keyframe>(begin, begin + 4), interpolation_);
    sampled_.resize(around.nodes());
    around.sample(t - static_cast<double>(first), sampled_);
    frame_to_scene(sampled_, scene_.rbt_nodes);
    return true;
  }
  // A drag along the strip scrubs on every mouse move: take the snapshot once per change of the list.
  pose_scene_at(list_snapshot(), timing(), t);
  return true;
}

std::string Editor::status_line() const {
  std::string target;
  if (const auto f = drag_frame(); !f) {
    target = "nothing (the sky camera is fixed from a robot)";
  } else if (picked_ && f->target == picked_) {
    target = picked_->name() + " about its arcball";
  } else if (eye_ == kSkyView) {
    target = world_sky_ ? "sky camera, world-sky frame" : "sky camera, sky-sky frame";
  } else {
    target = eye_name() + " (ego motion)";
  }
  std::string s = "eye: " + eye_name() + " | moves: " + target;
  if (picking_armed_) s += " | picking: click a part";
  if (ik_.on) s += " | IK";
  s += clock_.playing() ? " | playing t = " + format_double(std::round(playback_t() * 1000) / 1000) : " | stopped";
  if (clock_.playing() || motion_.mode != PlaybackMode::once)
    s += std::string(" | ") + playback_mode_display_name(motion_.mode);
  if (clock_.playing()) s += " | step " + std::to_string(playback_count());
  s += " | S = " + std::to_string(clock_.steps_per_segment()) + " | " + interpolation_display_name(interpolation_);
  s += " | " + position_text();
  if (document_.dirty) s += " | unsaved changes";
  return s;
}

void Editor::resize(int width, int height) {
  width_ = width;
  height_ = height;
  if (renderer_) renderer_->resize(width, height);
}

SgRbtNode* Editor::eye_node() const { return kf::eye_node(scene_, eye_); }

RigTForm Editor::eye_world() const { return node_world(eye_node()); }

RigTForm Editor::node_world(const SgRbtNode* node) const {
  return world_placement(scene_, *frame_index_of(scene_, node)).rigid;
}

FrameDesc Editor::frame_desc() {
  collect_scene_draws(scene_, draws_);
  FrameDesc desc;
  describe_draws(draws_, scene_, desc);
  desc.view = rigtform_to_matrix(inv(eye_world()));
  desc.solid = solid_;
  add_motion(desc);
  if (gesture_) gesture_->add_overlay(desc);
  add_bones_overlay(desc);
  if (show_arcball_) {
    if (const auto frame = drag_frame(); frame && frame->arcball_centre) {
      const std::optional<double> held = gesture_ ? gesture_->held_arcball_scale() : std::nullopt;
      const double scale = held ? *held : arcball_scale(*frame->arcball_centre);
      if (scale > 0) {
        const double radius = arcball_screen_radius(width_, height_) * scale;
        desc.arcball = rigtform_to_matrix(frame->aux) * glm::scale(glm::dmat4(1.0), glm::dvec3(radius));
      }
    }
  }
  return desc;
}

}  // namespace kf
