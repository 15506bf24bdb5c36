// Seeing motion (docs/manual.md, "Seeing motion"): onion skins, motion trails, the playback mode and range, and
// stepping the playhead while stopped.
#include "editor/display_names.h"
#include "editor/editor.h"

#include <algorithm>

namespace kf {

namespace {

// List index i holds shown keyframe i - 1; messages name keyframes as the status line does ("keyframe 2 of 6").
std::string keyframe_text(int shown, std::size_t count) {
  return "keyframe " + std::to_string(shown + 2) + " of " + std::to_string(count);
}

}  // namespace

KeyRange Editor::shown_range() const { return effective_range(range_, timing().n()); }

std::string Editor::range_text() const {
  const KeyRange r = playing() ? range_playback_.range() : shown_range();
  return "range " + keyframe_text(r.first, keyframes_.size()) + " to " + std::to_string(r.last + 2);
}

void Editor::key_onion() {
  onion_ = !onion_;
  say(std::string("onion skins: ") +
      (onion_ ? "on (the keyframes before and after the current one; while playing, the segment's two)" : "off"));
}

void Editor::key_trail() {
  if (!trail_ && keyframes_.size() < 4) {
    return say("t: a motion trail needs at least 4 keyframes (there are " + std::to_string(keyframes_.size()) + ")");
  }
  trail_ = !trail_;
  if (!trail_) return say("motion trail: off");
  say("motion trail: on, " + (picked_ ? picked_->name() : std::string("both robots' torsos")) + " over the " +
      range_text());
}

void Editor::key_mode() {
  push_undo();
  const PlaybackMode next = next_playback_mode(mode_);
  if (clock_.playing()) {  // go on from the pose on screen, in the same direction where the new mode has one
    const RangePlayback now(playback_timing_, range_playback_.range(), next);
    const std::int64_t k = clock_.step();
    clock_.set_step(now.playback_step_of(range_playback_.timeline_step(k), range_playback_.backward(k)));
    range_playback_ = now;
  }
  mode_ = next;
  dirty_ = true;
  say(std::string("playback mode: ") + playback_mode_display_name(mode_));
}

void Editor::set_range_end(bool start) {
  const char* key = start ? "[" : "]";
  if (keyframes_.size() < 4) {
    return say(std::string(key) + ": a playback range needs at least 4 keyframes (there are " +
               std::to_string(keyframes_.size()) + ")");
  }
  const int n = timing().n();
  const int j = static_cast<int>(*keyframes_.current_index()) - 1;  // the current keyframe, as shown
  if (j < 0 || j > n - 1) {
    return say(std::string(key) + ": " + position_text() + " is not shown (the first and the last keyframe are not)");
  }
  KeyRange r = shown_range();
  if (start ? j >= r.last : j <= r.first) {
    return say(std::string(key) + ": the range's start must come before its end (" + range_text() + ")");
  }
  (start ? r.first : r.last) = j;
  push_undo();
  range_ = r;
  dirty_ = true;
  say("playback " + range_text());
}

bool Editor::playhead_stepped() const {
  return playhead_.find({keyframes_.revision(), keyframes_.current_index(), range_}) != nullptr;
}

std::int64_t Editor::playhead() const {
  const KeyRange r = shown_range();
  const SegmentTiming& t = timing();
  if (playhead_stepped()) {
    return std::clamp(*playhead_.last(), t.keyframe_step(r.first), t.keyframe_step(r.last));
  }
  const int j = static_cast<int>(keyframes_.current_index().value_or(0)) - 1;
  return t.keyframe_step(std::clamp(j, r.first, r.last));
}

void Editor::step_playhead(int delta) {
  const char* key = delta < 0 ? "," : ".";
  if (keyframes_.size() < 4) {
    return say(std::string(key) + ": stepping needs at least 4 keyframes (there are " +
               std::to_string(keyframes_.size()) + ")");
  }
  const KeyRange r = shown_range();
  const SegmentTiming& t = timing();
  const std::int64_t at = playhead();
  if (delta < 0 ? at <= t.keyframe_step(r.first) : at >= t.keyframe_step(r.last)) {
    return say(std::string(key) + ": already at the " + (delta < 0 ? "start" : "end") + " of the " + range_text() +
               " (step " + std::to_string(at) + ")");
  }
  const std::int64_t step = at + delta;
  scrub(t.t_at(step));  // the scene shows that step's pose; no keyframe changes
  playhead_.set({keyframes_.revision(), keyframes_.current_index(), range_}, step);
  say("step " + std::to_string(step) + " of " + std::to_string(t.last_step()) + ", t = " + format_double(t.t_at(step)));
}

const std::vector<MotionTrail>& Editor::trails() const {
  static const std::vector<MotionTrail> none;
  const std::vector<MotionTrail>* kept = trails_.last();
  return kept ? *kept : none;
}

void Editor::add_motion(FrameDesc& desc) {
  ghost_list_.clear();
  mesh_ghosts_.clear();
  const std::size_t count = keyframes_.size();
  if (onion_ && count > 0) {
    // Stopped: the keyframes on either side of the current one; playing: the two that bound the segment.
    std::optional<std::size_t> before, after;
    if (clock_.playing()) {
      const int j = playback_timing_.segment_at(playback_step());
      before = static_cast<std::size_t>(j) + 1;
      after = static_cast<std::size_t>(j) + 2;
    } else if (const auto i = keyframes_.current_index()) {
      if (*i > 0) before = *i - 1;
      if (*i + 1 < count) after = *i + 1;
    }
    // The ghosts' joint matrices go after the scene's, in the same list.
    if (before)
      ghost_poser_.append(keyframes_.at(*before), kOnionPreviousTint, ghost_list_, mesh_ghosts_, draws_.joint_matrices);
    if (after)
      ghost_poser_.append(keyframes_.at(*after), kOnionNextTint, ghost_list_, mesh_ghosts_, draws_.joint_matrices);
    desc.ghosts = &ghost_list_;
    desc.mesh_ghosts = &mesh_ghosts_;
    desc.ghost_alpha = kGhostAlpha;
  }
  if (trail_ && count >= 4) {
    std::vector<std::size_t> nodes;
    if (const auto picked = picked_ ? frame_index_of(scene_, picked_->name()) : std::nullopt) {
      nodes.push_back(*picked);
    } else {
      nodes = trail_roots(scene_);
    }
    const KeyRange range = clock_.playing() ? range_playback_.range() : shown_range();
    // Recomputed only when what it shows changes: the list (its revision), S, the mode, the range or the nodes.
    const int made = trails_.makes();
    const std::vector<MotionTrail>& trails =
        trails_.get({keyframes_.revision(), clock_.steps_per_segment(), interpolation_, range, nodes}, [&] {
          return motion_trails(AnimationSnapshot(keyframes_.snapshot(), interpolation_), timing(), range, nodes,
                               scene_);
        });
    if (trails_.makes() != made) {
      marker_list_.clear();
      append_trail_dots(trails, marker_list_);
    }
    for (const MotionTrail& trail : trails) desc.lines.push_back({&trail.points, kTrailColour});
    desc.markers = &marker_list_;
  }
}

}  // namespace kf
