#pragma once
// Two small types the editor keeps its derived state in: Cached, a value kept while what it was made from stays
// the same, and History, the undo and redo stacks. Each says once how it is kept and how it is let go.
#include <cstddef>
#include <deque>
#include <optional>
#include <utility>

namespace kf {

// A value made from the editor's state (the timing from the list and S, the scrub snapshot from the list and the
// mode, ...), named by a key of what it was made from: kept while the key stays the same, made again when it
// changes. invalidate() lets it go (its memory too) before the key would say so.
template <typename Key, typename Value>
class Cached {
 public:
  // The value for `key`: the kept one, or make()'s when the key differs or nothing is kept.
  template <typename Make>
  const Value& get(const Key& key, Make&& make) {
    if (!value_ || key_ != key) {
      value_.emplace(make());
      key_ = key;
      ++makes_;
    }
    return *value_;
  }
  // The kept value when it was made for `key`; null otherwise.
  const Value* find(const Key& key) const { return value_ && key_ == key ? &*value_ : nullptr; }
  // Keeps `value` as the one for `key` (a value the editor computed itself, such as the stepped playhead).
  void set(const Key& key, Value value) {
    value_.emplace(std::move(value));
    key_ = key;
  }
  // The kept value whatever its key (what was last shown); null when none is kept.
  const Value* last() const { return value_ ? &*value_ : nullptr; }
  void invalidate() { value_.reset(); }
  // How often get() made the value (tests check that a value is not made again for nothing).
  int makes() const { return makes_; }

 private:
  std::optional<Value> value_;
  Key key_{};
  int makes_ = 0;
};

// The undo and redo stacks: an edit records the step that undoes it (and the redo side is let go); undo takes the
// newest step and puts the step that reverses it on the redo side, and redo the other way. At most `limit` steps
// are kept; the oldest goes first.
template <typename Step>
class History {
 public:
  enum class Side { undo, redo };
  explicit History(std::size_t limit) : limit_(limit) {}

  void record(Step step) {
    undo_.push_back(std::move(step));
    redo_.clear();
    if (undo_.size() > limit_) undo_.pop_front();
  }
  std::size_t depth() const { return undo_.size(); }
  // Takes the newest step of `side`; nothing when it is empty.
  std::optional<Step> take(Side side) {
    std::deque<Step>& from = side == Side::undo ? undo_ : redo_;
    if (from.empty()) return std::nullopt;
    Step step = std::move(from.back());
    from.pop_back();
    return step;
  }
  // After replaying a step taken from `side`: the step that reverses it, onto the other side.
  void put_reverse(Side side, Step step) { (side == Side::undo ? redo_ : undo_).push_back(std::move(step)); }

 private:
  std::size_t limit_;
  std::deque<Step> undo_;
  std::deque<Step> redo_;
};

}  // namespace kf
