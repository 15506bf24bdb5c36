#include "engine/anim/keyframe_list.h"

#include <iterator>

namespace kf {

std::optional<std::size_t> KeyframeList::current_index() const {
  if (empty()) return std::nullopt;
  return static_cast<std::size_t>(std::distance(frames_.begin(), std::list<Frame>::const_iterator(current_)));
}

void KeyframeList::insert_after_current(const Frame& scene) {
  ++revision_;
  const auto where = empty() ? frames_.end() : std::next(current_);
  current_ = frames_.insert(where, scene);
}

bool KeyframeList::update_current(const Frame& scene) {
  if (empty()) {
    insert_after_current(scene);
    return true;
  }
  *current_ = scene;
  ++revision_;
  return false;
}

bool KeyframeList::advance() {
  if (empty() || std::next(current_) == frames_.end()) return false;
  ++current_;
  return true;
}

bool KeyframeList::retreat() {
  if (empty() || current_ == frames_.begin()) return false;
  --current_;
  return true;
}

bool KeyframeList::delete_current() {
  if (empty()) return false;
  ++revision_;
  const bool was_first = current_ == frames_.begin();
  auto after = frames_.erase(current_);
  if (frames_.empty()) {
    current_ = frames_.end();
  } else {
    current_ = was_first ? after : std::prev(after);
  }
  return true;
}

void KeyframeList::replace_all(const std::vector<Frame>& frames) {
  ++revision_;
  frames_.assign(frames.begin(), frames.end());
  current_ = frames_.begin();
}

bool KeyframeList::set_current_index(std::size_t index) {
  if (index >= frames_.size()) return false;
  current_ = std::next(frames_.begin(), static_cast<std::ptrdiff_t>(index));
  return true;
}

}  // namespace kf
