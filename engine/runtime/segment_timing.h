#pragma once
// Keyframes at their own times (docs/manual.md, "Timing and easing"): segment j, from keyframe j to j + 1, takes
// s_j steps (the keyframe's own `steps`, else S) and eases through it. With C_0 = 0 and C_{j+1} = C_j + s_j,
// playback step k (C_j <= k < C_{j+1}) shows t = j + e_j((k - C_j) / s_j), and step C_{n-1} shows t = n - 1.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace kf {

// A segment's ease: one of the named ones, or a Bezier curve (docs/formats.md).
enum class Ease { linear, in, out, in_out, hold, bezier };
// The named eases, in 'e''s cycle.
inline constexpr Ease kEases[] = {Ease::linear, Ease::in, Ease::out, Ease::in_out, Ease::hold};

// The CSS cubic-bezier curve from (0, 0) to (1, 1) with control points (x1, y1) and (x2, y2): x1, x2 in [0, 1],
// y1, y2 in [-1, 2] (so x is monotone and the ease is y where x = a).
struct BezierEase {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  bool operator==(const BezierEase&) const = default;
};
inline constexpr double kBezierXMin = 0.0, kBezierXMax = 1.0, kBezierYMin = -1.0, kBezierYMax = 2.0;
// The curve's y where its x is a (a clamped to [0, 1]), a solved to 1e-12 (Newton from a, then bisection, as
// WebKit's UnitBezier does); e(0) = 0 and e(1) = 1 exactly.
double bezier_value(const BezierEase& curve, double a);
// The t in [0, 1] at which the curve's x is a (|x(t) - a| under 1e-12), and x(t) itself (for tests).
double bezier_solve_x(const BezierEase& curve, double a);
double bezier_x(const BezierEase& curve, double t);
// The control points of the named eases but hold, which give their formulas exactly: linear (1/3, 1/3, 2/3, 2/3),
// in (1/3, 0, 2/3, 1/3), out (1/3, 2/3, 2/3, 1), in_out (1/3, 0, 2/3, 1).
BezierEase bezier_of(Ease named);

// The ease of a named segment at a in [0, 1]: linear a, in a^2, out 1 - (1 - a)^2, in_out a^2 (3 - 2a), hold 0
// (a < 1).
double ease_value(Ease ease, double a);
const char* ease_name(Ease ease);  // "linear", "in", "out", "in_out", "hold" (the spelling in files), "bezier"
std::optional<Ease> ease_from_name(std::string_view name);  // the named eases only

// What a keyframe says about the segment that starts at it.
struct KeyTiming {
  std::optional<int> steps;  // 1 .. kMaxStepsPerSegment; nothing: S
  Ease ease = Ease::linear;
  BezierEase curve;  // when ease is bezier; zero otherwise
  bool operator==(const KeyTiming&) const = default;
};
// The ease of a keyframe's segment at a: its named ease's formula, or its curve.
double ease_value(const KeyTiming& timing, double a);

// The timing of a whole animation for playback: built once (O(n)), then a step's t costs O(log n).
class SegmentTiming {
 public:
  SegmentTiming() = default;
  // `timing` is per keyframe of the list (-1 .. n) or empty (all default); S is the default step count.
  SegmentTiming(std::size_t list_size, const std::vector<KeyTiming>& timing, int steps_per_segment);

