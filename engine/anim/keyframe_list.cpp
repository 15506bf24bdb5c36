#include "engine/anim/keyframe_list.h"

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
  frames_[current_] = scene;
  ++revision_;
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
  timing.resize(frames_.size());
  timing_.swap(timing);
  current_ = 0;
}

KeyTiming KeyframeList::set_timing(std::size_t index, KeyTiming timing) {
  ++revision_;
  std::swap(timing_.at(index), timing);
  return timing;
}

void KeyframeList::swap_timing(std::vector<KeyTiming>& timing) {
  if (timing.size() != timing_.size()) return;
  ++revision_;
  timing_.swap(timing);
}

bool KeyframeList::set_current_index(std::size_t index) {
  if (index >= frames_.size()) return false;
  current_ = index;
  return true;
}

void KeyframeList::insert_at(std::size_t index, Keyframe frame, KeyTiming timing) {
  ++revision_;
  frames_.insert(frames_.begin() + static_cast<std::ptrdiff_t>(index), std::move(frame));
  timing_.insert(timing_.begin() + static_cast<std::ptrdiff_t>(index), timing);
}

std::pair<std::vector<Keyframe>, std::vector<KeyTiming>> KeyframeList::splice(std::size_t index, std::size_t removed,
                                                                              std::vector<Keyframe> frames,
                                                                              std::vector<KeyTiming> timing) {
  if (index + removed > frames_.size() || frames.size() != timing.size()) {
    throw std::logic_error("KeyframeList::splice: out of range");
  }
  ++revision_;
  const auto at = static_cast<std::ptrdiff_t>(index), end = static_cast<std::ptrdiff_t>(index + removed);
  std::pair<std::vector<Keyframe>, std::vector<KeyTiming>> gone{
      {std::make_move_iterator(frames_.begin() + at), std::make_move_iterator(frames_.begin() + end)},
      {timing_.begin() + at, timing_.begin() + end}};
  frames_.erase(frames_.begin() + at, frames_.begin() + end);
  timing_.erase(timing_.begin() + at, timing_.begin() + end);
  frames_.insert(frames_.begin() + at, std::make_move_iterator(frames.begin()), std::make_move_iterator(frames.end()));
  timing_.insert(timing_.begin() + at, timing.begin(), timing.end());
  clamp_cursor();
  return gone;
}

std::pair<Keyframe, KeyTiming> KeyframeList::erase_at(std::size_t index) {
  ++revision_;
  std::pair<Keyframe, KeyTiming> gone{std::move(frames_.at(index)), timing_.at(index)};
  frames_.erase(frames_.begin() + static_cast<std::ptrdiff_t>(index));
  timing_.erase(timing_.begin() + static_cast<std::ptrdiff_t>(index));
  clamp_cursor();
  return gone;
}

Keyframe KeyframeList::overwrite_at(std::size_t index, Keyframe frame) {
  ++revision_;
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
