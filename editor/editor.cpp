#include "editor/editor.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/anim/pose.h"
#include "engine/image/image.h"
#include "engine/math/arcball.h"

namespace kf {

Editor::Editor(EditorOptions options, std::ostream& out, FrameRenderer* renderer)
    : options_(std::move(options)),
      out_(out),
      renderer_(renderer),
      scene_(make_robot_scene()),
      width_(options_.width),
      height_(options_.height) {}

void Editor::say(const std::string& line) { out_ << line << '\n' << std::flush; }

std::string Editor::eye_name() const {
  switch (eye_) {
    case View::sky: return "sky camera";
    case View::robot1: return "robot1";
    case View::robot2: return "robot2";
  }
  return "?";
}

const std::vector<KeyBinding>& Editor::key_table() {
  static const std::vector<KeyBinding> table = {
      {"v", true, &Editor::key_view, "view"},
      {"f", true, &Editor::key_shading, "shading"},
      {"p", false, &Editor::key_pick, "pick"},
      {"m", false, &Editor::key_sky_frame, "world-sky/sky-sky"},
      {"a", false, &Editor::key_arcball, "arcball"},
      {"space", false, &Editor::key_copy_to_scene, "copy keyframe to scene"},
      {"u", false, &Editor::key_update, "update"},
      {"n", false, &Editor::key_new, "new"},
      {"d", false, &Editor::key_delete, "delete"},
      {">", false, &Editor::key_next, "next"},
      {"<", false, &Editor::key_previous, "previous"},
      {"i", false, &Editor::key_read, "read"},
      {"w", false, &Editor::key_write, "write"},
      {"y", true, &Editor::key_play, "play/stop"},
      {"+", true, &Editor::key_faster, "faster"},
      {"-", true, &Editor::key_slower, "slower"},
      {"}", false, &Editor::key_lengthen, "segment +10 steps"},
      {"{", false, &Editor::key_shorten, "segment -10 steps"},
      {"e", false, &Editor::key_ease, "segment ease"},
      {"c", false, &Editor::key_interpolation, "linear/Catmull-Rom"},
      {"x", false, &Editor::key_mirror, "mirror robot"},
      {"ctrl+c", true, &Editor::key_copy_pose, "copy pose"},
      {"ctrl+v", false, &Editor::key_paste_pose, "paste pose"},
      {"ctrl+z", false, &Editor::undo, "undo"},
      {"ctrl+shift+z", false, &Editor::redo, "redo"},
      {"ctrl+y", false, &Editor::redo, ""},
      {"s", true, &Editor::key_screenshot, "screenshot"},
      {"h", true, &Editor::key_help, "help"},
      {"esc", true, &Editor::key_escape, "quit"},
  };
  return table;
}

std::string Editor::help_text() {
  // "KEY words | KEY / KEY words | ...": a row with empty words joins the row before it.
  std::vector<std::pair<std::string, std::string>> entries;
  for (const KeyBinding& b : key_table()) {
    if (*b.help == '\0' && !entries.empty()) {
      entries.back().first += std::string(" / ") + b.key;
    } else {
      entries.emplace_back(b.key, b.help);
    }
  }
  std::string s = "keys:";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    s += (i ? " | " : " ") + entries[i].first + " " + entries[i].second;
  }
  return s + "; mouse: left rotate, right move x/y, middle or shift+left move z";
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

Editor::UndoStep Editor::step_before(ListEdit edit) const {
  return {std::move(edit), keyframes_.current_index(), scene_frame(), dirty_,
          interpolation_,  clock_.steps_per_segment()};
}

void Editor::push_step(UndoStep step) {
  undo_.push_back(std::move(step));
  redo_.clear();
  constexpr std::size_t kMaxUndo = 1000;
  if (undo_.size() > kMaxUndo) undo_.pop_front();
}

void Editor::push_undo(ListEdit edit) { push_step(step_before(std::move(edit))); }
void Editor::push_undo() { push_undo(ListEdit{}); }

Editor::ListEdit Editor::apply(ListEdit edit) {
  using Kind = ListEdit::Kind;
  ListEdit inverse;
  inverse.index = edit.index;
  switch (edit.kind) {
    case Kind::none: break;
    case Kind::insert:
      keyframes_.insert_at(edit.index, std::move(edit.frames.at(0)),
                           edit.timing.empty() ? KeyTiming{} : edit.timing[0]);
      inverse.kind = Kind::erase;
      break;
    case Kind::erase: {
      inverse.kind = Kind::insert;
      auto [frame, timing] = keyframes_.erase_at(edit.index);
      inverse.frames.push_back(std::move(frame));
      inverse.timing.push_back(timing);
      break;
    }
    case Kind::overwrite:
      inverse.kind = Kind::overwrite;
      inverse.frames.push_back(keyframes_.overwrite_at(edit.index, std::move(edit.frames.at(0))));
      break;
    case Kind::replace_all:
      inverse.kind = Kind::replace_all;
      keyframes_.swap_all(edit.frames, edit.timing);
      inverse.frames = std::move(edit.frames);
      inverse.timing = std::move(edit.timing);
      break;
    case Kind::retime:
      inverse.kind = Kind::retime;
      for (std::size_t k = 0; k < edit.timing.size(); ++k) {
        inverse.timing.push_back(keyframes_.set_timing(edit.index + k, edit.timing[k]));
      }
      break;
    case Kind::retime_all:
      inverse.kind = Kind::retime_all;
      keyframes_.swap_timing(edit.timing);
      inverse.timing = std::move(edit.timing);
      break;
  }
  return inverse;
}

void Editor::show_current() {
  if (const Frame* f = keyframes_.current()) frame_to_scene(*f, scene_.rbt_nodes);
}

void Editor::key(const KeyPress& k) {
  // The table's name for the press: ctrl+ and shift+ in front; shift+z is also spelt "Z".
  std::string name = k.key;
  if (k.ctrl) {
    if (name == "Z") name = "shift+z";
    if (k.shift && name == "z") name = "shift+z";  // ctrl+y is redo with or without shift
    name = "ctrl+" + name;
  } else if (name != "esc") {
    quit_warned_ = false;  // a ctrl shortcut keeps the quit warning, as it always has
  }
  for (const KeyBinding& b : key_table()) {
    if (name != b.key) continue;
    const bool undo_redo = b.handler == &Editor::undo || b.handler == &Editor::redo;
    if (!b.while_playing && refuse_while_playing(undo_redo ? "undo/redo" : "key " + name)) return;
    return (this->*b.handler)();
  }
  if (k.ctrl) {
    if (refuse_while_playing("undo/redo")) return;
    return say("ctrl+" + k.key + ": not a shortcut (press h for help)");
  }
  if (refuse_while_playing("key " + name)) return;
  say("key " + name + ": not bound (press h for help)");
}

void Editor::key_view() {
  eye_ = kViews[(static_cast<int>(eye_) + 1) % 3];
  say("view: " + eye_name());
}

void Editor::key_shading() {
  solid_ = !solid_;
  say(std::string("shading: ") + (solid_ ? "solid" : "diffuse"));
}

void Editor::key_help() {
  show_help_ = !show_help_;
  say(help_text());
}

void Editor::key_faster() {
  if (!change_every_segment(-1)) return say("steps per segment: already at the minimum of 1");
  say("steps per segment: " + std::to_string(clock_.steps_per_segment()));
}

void Editor::key_slower() {
  change_every_segment(+1);
  say("steps per segment: " + std::to_string(clock_.steps_per_segment()));
}

bool Editor::change_every_segment(int delta) {
  std::vector<KeyTiming> counts = keyframes_.timing();
  bool own_changed = false;
  for (KeyTiming& own : counts) {
    if (!own.steps) continue;
    const int s = std::clamp(*own.steps + delta, kMinStepsPerSegment, kMaxStepsPerSegment);
    own_changed = own_changed || s != *own.steps;
    own.steps = s;
  }
  const int old_s = clock_.steps_per_segment();
  const int new_s = std::clamp(old_s + delta, kMinStepsPerSegment, kMaxStepsPerSegment);
  if (new_s == old_s && !own_changed) return false;
  // Undoable: S rides in every step; the keyframes' own counts only when there are some.
  push_undo(own_changed ? ListEdit{ListEdit::Kind::retime_all, 0, {}, keyframes_.timing()} : ListEdit{});
  if (own_changed) keyframes_.swap_timing(counts);
  const std::int64_t step = clock_.step();
  clock_.set_steps_per_segment(new_s);
  if (clock_.playing()) {
    // Keep the playhead at the same place in its segment.
    const SegmentTiming now = timing();
    clock_.set_step(playback_timing_.rescaled_step(step, now));
    playback_timing_ = now;
  }
  return true;
}

std::optional<std::size_t> Editor::current_segment_start(const char* key) {
  const auto i = keyframes_.current_index();
  if (keyframes_.size() < 4) {
    say(std::string(key) + ": timing needs at least 4 keyframes (there are " + std::to_string(keyframes_.size()) + ")");
    return std::nullopt;
  }
  // List index i is keyframe i - 1; keyframes 0 .. n - 2 start a shown segment.
  if (!i || *i < 1 || *i + 3 > keyframes_.size()) {
    say(std::string(key) + ": " + position_text() + " starts no shown segment (the first and the last two do not)");
    return std::nullopt;
  }
  return i;
}

std::string Editor::segment_text(std::size_t i) const {
  const KeyTiming& own = keyframes_.timing_at(i);
  return "the segment after keyframe " + std::to_string(i + 1) + ": " +
         std::to_string(own.steps.value_or(clock_.steps_per_segment())) + " steps" + (own.steps ? "" : " (S)") +
         ", ease " + ease_name(own.ease);
}

void Editor::retime_current(int delta) {
  const auto i = current_segment_start(delta > 0 ? "}" : "{");
  if (!i) return;
  KeyTiming own = keyframes_.timing_at(*i);
  const int before = own.steps.value_or(clock_.steps_per_segment());
  const int after = std::clamp(before + delta, kMinStepsPerSegment, kMaxStepsPerSegment);
  if (after == before) return say("{: " + segment_text(*i) + "; already at the minimum of 1");
  push_undo({ListEdit::Kind::retime, *i, {}, {own}});
  own.steps = after;
  keyframes_.set_timing(*i, own);
  dirty_ = true;
  say(segment_text(*i));
}

void Editor::key_ease() {
  const auto i = current_segment_start("e");
  if (!i) return;
  KeyTiming own = keyframes_.timing_at(*i);
  push_undo({ListEdit::Kind::retime, *i, {}, {own}});
  own.ease = next_ease(own.ease);
  keyframes_.set_timing(*i, own);
  dirty_ = true;
  say(segment_text(*i));
}

bool Editor::drag_keyframe_to_step(std::size_t index, std::int64_t step) {
  if (clock_.playing() || keyframes_.size() < 4) return false;
  // Keyframe j = index - 1 moves when it has a shown segment on each side: j in 1 .. n - 2.
  if (index < 2 || index + 3 > keyframes_.size()) return false;
  const SegmentTiming now = timing();
  const int j = static_cast<int>(index) - 1;
  const std::int64_t before = now.keyframe_step(j - 1), after = now.keyframe_step(j + 1);
  step = std::clamp(step, before + 1, after - 1);
  if (step == now.keyframe_step(j) || after - before < 2) return false;
  if (!keyframe_drag_undo_taken_) {  // one undo step for the whole drag
    push_undo({ListEdit::Kind::retime, index - 1, {}, {keyframes_.timing_at(index - 1), keyframes_.timing_at(index)}});
    keyframe_drag_undo_taken_ = true;
  }
  KeyTiming left = keyframes_.timing_at(index - 1), right = keyframes_.timing_at(index);
  left.steps = static_cast<int>(step - before);
  right.steps = static_cast<int>(after - step);
  keyframes_.set_timing(index - 1, left);
  keyframes_.set_timing(index, right);
  dirty_ = true;
  return true;
}

void Editor::key_pick() {
  picking_armed_ = true;
  say("picking: click a part of a robot to pick it");
}

void Editor::key_arcball() {
  show_arcball_ = !show_arcball_;
  say(std::string("arcball: ") + (show_arcball_ ? "shown" : "hidden"));
}

void Editor::key_sky_frame() {
  world_sky_ = !world_sky_;
  say(std::string("sky camera moves about: ") + (world_sky_ ? "world-sky frame" : "sky-sky frame"));
}

std::optional<std::string> Editor::robot_holding(const SgRbtNode* node) const {
  for (const SgRbtNode* robot : {scene_.robot1.get(), scene_.robot2.get()}) {
    for (const SgRbtNode* n = node; n; n = parent_rbt_node(scene_.root, n)) {
      if (n == robot) return robot->name();
    }
  }
  return std::nullopt;
}

void Editor::key_mirror() {
  // The robot holding the picked part; with nothing picked, the robot that is the eye.
  std::optional<std::string> robot = picked_ ? robot_holding(picked_) : std::nullopt;
  if (!robot && eye_ != View::sky) robot = view_name(eye_);
  if (!robot) return say("x: pick a part of a robot (p) or look through a robot's eye (v) to mirror it");
  push_undo();
  Frame frame = scene_frame();
  mirror_robot(frame, robot_slots(scene_.node_names(), *robot));
  frame_to_scene(frame, scene_.rbt_nodes);
  say("mirrored " + *robot + "'s pose (left and right swapped)");
}

void Editor::key_copy_pose() {
  const Frame frame = scene_frame();
  if (const auto robot = picked_ ? robot_holding(picked_) : std::nullopt) {
    PoseClip clip{robot, {}};
    for (const std::size_t i : robot_slots(scene_.node_names(), *robot).joints) clip.rbts.push_back(frame[i]);
    clipboard_ = std::move(clip);
    return say("copied " + *robot + "'s pose (its nine joints)");
  }
  clipboard_ = PoseClip{std::nullopt, frame};
  say("copied the scene's pose (all 22 RBTs)");
}

void Editor::key_paste_pose() {
  if (!clipboard_) return say("ctrl+v: nothing copied yet (ctrl+c copies a pose)");
  Frame frame = scene_frame();
  if (!clipboard_->robot) {
    push_undo();
    frame_to_scene(clipboard_->rbts, scene_.rbt_nodes);
    return say("pasted the scene's pose (all 22 RBTs)");
  }
  // Onto the robot holding the picked part, or the robot the pose came from; its torso stays where it is.
  const std::string robot = (picked_ ? robot_holding(picked_) : std::nullopt).value_or(*clipboard_->robot);
  const auto joints = robot_slots(scene_.node_names(), robot).joints;
  push_undo();
  for (std::size_t k = 0; k < joints.size(); ++k) frame[joints[k]] = clipboard_->rbts.at(k);
  frame_to_scene(frame, scene_.rbt_nodes);
  say("pasted " + *clipboard_->robot + "'s pose onto " + robot);
}

void Editor::key_interpolation() {
  push_undo();
  interpolation_ = interpolation_ == Interpolation::linear ? Interpolation::catmull_rom : Interpolation::linear;
  dirty_ = true;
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
    dirty_ = true;
    return say("u: the list was empty, so a new keyframe was made: " + position_text());
  }
  dirty_ = true;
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
  dirty_ = true;
  show_current();
  say("deleted; " + (keyframes_.empty() ? std::string("the list is empty") : "now at " + position_text()));
}

