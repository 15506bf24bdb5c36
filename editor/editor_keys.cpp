// Keys of one node at a time (docs/manual.md, "Keys of one node at a time" and "The dope sheet"): K keys the
// picked node (nothing picked: every node) at the playhead, into the keyframe there or into a new one that splits
// the segment; D removes the picked node's key from the keyframe at the playhead, and the keyframe with it when it
// was its last key; the dope sheet shows every node's keys and moves one in time. Each edit is one undo step that
// puts back only the list positions it touched (a splice), so its cost and its undo memory follow the change.
#include <cstdint>
#include <string>
#include <utility>

#include "editor/dope_sheet.h"
#include "editor/editor.h"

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

template <typename F>
Editor::ListEdit Editor::splice_back(std::size_t lo, std::size_t hi, F&& edit) {
  ListEdit back{ListEdit::Kind::splice, lo, {}, {}, 0};
  for (std::size_t i = lo; i < hi; ++i) {
    back.frames.push_back(keyframes_.at(i));
    back.timing.push_back(keyframes_.timing_at(i));
  }
  const std::size_t size_before = keyframes_.size();
  edit();
  // The positions [lo, hi) are now as many as that plus what the list grew by.
  back.removed = back.frames.size() + keyframes_.size() - size_before;
  return back;
}

template <typename F>
void Editor::edit_window(std::size_t lo, std::size_t hi, F&& edit) {
  UndoStep step = step_before({});
  step.edit = splice_back(lo, hi, std::forward<F>(edit));
  push_step(std::move(step));
  document_.dirty = true;
}

std::size_t Editor::put_key(std::int64_t k, std::size_t node, const Frame& values) {
  const auto put = [&](Frame& f) {
    if (node == SIZE_MAX) f = values;
    else f.at(node) = values.at(node);
  };
  const SegmentTiming& t = timing();
  if (const std::optional<int> j = keyframe_at_step(k)) {
    const auto index = static_cast<std::size_t>(*j + 1);
    Frame f = keyframes_.at(index);
    put(f);
    keyframes_.overwrite_at(index, std::move(f));
    return index;
  }
  // A new keyframe at k splits segment j: the earlier part keeps its ease, the new one is linear, the total the same.
  const int j = t.segment_at(k);
  const auto index = static_cast<std::size_t>(j + 1);
  KeyTiming left = keyframes_.timing_at(index);
  left.steps = static_cast<int>(k - t.keyframe_step(j));
  const KeyTiming right{static_cast<int>(t.keyframe_step(j + 1) - k)};
  Frame added(values.size(), kNoKey);
  put(added);
  keyframes_.splice(index, 1, {keyframes_.at(index), std::move(added)}, {left, right});
  motion_.range = shifted(motion_.range, j + 1, +1);
  return index + 1;
}

bool Editor::take_key(std::size_t index, std::size_t node) {
  Frame f = keyframes_.at(index);
  f.at(node) = kNoKey;
  if (key_count(f) > 0) {
    keyframes_.overwrite_at(index, std::move(f));
    return false;
  }
  // Its last key: the keyframe goes, its segment's steps added to the one before it, so every other keyframe keeps
  // its time relative to the rest. (Keyframe 0 has no segment before it; the last shown one has none of its own.)
  const SegmentTiming& t = timing();
  const int j = static_cast<int>(index) - 1;
  if (j >= 1) {
    KeyTiming before = keyframes_.timing_at(index - 1);
    if (j + 1 < t.n()) before.steps = static_cast<int>(t.keyframe_step(j + 1) - t.keyframe_step(j - 1));
    keyframes_.splice(index - 1, 2, {keyframes_.at(index - 1)}, {before});
  } else {
    keyframes_.splice(index, 1, {}, {});
  }
  motion_.range = shifted(motion_.range, j + 1, -1);
  return true;
}

