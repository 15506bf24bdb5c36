#pragma once
// The editable keyframe list with its current-frame cursor: one method per rule of the assignment, plus the
// positional edits that undo and redo replay. The list never touches the scene graph; each method says what the
// caller should copy where. Frames are held in order in one vector, so the cursor's position is O(1).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/runtime/frame.h"
#include "engine/runtime/segment_timing.h"

namespace kf {

class KeyframeList {
 public:
  bool empty() const { return frames_.empty(); }
  std::size_t size() const { return frames_.size(); }
  // 0-based position of the current frame in the list; nothing while the list is empty.
  std::optional<std::size_t> current_index() const {
    return empty() ? std::nullopt : std::optional<std::size_t>(current_);
  }
  // The current frame, or null while it is undefined.
  const Keyframe* current() const { return empty() ? nullptr : &frames_[current_]; }
  const Keyframe& at(std::size_t index) const { return frames_.at(index); }

  // 'n': a new frame right after the current one (or the only one); it becomes current.
  void insert_after_current(const Keyframe& scene);
  // 'u': overwrite the current frame; on an empty list acts as 'n'. Returns true when it inserted.
  bool update_current(const Keyframe& scene);
  // '>' and '<': move the cursor; false (and nothing changes) at the last / first frame or when empty.
  bool advance();
  bool retreat();
  // 'd': delete the current frame; the one before it becomes current, or the one after when it was first.
  // False when the list is empty.
  bool delete_current();
  // 'i': replace everything; the first frame becomes current. swap_all swaps the old frames and timing into its
  // arguments (`timing` may be empty: every keyframe default).
  void replace_all(const std::vector<Keyframe>& frames);
  void swap_all(std::vector<Keyframe>& frames, std::vector<KeyTiming>& timing);
  void swap_all(std::vector<Keyframe>& frames);
  // Make the frame at `index` current (playback's end, a timeline click). False when out of range.
  bool set_current_index(std::size_t index);

  // Positional edits (undo and redo): `index` must be in range (insert: up to size()). The cursor stays on the
  // same position, clamped to the list.
  void insert_at(std::size_t index, Keyframe frame, KeyTiming timing = {});
  std::pair<Keyframe, KeyTiming> erase_at(std::size_t index);
  Keyframe overwrite_at(std::size_t index, Keyframe frame);  // the pose only; returns the frame it replaced
  // The `removed` keyframes from `index` on replaced by `frames`, each with its `timing` (as many): a keyframe split
  // off or merged back with its neighbour's steps in one edit. Returns what it removed.
  std::pair<std::vector<Keyframe>, std::vector<KeyTiming>> splice(std::size_t index, std::size_t removed,
                                                                  std::vector<Keyframe> frames,
                                                                  std::vector<KeyTiming> timing);

  // Each keyframe's own steps and ease (the segment that starts at it).
  const KeyTiming& timing_at(std::size_t index) const { return timing_.at(index); }
  KeyTiming set_timing(std::size_t index, KeyTiming timing);  // returns what it had
  const std::vector<KeyTiming>& timing() const { return timing_; }
  void swap_timing(std::vector<KeyTiming>& timing);  // every keyframe's at once (same size)
  // The timing table playback reads, for S = `steps_per_segment`: built on the first call (and when S differs from
  // the last call's), then kept up to date by each edit of the list in place (SegmentTiming::splice), so that K, D
  // and a dope-sheet move do not build it again; an edit it cannot follow marks it to be built on the next call. The
  // reference is to the same object for the list's life; after an edit, ask again before reading it (a reference
  // held across the edit may show the table before it or after it).
  const SegmentTiming& segment_timing(int steps_per_segment) const;
  int timing_builds() const { return table_builds_; }  // how often segment_timing built it whole (for tests)

  // Every keyframe, for the snapshot playback samples and for writing.
  const std::vector<Keyframe>& frames() const { return frames_; }
  std::vector<Frame> snapshot() const { return frames_of(frames_); }  // a slot per node each: tests, one-off reads
  // The heap memory the keyframes and their timing hold.
  std::size_t bytes() const;
  // Whether some keyframe leaves a node out (kept as the list changes: O(1)).
  bool has_gaps() const { return with_gaps_ > 0; }
  // Changes whenever a frame is added, removed or overwritten (not when only the cursor moves), so that a
  // snapshot taken at one revision can be reused until the next.
  std::uint64_t revision() const { return revision_; }

 private:
  void clamp_cursor();
  // with_gaps_ as `f` comes into the list (+1) or leaves it (-1).
  void count(const Keyframe& f, int sign) {
    if (!f.holds_every_node()) with_gaps_ = sign > 0 ? with_gaps_ + 1 : with_gaps_ - 1;
  }

  // The timing table after the positions [index, index + removed) were replaced by those `added` from index on.
  void retime(std::size_t index, std::size_t removed, std::size_t added);

  std::uint64_t revision_ = 0;
  std::vector<Keyframe> frames_;
  std::vector<KeyTiming> timing_;  // one per frame, always as many
  std::size_t current_ = 0;        // meaningful while the list is not empty
  std::size_t with_gaps_ = 0;      // keyframes that leave a node out
  mutable SegmentTiming table_;    // segment_timing(): up to date when table_fresh_, for S = table_s_
  mutable bool table_fresh_ = false;
  mutable int table_s_ = 0;
  mutable int table_builds_ = 0;
};

}  // namespace kf