void Editor::key_new() {
  push_undo({ListEdit::Kind::erase, keyframes_.empty() ? 0 : *keyframes_.current_index() + 1, {}});
  keyframes_.insert_after_current(scene_frame());
  dirty_ = true;
  say("new " + position_text());
}

bool Editor::load_animation() { return load_from(options_.animation_path, "i"); }

bool Editor::load_from(const std::string& path, const char* what) {
  Animation anim;
  try {
    anim = read_animation_file(path, scene_.node_names());
  } catch (const AnimationFileError& e) {
    say(std::string(what) + ": " + e.what() + "; nothing changed");
    return false;
  }
  // 'i' changes the whole list, so its undo step keeps the whole old list (moved, not copied).
  push_undo({ListEdit::Kind::replace_all, 0, {}, {}});
  const std::size_t count = anim.keyframes.size();
  keyframes_.swap_all(anim.keyframes, anim.timing);
  undo_.back().edit.frames = std::move(anim.keyframes);
  undo_.back().edit.timing = std::move(anim.timing);
  if (anim.steps_per_segment) clock_.set_steps_per_segment(*anim.steps_per_segment);
  interpolation_ = anim.interpolation;
  show_current();
  dirty_ = false;
  say("read " + std::to_string(count) + " keyframes from " + path +
      (keyframes_.empty() ? "" : "; now at " + position_text()));
  return true;
}

