#include "engine/anim/keyframe_list.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <utility>

namespace kf {

void KeyframeList::insert_after_current(const Keyframe& scene) {
  const std::size_t where = empty() ? 0 : current_ + 1;
  insert_at(where, scene);
  current_ = where;
}

bool KeyframeList::update_current(const Keyframe& scene) {
  if (empty()) {
    insert_after_current(scene);
    return true;
  }
  count(frames_[current_], -1);
  frames_[current_] = scene;
  count(frames_[current_], +1);
  ++revision_;  // the pose only: the timing table stays
  return false;
}

bool KeyframeList::advance() {
  if (empty() || current_ + 1 == frames_.size()) return false;
  ++current_;
  return true;
}

bool KeyframeList::retreat() {
  if (empty() || current_ == 0) return false;
  --current_;
  return true;
}

bool KeyframeList::delete_current() {
  if (empty()) return false;
  // The one before becomes current; when the first goes, its successor moves into its place.
  const std::size_t next = current_ == 0 ? 0 : current_ - 1;
  erase_at(current_);
  current_ = next;
  clamp_cursor();
  return true;
}

void KeyframeList::replace_all(const std::vector<Keyframe>& frames) {
  std::vector<Keyframe> copy = frames;
  swap_all(copy);
}

void KeyframeList::swap_all(std::vector<Keyframe>& frames) {
  std::vector<KeyTiming> timing;
  swap_all(frames, timing);
}

void KeyframeList::swap_all(std::vector<Keyframe>& frames, std::vector<KeyTiming>& timing) {
  ++revision_;
  frames_.swap(frames);
  with_gaps_ = 0;
  for (const Keyframe& f : frames_) count(f, +1);
  timing.resize(frames_.size());
  timing_.swap(timing);
  current_ = 0;
  table_fresh_ = false;
}

KeyTiming KeyframeList::set_timing(std::size_t index, KeyTiming timing) {
  ++revision_;
  std::swap(timing_.at(index), timing);
  retime(index, 1, 1);
  return timing;
}

void KeyframeList::swap_timing(std::vector<KeyTiming>& timing) {
  if (timing.size() != timing_.size()) return;
  ++revision_;
  timing_.swap(timing);
  table_fresh_ = false;
}

const SegmentTiming& KeyframeList::segment_timing(int steps_per_segment) const {
  if (!table_fresh_ || table_s_ != steps_per_segment) {
    table_ = SegmentTiming(frames_.size(), timing_, steps_per_segment);
    table_s_ = steps_per_segment;
    table_fresh_ = true;
    ++table_builds_;
  }
  return table_;
}

void KeyframeList::retime(std::size_t index, std::size_t removed, std::size_t added) {
  if (!table_fresh_) return;
  const std::span<const KeyTiming> now(timing_.data() + index, added);
  if (!table_.splice(index, removed, now)) table_fresh_ = false;
}

bool KeyframeList::set_current_index(std::size_t index) {
  if (index >= frames_.size()) return false;
  current_ = index;
  return true;
}

void KeyframeList::insert_at(std::size_t index, Keyframe frame, KeyTiming timing) {
  ++revision_;
  count(frame, +1);
  frames_.insert(frames_.begin() + static_cast<std::ptrdiff_t>(index), std::move(frame));
  timing_.insert(timing_.begin() + static_cast<std::ptrdiff_t>(index), timing);
  retime(index, 0, 1);
}

std::pair<std::vector<Keyframe>, std::vector<KeyTiming>> KeyframeList::splice(std::size_t index, std::size_t removed,
                                                                              std::vector<Keyframe> frames,
                                                                              std::vector<KeyTiming> timing) {
  if (index + removed > frames_.size() || frames.size() != timing.size()) {
    throw std::logic_error("KeyframeList::splice: out of range");
  }
  ++revision_;
  // As many as both sides have are exchanged in place; only the difference moves the keyframes after them, once.
  const std::size_t common = std::min(removed, frames.size());
  std::pair<std::vector<Keyframe>, std::vector<KeyTiming>> gone;
  gone.first.reserve(removed);
  gone.second.reserve(removed);
  for (const Keyframe& f : frames) count(f, +1);
  for (std::size_t i = 0; i < removed; ++i) count(frames_[index + i], -1);
  for (std::size_t i = 0; i < common; ++i) {
    gone.first.push_back(std::exchange(frames_[index + i], std::move(frames[i])));
    gone.second.push_back(std::exchange(timing_[index + i], timing[i]));
  }
  const auto at = static_cast<std::ptrdiff_t>(index + common);
  if (removed > common) {
    const auto end = static_cast<std::ptrdiff_t>(index + removed);
    gone.first.insert(gone.first.end(), std::make_move_iterator(frames_.begin() + at),
                      std::make_move_iterator(frames_.begin() + end));
    gone.second.insert(gone.second.end(), timing_.begin() + at, timing_.begin() + end);
    frames_.erase(frames_.begin() + at, frames_.begin() + end);
    timing_.erase(timing_.begin() + at, timing_.begin() + end);
  } else {
    const auto from = static_cast<std::ptrdiff_t>(common);
    frames_.insert(frames_.begin() + at, std::make_move_iterator(frames.begin() + from),
                   std::make_move_iterator(frames.end()));
    timing_.insert(timing_.begin() + at, timing.begin() + from, timing.end());
  }
  retime(index, removed, frames.size());
  clamp_cursor();
  return gone;
}

std::pair<Keyframe, KeyTiming> KeyframeList::erase_at(std::size_t index) {
  ++revision_;
  count(frames_.at(index), -1);
  std::pair<Keyframe, KeyTiming> gone{std::move(frames_.at(index)), timing_.at(index)};
  frames_.erase(frames_.begin() + static_cast<std::ptrdiff_t>(index));
  timing_.erase(timing_.begin() + static_cast<std::ptrdiff_t>(index));
  retime(index, 1, 0);
  clamp_cursor();
  return gone;
}

Keyframe KeyframeList::overwrite_at(std::size_t index, Keyframe frame) {
  ++revision_;
  count(frames_.at(index), -1);
  count(frame, +1);
  std::swap(frames_.at(index), frame);
  return frame;
}

std::size_t KeyframeList::bytes() const {
  std::size_t total = frames_.capacity() * sizeof(Keyframe) + timing_.capacity() * sizeof(KeyTiming);
  for (const Keyframe& f : frames_) total += f.bytes();
  return total;
}

void KeyframeList::clamp_cursor() {
  if (!frames_.empty() && current_ >= frames_.size()) current_ = frames_.size() - 1;
}

}  // namespace kf
