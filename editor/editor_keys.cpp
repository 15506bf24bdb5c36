// Keys of one node at a time (docs/manual.md, "Keys of one node at a time"): K keys the picked node (nothing picked:
// every node) at the playhead, in the keyframe there or in a new one that splits the segment; D removes the picked
// node's key from the keyframe at the playhead, and the keyframe with it when it was its last key. Each is one undo
// step (a splice of the list, or an overwrite of one keyframe).
#include "editor/editor.h"

#include <cstdint>
#include <string>

namespace kf {

namespace {

// A playback range given in keyframe numbers, after keyframe `at` was inserted (+1) or removed (-1): every other
// keyframe keeps its place in it.
std::optional<KeyRange> shifted(std::optional<KeyRange> range, int at, int by) {
  if (!range) return range;
  if (range->first >= at) range->first += by;
  if (range->last >= at) range->last += by;
  if (range->first >= range->last) return std::nullopt;
  return range;
}

}  // namespace

std::optional<int> Editor::keyframe_at_step(std::int64_t k) const {
  const SegmentTiming& t = timing();
  if (k == t.last_step()) return t.n() - 1;
  const int j = t.segment_at(k);
  if (t.keyframe_step(j) == k) return j;
  return std::nullopt;
}

std::string Editor::picked_key_name() const { return picked_ ? picked_->name() : std::string("every node"); }

void Editor::key_key() {
  if (keyframes_.size() < 4) {
    return say("K: keying a node needs at least 4 keyframes (there are " + std::to_string(keyframes_.size()) + ")");
  }
  const SegmentTiming& t = timing();
  const std::int64_t k = playhead();
  const Frame scene = scene_frame();
  // The picked node's frame index (every node when nothing is picked: SIZE_MAX).
  std::size_t node = SIZE_MAX;
  if (picked_) {
    const std::optional<std::size_t> found = frame_index_of(scene_, picked_);
    if (!found) return say("K: " + picked_key_name() + " is not keyed (it is no RBT node)");
    node = *found;
  }
  const auto put_keys = [&](Frame& f) {
    if (node == SIZE_MAX) f = scene;
    else f.at(node) = scene.at(node);
  };
  if (const std::optional<int> j = keyframe_at_step(k)) {
    const auto index = static_cast<std::size_t>(*j + 1);
    Frame f = keyframes_.at(index);
    put_keys(f);
    push_undo({ListEdit::Kind::overwrite, index, {keyframes_.at(index)}});
    keyframes_.overwrite_at(index, std::move(f));
    keyframes_.set_current_index(index);
    document_.dirty = true;
    return say("K: keyed " + picked_key_name() + " in " + position_text() + " (step " + std::to_string(k) + ")");
  }
  // A new keyframe at k splits segment j: the earlier part keeps its ease, the new one is linear, the total the same.
  const int j = t.segment_at(k);
  const auto index = static_cast<std::size_t>(j + 1);
  KeyTiming left = keyframes_.timing_at(index);
  left.steps = static_cast<int>(k - t.keyframe_step(j));
  const KeyTiming right{static_cast<int>(t.keyframe_step(j + 1) - k)};
  Frame added(scene.size(), kNoKey);
  put_keys(added);
  UndoStep step =
      step_before({ListEdit::Kind::splice, index, {keyframes_.at(index)}, {keyframes_.timing_at(index)}, 2});
  keyframes_.splice(index, 1, {keyframes_.at(index), std::move(added)}, {left, right});
  push_step(std::move(step));
  motion_.range = shifted(motion_.range, j + 1, +1);
  keyframes_.set_current_index(index + 1);
  document_.dirty = true;
  say("K: keyed " + picked_key_name() + " in a new " + position_text() + " at step " + std::to_string(k));
}

void Editor::key_unkey() {
  if (keyframes_.size() < 4) {
    return say("D: unkeying a node needs at least 4 keyframes (there are " + std::to_string(keyframes_.size()) + ")");
  }
  if (!picked_) return say("D: nothing picked: pick the node whose key to remove (nothing changes)");
  const std::optional<std::size_t> node = frame_index_of(scene_, picked_);
  const std::int64_t k = playhead();
  const std::optional<int> j = keyframe_at_step(k);
  if (!j) return say("D: no keyframe at step " + std::to_string(k) + " (nothing changes)");
  const auto index = static_cast<std::size_t>(*j + 1);
  if (!node || !is_key(keyframes_.at(index)[*node])) {
    return say("D: " + picked_key_name() + " has no key in keyframe " + std::to_string(index + 1) +
               " (nothing changes)");
  }
  Frame f = keyframes_.at(index);
  f[*node] = kNoKey;
  const std::string removed = "D: removed " + picked_key_name() + "'s key at step " + std::to_string(k);
  if (key_count(f) > 0) {
    push_undo({ListEdit::Kind::overwrite, index, {keyframes_.at(index)}});
    keyframes_.overwrite_at(index, std::move(f));
    document_.dirty = true;
    return say(removed + " from " + position_text());
  }
  // Its last key: the keyframe goes, its segment's steps added to the one before it, so every other keyframe keeps
  // its time relative to the rest. (Keyframe 0 has no segment before it; the last shown one has none of its own.)
  const SegmentTiming& t = timing();
  UndoStep step = step_before({});
  if (*j >= 1) {
    KeyTiming before = keyframes_.timing_at(index - 1);
    if (*j + 1 < t.n()) before.steps = static_cast<int>(t.keyframe_step(*j + 1) - t.keyframe_step(*j - 1));
    step.edit = {ListEdit::Kind::splice, index - 1, {keyframes_.at(index - 1)}, {keyframes_.timing_at(index - 1)}, 1};
    step.edit.frames.push_back(keyframes_.at(index));
    step.edit.timing.push_back(keyframes_.timing_at(index));
    keyframes_.splice(index - 1, 2, {keyframes_.at(index - 1)}, {before});
  } else {
    step.edit = {ListEdit::Kind::splice, index, {keyframes_.at(index)}, {keyframes_.timing_at(index)}, 0};
    keyframes_.splice(index, 1, {}, {});
  }
  push_step(std::move(step));
  motion_.range = shifted(motion_.range, *j + 1, -1);
  keyframes_.set_current_index(index - 1);
  document_.dirty = true;
  say(removed + ", its keyframe's last: the keyframe is removed; now at " + position_text());
}

}  // namespace kf