namespace {

// NAME.KIND.EXT beside `path`: the autosave and the recovery file.
std::string sibling_path(const std::string& path, const char* kind) {
  const std::filesystem::path original(path);
  std::filesystem::path p = original;
  p.replace_filename(original.stem().string() + "." + kind + original.extension().string());
  return p.string();
}

}  // namespace

Animation Editor::current_animation() const {
  Animation anim;
  anim.keyframes = keyframes_.snapshot();
  anim.steps_per_segment = clock_.steps_per_segment();
  anim.interpolation = interpolation_;
  anim.timing = keyframes_.timing();
  if (!anim.timed()) anim.timing.clear();
  return anim;
}

std::string Editor::autosave_path() const { return sibling_path(options_.animation_path, "autosave"); }

bool Editor::autosave_due() const {
  return dirty_ && (!autosaved_ || *autosaved_ != std::pair(keyframes_.revision(), interpolation_));
}

bool Editor::autosave() {
  try {
    write_animation_file(autosave_path(), current_animation(), scene_.node_names());
  } catch (const AnimationFileError& e) {
    say(std::string("autosave: ") + e.what());
    return false;
  }
  autosaved_ = std::pair(keyframes_.revision(), interpolation_);
  say("autosave: " + std::to_string(keyframes_.size()) + " keyframes kept in " + autosave_path());
  return true;
}