void Editor::key_key() {
  if (keyframes_.size() < 4) {
    return say("K: keying a node needs at least 4 keyframes (there are " + std::to_string(keyframes_.size()) + ")");
  }
  const std::int64_t k = playhead();
  // The picked node's frame index (every node when nothing is picked: SIZE_MAX).
  std::size_t node = SIZE_MAX;
  if (picked_) {
    const std::optional<std::size_t> found = frame_index_of(scene_, picked_);
    if (!found) return say("K: " + picked_key_name() + " is not keyed (it is no RBT node)");
    node = *found;
  }
  const std::optional<int> there = keyframe_at_step(k);
  const auto index = static_cast<std::size_t>(there ? *there + 1 : timing().segment_at(k) + 1);
  std::size_t at = 0;
  edit_window(index, index + 1, [&] { at = put_key(k, node, scene_frame()); });
  keyframes_.set_current_index(at);
  if (there) {
    return say("K: keyed " + picked_key_name() + " in " + position_text() + " (step " + std::to_string(k) + ")");
  }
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
  const std::string removed = "D: removed " + picked_key_name() + "'s key at step " + std::to_string(k);
  bool gone = false;
  edit_window(index - 1, index + 1, [&] { gone = take_key(index, *node); });
  if (!gone) return say(removed + " from " + position_text());
  keyframes_.set_current_index(index - 1);
  say(removed + ", its keyframe's last: the keyframe is removed; now at " + position_text());
}

// ---- the dope sheet ----

DopeSheetLayout Editor::dope_sheet_layout() const {
  const std::int64_t last = keyframes_.size() >= 4 ? timing().last_step() : 0;
  return DopeSheetLayout(width_, std::min(hud_panel_top_, height_), scene_.rbt_nodes.size(), dope_scroll_, last);
}

void Editor::key_dope_sheet() {
  panels_.dope = !panels_.dope;
  if (panels_.dope) panels_.curve = false;
  say(std::string("dope sheet: ") + (panels_.dope ? "on" : "off"));
}

void Editor::wheel(int x, int y, int notches) {
  if (!panels_.dope || notches == 0) return;
  const DopeSheetLayout layout = dope_sheet_layout();
  if (x < 0 || x > width_ || !layout.row_at(y)) return;
  const auto rows = static_cast<long long>(scene_.rbt_nodes.size());
  const long long to = std::clamp(static_cast<long long>(dope_scroll_) - notches, 0LL, std::max(rows - 1, 0LL));
  dope_scroll_ = static_cast<std::size_t>(to);
}

// A key dragged in time along its row: shown at the step under the mouse, moved there on release (into the keyframe
// at that step, or a new one made as K makes it; the keyframe it left removed when left without keys). One undo
// step; released at its own step, nothing.
class Editor::KeyTimeDrag : public Gesture {
 public:
  KeyTimeDrag(Editor& editor, std::size_t node, std::size_t index, std::int64_t step)
      : e_(editor), node_(node), index_(index), from_(step), at_(step) {}
  void move(int x, int /*y*/) override { at_ = e_.dope_sheet_layout().step_at(x); }
  bool holds_list() const override { return true; }
  bool release(MouseButton button) override {
    if (button != MouseButton::left) return false;
    e_.move_key(node_, index_, from_, at_);
    return true;
  }
  std::size_t node() const { return node_; }
  std::size_t index() const { return index_; }
  std::int64_t step() const { return at_; }

 private:
  Editor& e_;
  std::size_t node_, index_;
  std::int64_t from_, at_;
};

std::optional<Editor::DraggedKey> Editor::dragged_key() const {
  const auto* drag = dynamic_cast<const KeyTimeDrag*>(gesture_.get());
  if (!drag) return std::nullopt;
  return DraggedKey{drag->node(), drag->index(), drag->step()};
}

