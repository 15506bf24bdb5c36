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

KeyRange Editor::shown_range() const { return effective_range(motion_.range, timing().n()); }

std::string Editor::range_text() const {
  const KeyRange r = playing() ? motion_.range_playback.range() : shown_range();
  return "range " + keyframe_text(r.first, keyframes_.size()) + " to " + std::to_string(r.last + 2);
}

void Editor::key_onion() {
  motion_.onion = !motion_.onion;
  say(std::string("onion skins: ") +
      (motion_.onion ? "on (the keyframes before and after the current one; while playing, the segment's two)"
                     : "off"));
}

void Editor::key_trail() {
  if (!motion_.trail && keyframes_.size() < 4) {
    return say("t: a motion trail needs at least 4 keyframes (there are " + std::to_string(keyframes_.size()) + ")");
  }
  motion_.trail = !motion_.trail;
  if (!motion_.trail) return say("motion trail: off");
  say("motion trail: on, " + (picked_ ? picked_->name() : std::string("both robots' torsos")) + " over the " +
      range_text());
}

void Editor::key_mode() {
  push_undo();
  const PlaybackMode next = next_playback_mode(motion_.mode);
  if (clock_.playing()) {  // go on from the pose on screen, in the same direction where the new mode has one
    const RangePlayback now(playback_timing_, motion_.range_playback.range(), next);
    const std::int64_t k = clock_.step();
    clock_.set_step(now.playback_step_of(motion_.range_playback.timeline_step(k), motion_.range_playback.backward(k)));
    motion_.range_playback = now;
  }
  motion_.mode = next;
  document_.dirty = true;
  say(std::string("playback mode: ") + playback_mode_display_name(motion_.mode));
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
  motion_.range = r;
  document_.dirty = true;
  say("playback " + range_text());
}

bool Editor::playhead_stepped() const {
  return motion_.playhead.find({keyframes_.revision(), keyframes_.current_index(), motion_.range}) != nullptr;
}

std::int64_t Editor::playhead() const {
  const KeyRange r = shown_range();
  const SegmentTiming& t = timing();
  if (playhead_stepped()) {
    return std::clamp(*motion_.playhead.last(), t.keyframe_step(r.first), t.keyframe_step(r.last));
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
  motion_.playhead.set({keyframes_.revision(), keyframes_.current_index(), motion_.range}, step);
  say("step " + std::to_string(step) + " of " + std::to_string(t.last_step()) + ", t = " + format_double(t.t_at(step)));
}

const std::vector<MotionTrail>& Editor::trails() const {
  static const std::vector<MotionTrail> none;
  const std::vector<MotionTrail>* kept = motion_.trails.last();
  return kept ? *kept : none;
}

void Editor::add_motion(FrameDesc& desc) {
  motion_.ghost_list.clear();
  motion_.mesh_ghosts.clear();
  const std::size_t count = keyframes_.size();
  if (motion_.onion && count > 0) {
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
      ghost_poser_.append(keyframe_values(*before), kOnionPreviousTint, motion_.ghost_list, motion_.mesh_ghosts,
                          draws_.joint_matrices);
    if (after)
      ghost_poser_.append(keyframe_values(*after), kOnionNextTint, motion_.ghost_list, motion_.mesh_ghosts,
                          draws_.joint_matrices);
    desc.ghosts = &motion_.ghost_list;
    desc.mesh_ghosts = &motion_.mesh_ghosts;
    desc.ghost_alpha = kGhostAlpha;
  }
  if (motion_.trail && count >= 4) {
    std::vector<std::size_t> nodes;
    if (const auto picked = picked_ ? frame_index_of(scene_, picked_->name()) : std::nullopt) {
      nodes.push_back(*picked);
    } else {
      nodes = trail_roots(scene_);
    }
    const KeyRange range = clock_.playing() ? motion_.range_playback.range() : shown_range();
    // Recomputed only when what it shows changes: the list (its revision), S, the mode, the range or the nodes.
    const int made = motion_.trails.makes();
    const std::vector<MotionTrail>& trails = motion_.trails.get(
        {keyframes_.revision(), clock_.steps_per_segment(), interpolation_, range, nodes},
        [&] { return motion_trails(list_snapshot(), timing(), range, nodes, scene_, picked_ != nullptr); });
    if (motion_.trails.makes() != made) {
      motion_.marker_list.clear();
      append_trail_dots(trails, motion_.marker_list);
    }
    for (const MotionTrail& trail : trails) desc.lines.push_back({&trail.points, kTrailColour});
    desc.markers = &motion_.marker_list;
  }
}

}  // namespace kf