void Editor::remove_autosave() {
  std::error_code ec;
  std::filesystem::remove(autosave_path(), ec);
  autosaved_.reset();
}

void Editor::report_autosave() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string saved = autosave_path();
  const auto autosaved_at = fs::last_write_time(saved, ec);
  if (ec) return;  // none
  const auto file_at = fs::last_write_time(options_.animation_path, ec);
  if (!ec && file_at >= autosaved_at) return;  // the file is as new: nothing was lost
  say("autosave: " + saved + " holds changes newer than " + options_.animation_path +
      "; start with --recover to load them (it is never loaded by itself)");
}

void Editor::start(bool load, bool recover_autosave) {
  if (recover_autosave) {
    recover();
    return;
  }
  report_autosave();
  if (load) load_animation();
}

bool Editor::recover() {
  if (!load_from(autosave_path(), "recover")) return false;
  // What was loaded is not in the animation file yet: unsaved, and already held by the autosave.
  dirty_ = true;
  autosaved_ = std::pair(keyframes_.revision(), interpolation_);
  say("recover: these keyframes are not in " + options_.animation_path + " yet; w writes them there");
  return true;
}

void Editor::key_read() { load_animation(); }

void Editor::key_write() {
  const std::string& path = options_.animation_path;
  if (keyframes_.empty() && std::filesystem::exists(path)) {
    return say("w: not writing an empty keyframe list over " + path);
  }
  const Animation anim = current_animation();
  try {
    write_animation_file(path, anim, scene_.node_names());
  } catch (const AnimationFileError& e) {
    return say(std::string("w: ") + e.what());
  }
  dirty_ = false;
  remove_autosave();  // the file now holds everything the autosave did
  std::string note;
  if (format_for_path(path) == AnimationFormat::classic && interpolation_ != Interpolation::linear) {
    note = " (the classic format is linear-only: the Catmull-Rom mode is not saved in it)";
  }
  if (format_for_path(path) == AnimationFormat::classic && anim.timed()) {
    std::size_t timed = 0;
    for (const KeyTiming& own : anim.timing) timed += own != KeyTiming{} ? std::size_t{1} : std::size_t{0};
    note += " (the classic format keeps no keyframe's own steps or ease: the timing of " + std::to_string(timed) +
            " keyframes is not saved in it)";
  }
  say("wrote " + std::to_string(anim.keyframes.size()) + " keyframes to " + path + note);
}