  int n() const { return n_; }  // shown keyframes 0 .. n - 1
  // C_{n-1}: the step that shows t = n - 1, the end of the animation.
  std::int64_t last_step() const { return last_step_; }
  // C_j, the step at which keyframe j is shown (j = 0 .. n - 1).
  std::int64_t keyframe_step(int j) const {
    return j + 1 == n_ ? last_step_ : segments_.at(static_cast<std::size_t>(j)).start;
  }
  Ease segment_ease(int j) const { return segments_.at(static_cast<std::size_t>(j)).ease; }
  // Keyframe j's ease (its named formula or its curve) at a in [0, 1]; j = 0 .. n - 2.
  double ease_at(int j, double a) const { return eased(segments_.at(static_cast<std::size_t>(j)), a); }
  // The step, with a fraction, at which segment j's linear run of steps is at t (j = floor(t)): C_j + (t - j) s_j,
  // the inverse of t_at where the segment is linear; C_{n-1} from t = n - 1 on. What a scrub to a timeline
  // position samples the channels of a list with gaps at.
  double step_of(double t) const;
  // Segment j's curve, when its ease is bezier.
  const BezierEase& segment_curve(int j) const { return curves_.at(segments_.at(static_cast<std::size_t>(j)).curve); }
  // The segment that step k lies in (0 .. n - 2), for k clamped to [0, C_{n-1}]: O(1) through the spans, a
  // binary search between two of them at worst.
  int segment_at(std::int64_t k) const;
  // A guess at segment_at(k) from one table read (the first segment of k's span; k / S when uniform): at or just
  // before the answer, for asking for the keyframes' memory early.
  int segment_hint(std::int64_t k) const;
  // t shown at step k, clamped to [0, C_{n-1}]. Without own steps or eases it is k / S exactly, as it always was.
  double t_at(std::int64_t k) const;
  // The same, with `segment` the segment of the step asked for before (any value at first): a step in the same
  // segment or the next, as playback order asks, costs one or two compares; it is then the segment of k. The
  // answer is t_at(k)'s, bit for bit.
  double t_at(std::int64_t k, int& segment) const;
  // Whether step k lies in segment j (C_j <= k < C_{j+1}); false for a j that is not a segment.
  bool holds(std::int64_t k, int j) const {
    if (j < 0 || j >= static_cast<int>(segments_.size())) return false;
    const Segment& s = segments_[static_cast<std::size_t>(j)];
    return s.start <= k && k < s.start + s.steps;
  }
  // The step of `to` at the same place in the same segment as step k here (when S or a count changes while
  // playing): C'_j + (k - C_j) * s'_j / s_j, rounded down.
  std::int64_t rescaled_step(std::int64_t k, const SegmentTiming& to) const;
  bool uniform() const { return irregular_ == 0; }

  // The list's positions [index, index + removed) replaced by `added` keyframes with that timing (the edit
  // KeyframeList::splice makes), made on the table in place where the edit keeps the total steps (K's split, D's
  // merge, a dope-sheet move, their undo): afterwards it answers as the constructor's table for the list after the
  // edit does. It costs the edit's segments and spans, a move of the segments after it and an add to each later
  // span's entry; no table is made. False, the table unchanged, where the total changes (every later start would
  // move), where the edit reaches a keyframe without a segment of its own (keyframe -1, the last shown one,
  // keyframe n) other than by replacing it in place, or where it leaves fewer than two shown keyframes: then the
  // table must be built again.
  bool splice(std::size_t index, std::size_t removed, std::span<const KeyTiming> added);

 private:
  // The span that step k (in [0, C_{n-1}]) lies in.
  std::size_t span_of(std::int64_t k) const;
  // Segment j: where it starts (C_j), its steps and its ease, together so a sample touches one cache line; a
  // Bezier segment's curve is in curves_.
  struct Segment {
    std::int64_t start;
    int steps;
    Ease ease;
    std::uint32_t curve;  // index into curves_ when ease is bezier
  };
  Segment segment_of(const KeyTiming& own, std::int64_t start);  // its curve added to curves_
  bool irregular(const Segment& s) const { return s.steps != steps_per_segment_ || s.ease != Ease::linear; }
  void build_spans();  // as many spans as segments, each entry found
  // span_first_[b] for the spans whose first steps lie in [from, to), from segment `j` on (the spans are in step
  // order, so one pass).
  void fill_spans(std::int64_t from, std::int64_t to, std::size_t j);
  double eased(const Segment& s, double a) const {
    return s.ease == Ease::bezier ? bezier_value(curves_[s.curve], a) : ease_value(s.ease, a);
  }
  std::vector<Segment> segments_;  // 0 .. n - 2
  std::vector<BezierEase> curves_;
  int n_ = 0;
  std::int64_t last_step_ = 0;
  // The segment at the start of each of as many equal spans of steps as there are segments (within a factor of two
  // after edits: splice): a step's segment is then found between two neighbouring entries, in O(1) for any timing a
  // person makes (O(log n) at worst).
  std::vector<std::uint32_t> span_first_;
  int steps_per_segment_ = 1;
  std::size_t irregular_ = 0;  // segments not S steps and linear (none: uniform, t = k / S)
  std::size_t beziers_ = 0;    // segments with a curve (curves_ holds more after edits, compacted now and then)
};

}  // namespace kf