bool Editor::dope_sheet_press(int x, int y) {
  if (!panels_.dope) return false;
  const DopeSheetLayout layout = dope_sheet_layout();
  const std::optional<std::size_t> row = layout.row_at(y);
  if (row && x >= DopeSheetLayout::kNameLeft && x < DopeSheetLayout::kNameRight) {  // a name: picks its node
    picked_ = scene_.rbt_nodes.at(*row).get();
    say("picked " + picked_->name());
    return true;
  }
  if (keyframes_.size() < 4) return false;
  // The nearest diamond within 6 pixels in x and y; on a tie the upper row, then the earlier keyframe.
  const SegmentTiming& t = timing();
  std::optional<std::size_t> best_node, best_index;
  double best = 0;
  const std::size_t first = layout.scroll(), end = first + layout.visible_rows();
  // Only the keyframes whose steps lie within the grab in x (step_at rounds: one step more each way), so a press
  // costs the keys near it, not the list.
  const std::int64_t lo = std::max<std::int64_t>(0, layout.step_at(x - DopeSheetLayout::kGrab) - 1);
  const std::int64_t hi = std::min(t.last_step(), layout.step_at(x + DopeSheetLayout::kGrab) + 1);
  const int j_lo = t.segment_at(lo), j_hi = std::min(t.n() - 1, t.segment_at(hi) + 1);
  for (std::size_t node = first; node < end; ++node) {
    const double dy = y - layout.row_middle(node);
    if (std::abs(dy) > DopeSheetLayout::kGrab) continue;
    for (int j = j_lo; j <= j_hi; ++j) {
      const auto index = static_cast<std::size_t>(j + 1);
      if (!is_key(keyframes_.at(index)[node])) continue;
      const double dx = x - layout.x_of_step(t.keyframe_step(j));
      if (std::abs(dx) > DopeSheetLayout::kGrab) continue;
      const double d = dx * dx + dy * dy;
      if (!best_node || d < best) {
        best = d;
        best_node = node;
        best_index = index;
      }
    }
  }
  if (!best_node) return false;
  if (refuse_while_playing("dope sheet drag")) return true;
  gesture_ =
      std::make_unique<KeyTimeDrag>(*this, *best_node, *best_index, t.keyframe_step(static_cast<int>(*best_index) - 1));
  return true;
}

void Editor::move_key(std::size_t node, std::size_t index, std::int64_t from, std::int64_t to) {
  if (to == from) return;  // released where it was: nothing, and no undo step
  const std::string name = scene_.rbt_nodes.at(node)->name();
  const std::optional<int> there = keyframe_at_step(to);
  if (there && is_key(keyframes_.at(static_cast<std::size_t>(*there + 1))[node])) {
    return say("dope sheet: " + name + " already has a key at step " + std::to_string(to) + " (nothing changes)");
  }
  Frame values(keyframes_.at(index).size(), kNoKey);
  values[node] = keyframes_.at(index)[node];
  // Taken from its keyframe first (the other keyframes keep their steps), then put at `to`: one undo step of two
  // splices, each of the positions it touches (as D's and K's are), so a key moved far in time keeps no copy of the
  // keyframes it passes.
  UndoStep step = step_before({});
  ListEdit taken = splice_back(index - 1, index + 1, [&] { (void)take_key(index, node); });
  const std::optional<int> now_there = keyframe_at_step(to);
  const auto dest = static_cast<std::size_t>(now_there ? *now_there + 1 : timing().segment_at(to) + 1);
  std::size_t at = 0;
  ListEdit put = splice_back(dest, dest + 1, [&] { at = put_key(to, node, values); });
  step.edit.kind = ListEdit::Kind::sequence;
  step.edit.parts.push_back(std::move(put));  // undone first
  step.edit.parts.push_back(std::move(taken));
  push_step(std::move(step));
  document_.dirty = true;
  keyframes_.set_current_index(at);
  say("dope sheet: moved " + name + "'s key from step " + std::to_string(from) + " to " + std::to_string(to) + "; " +
      position_text());
}

}  // namespace kf