std::optional<std::string> Editor::save_recovery() {
  if (keyframes_.empty()) {
    say("recovery: no keyframes to save");
    return std::nullopt;
  }
  const std::string recovery = sibling_path(options_.animation_path, "recovery");
  const Animation anim = current_animation();
  try {
    write_animation_file(recovery, anim, scene_.node_names());
  } catch (const AnimationFileError& e) {
    say(std::string("recovery: ") + e.what());
    return std::nullopt;
  }
  say("recovery: saved " + std::to_string(anim.keyframes.size()) + " keyframes to " + recovery);
  return recovery;
}

SegmentTiming Editor::timing() const {
  return SegmentTiming(keyframes_.size(), keyframes_.timing(), clock_.steps_per_segment());
}

double Editor::playback_t() const { return playback_timing_.t_at(clock_.step()); }

void Editor::key_play() {
  if (clock_.playing()) {
    clock_.stop();
    // The scene keeps the pose on screen; the keyframe that began this segment becomes current.
    const auto segment = static_cast<std::size_t>(playback_timing_.segment_at(clock_.step()));
    keyframes_.set_current_index(segment + 1);
    return say("playback stopped at t = " + format_double(playback_t()) + "; now at " + position_text());
  }
  if (keyframes_.size() < 4) {
    return say("y: playing needs at least 4 keyframes (there are " + std::to_string(keyframes_.size()) + ")");
  }
  playback_ = AnimationSnapshot(keyframes_.snapshot(), interpolation_);
  playback_timing_ = timing();
  clock_.start();
  frame_to_scene(playback_.frame_at(0.0), scene_.rbt_nodes);
  say("playing t from 0 to " + std::to_string(playback_.n() - 1) + " at " + std::to_string(clock_.steps_per_segment()) +
      " steps per segment");
}

