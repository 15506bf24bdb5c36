#pragma once
// A mouse gesture: what a press starts and its release ends (the arcball's turns and moves, an IK drag, a curve
// handle's drag, a timeline mark dragged in time). The Editor holds at most one; each owns its undo step, so a new
// gesture is a class and the press that starts it, not another flag.
#include <optional>

#include "engine/render/frame_renderer.h"

namespace kf {

enum class MouseButton { left, right, middle };

// One undo step for a whole gesture: `take` records it the first time the gesture changes something, so a press
// and a release that change nothing leave none.
class UndoOnce {
 public:
  template <typename Record>
  void take(Record&& record) {
    if (taken_) return;
    record();
    taken_ = true;
  }
  bool taken() const { return taken_; }

 private:
  bool taken_ = false;
};

class Gesture {
 public:
  virtual ~Gesture() = default;
  // Another button pressed while the gesture holds the mouse (window pixels, y down).
  virtual void press(MouseButton /*button*/, int /*x*/, int /*y*/, bool /*shift*/) {}
  virtual void move(int x, int y) = 0;  // window pixels, y down
  // A button released: true when that ends the gesture.
  virtual bool release(MouseButton button) = 0;
  // What it draws while held (an IK drag's chain and target).
  virtual void add_overlay(FrameDesc& /*desc*/) const {}
  // The arcball's scale held for the gesture (a z drag keeps the ball's size), or nothing.
  virtual std::optional<double> held_arcball_scale() const { return std::nullopt; }
  // Whether it holds on to the keyframe list or the pose it began from (a curve handle's segment, a key's keyframe,
  // an IK chain's pose at the press): such a gesture ends when a key changes the list, or starts playback, while
  // the button is held, since what it holds on to is gone.
  virtual bool holds_list() const { return false; }
};

}  // namespace kf
