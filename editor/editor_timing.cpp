// Playback and timing: the clock through SegmentTiming, +/-, }/{/e, and keyframes dragged in time.
#include "editor/editor.h"

#include <glm/geometric.hpp>

#include "editor/curve_panel.h"
#include "editor/display_names.h"
#include "engine/anim/scene_frame.h"
#include "engine/runtime/sampler.h"

#include <algorithm>
#include <limits>

namespace kf {

void Editor::key_faster() {
  if (!change_every_segment(-1)) return say("steps per segment: already at the minimum of 1");
  say("steps per segment: " + std::to_string(clock_.steps_per_segment()));
}

void Editor::key_slower() {
  change_every_segment(+1);
  say("steps per segment: " + std::to_string(clock_.steps_per_segment()));
}

bool Editor::change_every_segment(int delta) {
  std::vector<KeyTiming> counts = keyframes_.timing();
  bool own_changed = false;
  for (KeyTiming& own : counts) {
    if (!own.steps) continue;
    const int s = std::clamp(*own.steps + delta, kMinStepsPerSegment, kMaxStepsPerSegment);
    own_changed = own_changed || s != *own.steps;
    own.steps = s;
  }
  const int old_s = clock_.steps_per_segment();
  const int new_s = std::clamp(old_s + delta, kMinStepsPerSegment, kMaxStepsPerSegment);
  if (new_s == old_s && !own_changed) return false;
  // Undoable: S rides in every step; the keyframes' own counts only when there are some.
  push_undo(own_changed ? ListEdit{ListEdit::Kind::retime_all, 0, {}, keyframes_.timing()} : ListEdit{});
  if (own_changed) keyframes_.swap_timing(counts);
  const std::int64_t k = clock_.step();
  clock_.set_steps_per_segment(new_s);
  if (clock_.playing()) {
    // Keep the playhead at the same place in its segment, going the same way.
    const SegmentTiming now = timing();
    const RangePlayback playing(now, motion_.range_playback.range(), motion_.range_playback.mode());
    const std::int64_t step = playback_timing_.rescaled_step(motion_.range_playback.timeline_step(k), now);
    clock_.set_step(playing.playback_step_of(step, motion_.range_playback.backward(k)));
    playback_timing_ = now;
    playback_sampler_.emplace(playback_, playback_timing_);
    motion_.range_playback = playing;
  }
  return true;
}

std::optional<std::size_t> Editor::current_segment_start(const char* key) {
  const auto i = keyframes_.current_index();
  if (keyframes_.size() < 4) {
    say(std::string(key) + ": timing needs at least 4 keyframes (there are " + std::to_string(keyframes_.size()) + ")");
    return std::nullopt;
  }
  // List index i is keyframe i - 1; keyframes 0 .. n - 2 start a shown segment.
  if (!i || *i < 1 || *i + 3 > keyframes_.size()) {
    say(std::string(key) + ": " + position_text() + " starts no shown segment (the first and the last two do not)");
    return std::nullopt;
  }
  return i;
}

std::string Editor::segment_text(std::size_t i) const {
  const KeyTiming& own = keyframes_.timing_at(i);
  return "the segment after keyframe " + std::to_string(i + 1) + ": " +
         std::to_string(own.steps.value_or(clock_.steps_per_segment())) + " steps" + (own.steps ? "" : " (S)") +
         ", ease " + ease_text(own);
}

void Editor::retime_current(int delta) {
  const auto i = current_segment_start(delta > 0 ? "}" : "{");
  if (!i) return;
  KeyTiming own = keyframes_.timing_at(*i);
  const int before = own.steps.value_or(clock_.steps_per_segment());
  const int after = std::clamp(before + delta, kMinStepsPerSegment, kMaxStepsPerSegment);
  if (after == before) return say("{: " + segment_text(*i) + "; already at the minimum of 1");
  push_undo({ListEdit::Kind::retime, *i, {}, {own}});
  own.steps = after;
  keyframes_.set_timing(*i, own);
  document_.dirty = true;
  say(segment_text(*i));
}

void Editor::key_curve_panel() {
  panels_.curve = !panels_.curve;
  if (panels_.curve) panels_.dope = false;  // one panel at the top right at a time
  say(std::string("curve panel: ") + (panels_.curve ? "shown (drag a handle to shape the segment's ease)" : "hidden"));
}

std::optional<Editor::CurveSegment> Editor::curve_segment() const {
  const auto i = keyframes_.current_index();
  if (!i || *i < 1 || *i + 3 > keyframes_.size()) return std::nullopt;
  return CurveSegment{*i, keyframes_.timing_at(*i)};
}

// A curve panel handle dragged (0: (x1, y1), 1: (x2, y2)) of the segment that keyframe list index `segment`
// starts: the segment's ease becomes the Bezier curve through it; one undo step a drag.
class Editor::CurveHandleDrag : public Gesture {
 public:
  CurveHandleDrag(Editor& editor, int handle, std::size_t segment) : e_(editor), handle_(handle), segment_(segment) {}
  void move(int x, int y) override;
  bool holds_list() const override { return true; }
  bool release(MouseButton button) override {
    if (button != MouseButton::left) return false;
    if (undo_.taken()) e_.say(e_.segment_text(segment_));
    return true;
  }