void Editor::tick(int steps) {
  for (int i = 0; i < steps && clock_.playing(); ++i) {
    const bool ended = clock_.advance(playback_timing_.last_step());
    frame_to_scene(playback_.frame_at(playback_t()), scene_.rbt_nodes);
    if (ended) {
      keyframes_.set_current_index(static_cast<std::size_t>(playback_.n()));  // keyframe n - 1
      show_current();
      say("playback finished; now at " + position_text());
    }
  }
}

void Editor::key_escape() {
  if (dirty_ && !quit_warned_) {
    quit_warned_ = true;
    return say("unsaved changes: press esc again to quit without writing, or w to write " + options_.animation_path);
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

// Undo and redo are one move between the two stacks, in opposite directions.
void Editor::step_history(std::deque<UndoStep>& from, std::deque<UndoStep>& to, const char* verb) {
  if (from.empty()) return say(std::string(verb) + ": nothing to " + verb);
  UndoStep step = std::move(from.back());
  from.pop_back();
  UndoStep back = step_before({});
  back.edit = apply(std::move(step.edit));
  to.push_back(std::move(back));
  if (step.current) keyframes_.set_current_index(*step.current);
  frame_to_scene(step.scene, scene_.rbt_nodes);
  dirty_ = step.dirty;
  interpolation_ = step.interpolation;
  clock_.set_steps_per_segment(step.steps_per_segment);
  say(std::string(verb) + " done; " + position_text());
}

void Editor::undo() { step_history(undo_, redo_, "undo"); }
void Editor::redo() { step_history(redo_, undo_, "redo"); }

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
  // A drag along the strip scrubs on every mouse move: take the snapshot once per change of the list.
  if (!scrub_snapshot_ || scrub_revision_ != keyframes_.revision() || scrub_snapshot_->mode() != interpolation_) {
    scrub_snapshot_.emplace(keyframes_.snapshot(), interpolation_);
    scrub_revision_ = keyframes_.revision();
  }
  frame_to_scene(scrub_snapshot_->frame_at(t), scene_.rbt_nodes);
  return true;
}

std::string Editor::status_line() const {
  std::string target;
  if (const auto f = drag_frame(); !f) {
    target = "nothing (the sky camera is fixed from a robot)";
  } else if (picked_ && f->target == picked_) {
    target = picked_->name() + " about its arcball";
  } else if (eye_ == View::sky) {
    target = world_sky_ ? "sky camera, world-sky frame" : "sky camera, sky-sky frame";
  } else {
    target = eye_name() + " (ego motion)";
  }
  std::string s = "eye: " + eye_name() + " | moves: " + target;
  if (picking_armed_) s += " | picking: click a part";
  s += clock_.playing() ? " | playing t = " + format_double(std::round(playback_t() * 1000) / 1000) : " | stopped";
  s += " | S = " + std::to_string(clock_.steps_per_segment()) + " | " + interpolation_display_name(interpolation_);
  s += " | " + position_text();
  if (dirty_) s += " | unsaved changes";
  return s;
}

void Editor::resize(int width, int height) {
  width_ = width;
  height_ = height;
  if (renderer_) renderer_->resize(width, height);
}

SgRbtNode* Editor::eye_node() const { return kf::eye_node(scene_, eye_); }

RigTForm Editor::eye_world() const { return *path_accumulated_rbt(scene_.root, eye_node()); }

FrameDesc Editor::frame_desc() {
  collect_draw_list(scene_.root, draw_list_);
  FrameDesc desc;
  desc.items = &draw_list_;
  desc.view = rigtform_to_matrix(inv(eye_world()));
  desc.solid = solid_;
  if (show_arcball_) {
    if (const auto frame = drag_frame(); frame && frame->arcball_centre) {
      const double scale = frozen_scale_ ? *frozen_scale_ : arcball_scale(*frame->arcball_centre);
      if (scale > 0) {
        const double radius = arcball_screen_radius(width_, height_) * scale;
        desc.arcball = rigtform_to_matrix(frame->aux) * glm::scale(glm::dmat4(1.0), glm::dvec3(radius));
      }
    }
  }
  return desc;
}

}  // namespace kf
