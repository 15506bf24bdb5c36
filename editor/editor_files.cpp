// The animation file, autosave and recovery: reading, writing, NAME.autosave.EXT and NAME.recovery.EXT.
#include "editor/editor.h"

#include <filesystem>

namespace kf {

bool Editor::load_animation() { return load_from(options_.animation_path, "i"); }

bool Editor::load_from(const std::string& path, const char* what) {
  Animation anim;
  std::vector<std::string> notes;  // what a glTF import ignored
  try {
    anim = read_animation_file(path, scene_.node_names(), &notes, &rest_);
  } catch (const AnimationFileError& e) {
    say(std::string(what) + ": " + e.what() + "; nothing changed");
    return false;
  }
  for (const std::string& note : notes) say(std::string(what) + ": " + note);
  // 'i' changes the whole list, so its undo step keeps the whole old list (moved, not copied).
  UndoStep step = step_before({ListEdit::Kind::replace_all, 0, {}, {}});
  const std::size_t count = anim.keyframes.size();
  keyframes_.swap_all(anim.keyframes, anim.timing);
  step.edit.frames = std::move(anim.keyframes);
  step.edit.timing = std::move(anim.timing);
  push_step(std::move(step));
  // What was made from the old list goes now, not at the next scrub or trail (a long list's snapshot is large).
  list_snapshot_.invalidate();
  motion_.trails.invalidate();
  if (anim.steps_per_segment) clock_.set_steps_per_segment(*anim.steps_per_segment);
  interpolation_ = anim.interpolation;
  motion_.mode = anim.playback_mode;
  motion_.range = anim.range;
  show_current();
  document_.dirty = false;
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
  anim.keyframes = keyframes_.frames();
  anim.steps_per_segment = clock_.steps_per_segment();
  anim.interpolation = interpolation_;
  anim.timing = keyframes_.timing();
  if (!anim.timed()) anim.timing.clear();
  anim.rest = rest_;
  anim.playback_mode = motion_.mode;
  // A scene of your own is named relative to the file written (autosave and recovery files lie beside it).
  if (!scene_.source.empty()) anim.scene = scene_relative_to(scene_.source, write_path());
  // The range as it plays now (a chosen one that no longer fits is the whole animation, and is not written).
  if (motion_.range && shown_range() != effective_range(std::nullopt, timing().n())) {
    anim.range = shown_range();
  }
  return anim;
}

std::string Editor::write_path() const {
  if (!is_gltf_path(options_.animation_path)) return options_.animation_path;
  std::filesystem::path p(options_.animation_path);
  return p.replace_extension(".json").string();
}

std::string Editor::autosave_path() const { return sibling_path(write_path(), "autosave"); }

bool Editor::autosave_due() const {
  return document_.dirty && (!document_.autosaved || *document_.autosaved != document_state());
}

bool Editor::autosave() {
  try {
    write_animation_file(autosave_path(), current_animation(), scene_.node_names());
  } catch (const AnimationFileError& e) {
    say(std::string("autosave: ") + e.what());
    return false;
  }
  document_.autosaved = document_state();
  say("autosave: " + std::to_string(keyframes_.size()) + " keyframes kept in " + autosave_path());
  return true;
}

void Editor::remove_autosave() {
  std::error_code ec;
  std::filesystem::remove(autosave_path(), ec);
  document_.autosaved.reset();
}

void Editor::report_autosave() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string saved = autosave_path();
  const auto autosaved_at = fs::last_write_time(saved, ec);
  if (ec) return;  // none
  const auto file_at = fs::last_write_time(write_path(), ec);
  if (!ec && file_at >= autosaved_at) return;  // the file is as new: nothing was lost
  say("autosave: " + saved + " holds changes newer than " + write_path() +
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
  document_.dirty = true;
  document_.autosaved = document_state();
  say("recover: these keyframes are not in " + write_path() + " yet; w writes them there");
  return true;
}

void Editor::key_read() { load_animation(); }

void Editor::key_write() {
  const std::string path = write_path();
  if (keyframes_.empty() && std::filesystem::exists(path)) {
    return say("w: not writing an empty keyframe list over " + path);
  }
  const Animation anim = current_animation();
  try {
    if (const std::string filled = write_animation_file(path, anim, scene_.node_names()); !filled.empty()) {
      say("w: " + filled);
    }
  } catch (const AnimationFileError& e) {
    return say(std::string("w: ") + e.what());
  }
  document_.dirty = false;
  remove_autosave();  // the file now holds everything the autosave did
  std::string note;
  if (format_for_path(path) == AnimationFormat::classic && interpolation_ != Interpolation::linear) {
    note = " (the classic format is linear-only: the Catmull-Rom mode is not saved in it)";
  }
  if (format_for_path(path) == AnimationFormat::classic && (anim.playback_mode != PlaybackMode::once || anim.range)) {
    note += " (the classic format keeps no playback mode or range: they are not saved in it)";
  }
  if (format_for_path(path) == AnimationFormat::classic && anim.timed()) {
    std::size_t timed = 0;
    for (const KeyTiming& own : anim.timing) timed += own != KeyTiming{} ? std::size_t{1} : std::size_t{0};
    note += " (the classic format keeps no keyframe's own steps or ease: the timing of " + std::to_string(timed) +
            " keyframes is not saved in it)";
  }
  if (path != options_.animation_path) {
    note += " (" + options_.animation_path + " is glTF, read and never written; keyframer-gltf exports glTF)";
  }
  say("wrote " + std::to_string(anim.keyframes.size()) + " keyframes to " + path + note);
}

std::optional<std::string> Editor::save_recovery() {
  if (keyframes_.empty()) {
    say("recovery: no keyframes to save");
    return std::nullopt;
  }
  const std::string recovery = sibling_path(write_path(), "recovery");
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

}  // namespace kf