 private:
  Editor& e_;
  int handle_;
  std::size_t segment_;
  UndoOnce undo_;
};

// A timeline mark dragged in time: the HUD moves it (drag_keyframe_to_step) and ends it (end_keyframe_drag); one
// undo step a drag.
class Editor::KeyframeDrag : public Gesture {
 public:
  void move(int /*x*/, int /*y*/) override {}
  bool release(MouseButton /*button*/) override { return true; }
  bool holds_list() const override { return true; }
  UndoOnce undo;
};

bool Editor::curve_panel_press(int x, int y) {
  if (!panels_.curve) return false;
  const auto segment = curve_segment();
  const CurvePanelLayout layout(width_);
  if (!segment) return false;
  const auto handles = ease_handles(segment->timing);
  if (!handles) {
    if (!layout.contains(x, y)) return false;
    say("curve panel: the segment after keyframe " + std::to_string(segment->index + 1) +
        " holds; it has no handles (e changes its ease)");
    return true;
  }
  const glm::dvec2 p(x, y);
  const double d0 = glm::length(layout.to_pixel(handles->x1, handles->y1) - p);
  const double d1 = glm::length(layout.to_pixel(handles->x2, handles->y2) - p);
  const int nearer = d1 < d0 ? 1 : 0;
  if (std::min(d0, d1) > CurvePanelLayout::kGrabRadius) return false;
  if (refuse_while_playing("curve handle")) return true;
  gesture_ = std::make_unique<CurveHandleDrag>(*this, nearer, segment->index);
  return true;
}

void Editor::CurveHandleDrag::move(int x, int y) {
  KeyTiming own = e_.keyframes_.timing_at(segment_);
  const auto handles = ease_handles(own);
  if (!handles) return;
  const glm::dvec2 ae = CurvePanelLayout(e_.width_).from_pixel(x, y);
  const double a = std::clamp(ae.x, kBezierXMin, kBezierXMax);
  const double e = std::clamp(ae.y, kBezierYMin, kBezierYMax);
  BezierEase curve = *handles;
  (handle_ == 0 ? curve.x1 : curve.x2) = a;
  (handle_ == 0 ? curve.y1 : curve.y2) = e;
  if (own.ease == Ease::bezier && own.curve == curve) return;
  undo_.take([&] { e_.push_undo({ListEdit::Kind::retime, segment_, {}, {own}}); });
  own.ease = Ease::bezier;
  own.curve = curve;
  e_.keyframes_.set_timing(segment_, own);
  e_.document_.dirty = true;
}

void Editor::key_ease() {
  const auto i = current_segment_start("e");
  if (!i) return;
  KeyTiming own = keyframes_.timing_at(*i);
  push_undo({ListEdit::Kind::retime, *i, {}, {own}});
  own.ease = next_ease(own.ease);
  own.curve = {};  // a curve goes with its ease: 'e' leaves a Bezier curve for the named eases
  keyframes_.set_timing(*i, own);
  document_.dirty = true;
  say(segment_text(*i));
}

bool Editor::drag_keyframe_to_step(std::size_t index, std::int64_t step) {
  if (clock_.playing() || keyframes_.size() < 4) return false;
  // Keyframe j = index - 1 moves when it has a shown segment on each side: j in 1 .. n - 2.
  if (index < 2 || index + 3 > keyframes_.size()) return false;
  const SegmentTiming now = timing();
  const int j = static_cast<int>(index) - 1;
  const std::int64_t before = now.keyframe_step(j - 1), after = now.keyframe_step(j + 1);
  step = std::clamp(step, before + 1, after - 1);
  if (step == now.keyframe_step(j) || after - before < 2) return false;
  auto* drag = dynamic_cast<KeyframeDrag*>(gesture_.get());
  if (!drag) {
    gesture_ = std::make_unique<KeyframeDrag>();
    drag = static_cast<KeyframeDrag*>(gesture_.get());
  }
  drag->undo.take([&] {  // one undo step for the whole drag
    push_undo({ListEdit::Kind::retime, index - 1, {}, {keyframes_.timing_at(index - 1), keyframes_.timing_at(index)}});
  });
  KeyTiming left = keyframes_.timing_at(index - 1), right = keyframes_.timing_at(index);
  left.steps = static_cast<int>(step - before);
  right.steps = static_cast<int>(after - step);
  keyframes_.set_timing(index - 1, left);
  keyframes_.set_timing(index, right);
  document_.dirty = true;
  return true;
}

void Editor::end_keyframe_drag() {
  if (dynamic_cast<KeyframeDrag*>(gesture_.get())) gesture_.reset();
}

const SegmentTiming& Editor::timing() const { return keyframes_.segment_timing(clock_.steps_per_segment()); }

void Editor::pose_scene_at_playback_step() {
  sampled_.resize(playback_.nodes());
  playback_sampler_->sample_step(playback_step(), sampled_);
  frame_to_scene(sampled_, scene_.rbt_nodes);
}

void Editor::pose_scene_at(const AnimationSnapshot& snapshot, const SegmentTiming& timing, double t) {
  sampled_.resize(snapshot.nodes());
  Sampler(snapshot, timing).sample_t(t, sampled_);
  frame_to_scene(sampled_, scene_.rbt_nodes);
}

const AnimationSnapshot& Editor::list_snapshot() const {
  return list_snapshot_.get({keyframes_.revision(), interpolation_, clock_.steps_per_segment()},
                            [&] { return AnimationSnapshot(keyframes_.frames(), interpolation_, timing(), rest_); });
}

Frame Editor::keyframe_values(std::size_t index) const {
  const Keyframe& f = keyframes_.at(index);
  if (f.holds_every_node()) return f.frame();
  return list_snapshot().keyframe(static_cast<int>(index) - 1);
}

double Editor::playback_t() const { return playback_timing_.t_at(playback_step()); }

void Editor::key_play() {
  if (clock_.playing()) {
    clock_.stop();
    // The scene keeps the pose on screen; the keyframe that began this segment becomes current.
    const auto segment = static_cast<std::size_t>(playback_timing_.segment_at(playback_step()));
    keyframes_.set_current_index(segment + 1);
    return say("playback stopped at t = " + format_double(playback_t()) + "; now at " + position_text());
  }
  if (keyframes_.size() < 4) {
    return say("y: playing needs at least 4 keyframes (there are " + std::to_string(keyframes_.size()) + ")");
  }
  playback_timing_ = timing();
  playback_ = AnimationSnapshot(keyframes_.frames(), interpolation_, playback_timing_, rest_);
  playback_sampler_.emplace(playback_, playback_timing_);
  motion_.range_playback = RangePlayback(playback_timing_, shown_range(), motion_.mode);
  clock_.start();
  pose_scene_at_playback_step();
  const KeyRange r = motion_.range_playback.range();
  say("playing t from " + std::to_string(r.first) + " to " + std::to_string(r.last) + " at " +
      std::to_string(clock_.steps_per_segment()) + " steps per segment" +
      (motion_.mode == PlaybackMode::once ? "" : std::string(", ") + playback_mode_display_name(motion_.mode)));
}

void Editor::tick(int steps) {
  for (int i = 0; i < steps && clock_.playing(); ++i) {
    // Once ends at the range's end (step T); the loops run until 'y'.
    const bool once = motion_.range_playback.mode() == PlaybackMode::once;
    const bool ended = clock_.advance(once ? motion_.range_playback.total() : std::numeric_limits<std::int64_t>::max());
    pose_scene_at_playback_step();
    if (ended) {
      const auto range_end = static_cast<std::size_t>(motion_.range_playback.range().last) + 1;
      keyframes_.set_current_index(range_end);
      show_current();
      say("playback finished; now at " + position_text());
    }
  }
}

}  // namespace kf
