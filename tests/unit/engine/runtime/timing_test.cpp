// Keyframes at their own times and eases (docs/manual.md, "Timing and easing"): the map from a playback step k to
// t, against the formulas, at the segment ends and inside.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "editor/display_names.h"
#include "engine/runtime/animation_snapshot.h"
#include "engine/runtime/sampler.h"
#include "engine/runtime/segment_timing.h"

namespace kf {
namespace {

// The Bezier solver against many random curves: the x residual at the answer under 1e-12, the answer's t monotone
// in a, e(0) = 0 and e(1) = 1 exactly, and e(a) = y(t) of the curve written out here from its control points.
TEST(BezierEase, SolvesXTo1e12AndIsMonotoneInA) {
  std::mt19937 rng(37);
  std::uniform_real_distribution<double> x01(0.0, 1.0), y(-1.0, 2.0);
  for (int round = 0; round < 2000; ++round) {
    BezierEase c{x01(rng), y(rng), x01(rng), y(rng)};
    if (round % 10 == 0) c = {0.0, y(rng), 1.0, y(rng)};  // the extremes of x: flat ends
    if (round % 10 == 1) c = {1.0, 0.0, 0.0, 1.0};
    EXPECT_EQ(bezier_value(c, 0.0), 0.0);
    EXPECT_EQ(bezier_value(c, 1.0), 1.0);
    double last_t = -1.0;
    for (int i = 0; i <= 200; ++i) {
      const double a = i / 200.0;
      const double t = bezier_solve_x(c, a);
      ASSERT_LT(std::abs(bezier_x(c, t) - a), 1e-12) << "curve " << round << " at a = " << a;
      ASSERT_GE(t, last_t) << "curve " << round << " at a = " << a;
      last_t = t;
      // y(t) = 3 (1 - t)^2 t y1 + 3 (1 - t) t^2 y2 + t^3.
      const double want = 3 * (1 - t) * (1 - t) * t * c.y1 + 3 * (1 - t) * t * t * c.y2 + t * t * t;
      if (i > 0 && i < 200) {
        ASSERT_NEAR(bezier_value(c, a), want, 1e-12) << "curve " << round << " at a = " << a;
      }
    }
  }
}

// The named eases but hold are Bezier curves: their control points give their formulas to 1e-15.
TEST(BezierEase, TheNamedEasesControlPointsGiveTheirFormulas) {
  for (const Ease e : {Ease::linear, Ease::in, Ease::out, Ease::in_out}) {
    for (int i = 0; i <= 1000; ++i) {
      const double a = i / 1000.0;
      ASSERT_NEAR(bezier_value(bezier_of(e), a), ease_value(e, a), 1e-15) << ease_name(e) << " at " << a;
    }
  }
}

// A Bezier segment in the timing: t at each step is j + e(a) of its curve, the named segments keep their
// formulas bit for bit, and 'e' leaves a curve for linear.
TEST(BezierEase, PlaybackStepsFollowTheCurve) {
  std::vector<KeyTiming> timing(6);
  const BezierEase curve{0.42, 0.0, 0.58, 1.0};
  timing[2] = {std::nullopt, Ease::bezier, curve};
  timing[3] = {std::nullopt, Ease::in};
  const SegmentTiming t(6, timing, 10);  // segments 0 (linear), 1 (the curve), 2 (in)
  EXPECT_FALSE(t.uniform());
  EXPECT_EQ(t.segment_ease(1), Ease::bezier);
  EXPECT_EQ(t.segment_curve(1), curve);
  for (int k = 10; k < 20; ++k) {
    const double a = (k - 10) / 10.0;
    EXPECT_EQ(t.t_at(k), 1.0 + bezier_value(curve, a)) << k;
    const double u = bezier_solve_x(curve, a);
    EXPECT_NEAR(t.t_at(k), 1.0 + 3 * (1 - u) * u * u + u * u * u, 1e-12) << k;
  }
  for (int k = 20; k < 30; ++k) EXPECT_EQ(t.t_at(k), 2.0 + ease_value(Ease::in, (k - 20) / 10.0)) << k;
  EXPECT_EQ(next_ease(Ease::bezier), Ease::linear);
  EXPECT_EQ(ease_text(timing[2]), "[0.42, 0, 0.58, 1]");
}

TEST(Ease, EachFormulaAtTheEndsAndInside) {
  for (Ease e : {Ease::linear, Ease::in, Ease::out, Ease::in_out}) {
    EXPECT_EQ(ease_value(e, 0.0), 0.0) << ease_name(e);
    EXPECT_EQ(ease_value(e, 1.0), 1.0) << ease_name(e);
  }
  EXPECT_EQ(ease_value(Ease::hold, 0.0), 0.0);
  EXPECT_EQ(ease_value(Ease::hold, 0.999), 0.0);
  EXPECT_EQ(ease_value(Ease::hold, 1.0), 1.0);
  for (double a : {0.1, 0.25, 0.5, 0.9}) {
    EXPECT_DOUBLE_EQ(ease_value(Ease::linear, a), a);
    EXPECT_DOUBLE_EQ(ease_value(Ease::in, a), a * a);
    EXPECT_DOUBLE_EQ(ease_value(Ease::out, a), 1 - (1 - a) * (1 - a));
    EXPECT_DOUBLE_EQ(ease_value(Ease::in_out, a), a * a * (3 - 2 * a));
  }
  EXPECT_DOUBLE_EQ(ease_value(Ease::in_out, 0.5), 0.5);
  for (Ease e : kEases) EXPECT_EQ(ease_from_name(ease_name(e)), e);
  EXPECT_FALSE(ease_from_name("bouncy"));
  EXPECT_EQ(next_ease(Ease::hold), Ease::linear);
  EXPECT_EQ(next_ease(Ease::linear), Ease::in);
}

// Without own steps or eases, step k shows t = k / S exactly: files without the fields play as before.
// A list of three (one shown keyframe) has no segment: its timing is step 0 alone.
TEST(SegmentTiming, OneShownKeyframeHasNoSegment) {
  const SegmentTiming t(3, {}, 10);
  EXPECT_EQ(t.n(), 1);
  EXPECT_EQ(t.last_step(), 0);
  EXPECT_EQ(t.keyframe_step(0), 0);
}

TEST(SegmentTiming, UniformIsKOverSBitForBit) {
  const SegmentTiming t(9, {}, 120);  // keyframes -1 .. 7: shown 0 .. 6
  EXPECT_TRUE(t.uniform());
  EXPECT_EQ(t.n(), 7);
  EXPECT_EQ(t.last_step(), 720);
  for (std::int64_t k : {0, 1, 119, 120, 121, 359, 719, 720}) {
    EXPECT_EQ(t.t_at(k), static_cast<double>(k) / 120) << k;
  }
  EXPECT_EQ(t.t_at(-5), 0.0);
  EXPECT_EQ(t.t_at(9999), 6.0);
}

// Keyframes 0..3 (a list of 6: -1..4); segment 0 takes 30 steps, segment 1 the default 100 and eases in,
// segment 2 holds for 10 steps. Keyframe 3 (n - 1) and keyframe 4 (n) start no shown segment: theirs are ignored.
TEST(SegmentTiming, OwnStepsAndEasesFollowTheFormula) {
  std::vector<KeyTiming> timing(6);
  timing[1] = {30, Ease::linear};
  timing[2] = {std::nullopt, Ease::in};
  timing[3] = {10, Ease::hold};
  timing[4] = {std::nullopt, Ease::out};
  timing[5] = {7, Ease::in};
  const SegmentTiming t(6, timing, 100);
  EXPECT_FALSE(t.uniform());
  EXPECT_EQ(t.n(), 4);  // a list of 6 is keyframes -1 .. 4, shown 0 .. 3
  EXPECT_EQ(t.keyframe_step(0), 0);
  EXPECT_EQ(t.keyframe_step(1), 30);
  EXPECT_EQ(t.keyframe_step(2), 130);
  EXPECT_EQ(t.keyframe_step(3), 140);
  EXPECT_EQ(t.last_step(), 140);
  EXPECT_EQ(t.t_at(0), 0.0);
  EXPECT_DOUBLE_EQ(t.t_at(15), 0.5);
  EXPECT_EQ(t.t_at(30), 1.0);                     // each keyframe shown exactly at its own step
  EXPECT_DOUBLE_EQ(t.t_at(80), 1.0 + 0.5 * 0.5);  // eased in
  EXPECT_EQ(t.t_at(129), 1.0 + 0.99 * 0.99);
  EXPECT_EQ(t.t_at(130), 2.0);
  EXPECT_EQ(t.t_at(139), 2.0);  // held
  EXPECT_EQ(t.t_at(140), 3.0);  // the end
  EXPECT_EQ(t.segment_at(0), 0);
  EXPECT_EQ(t.segment_at(29), 0);
  EXPECT_EQ(t.segment_at(30), 1);
  EXPECT_EQ(t.segment_at(140), 2);
}

TEST(SegmentTiming, ARescaledStepKeepsItsPlaceInItsSegment) {
  const SegmentTiming a(9, {}, 120), b(9, {}, 119);
  for (std::int64_t k : {0, 1, 100, 240, 719, 720}) EXPECT_EQ(a.rescaled_step(k, b), k * 119 / 120) << k;
  std::vector<KeyTiming> own(9);
  own[2] = {40, Ease::linear};
  const SegmentTiming c(9, own, 120), d(9, own, 121);
  EXPECT_EQ(c.rescaled_step(120 + 20, d), 121 + 20);  // half way through the 40-step segment stays half way
  EXPECT_EQ(c.rescaled_step(160 + 60, d), 161 + 60 * 121 / 120);
}

// The spans that find a step's segment agree with a plain search, for even, random and lopsided timings, and the t
// of every step, with eases of every kind, is the formula's bit for bit: j + e_j((k - C_j) / s_j).
TEST(SegmentTiming, TheSegmentOfEveryStepIsTheOneItLiesIn) {
  std::mt19937 rng(9);
  for (int round = 0; round < 30; ++round) {
    const std::size_t list = 4 + rng() % 60;
    std::vector<KeyTiming> timing(list);
    for (auto& own : timing) {
      const int kind = static_cast<int>(rng() % 3);
      if (kind == 1) own.steps = 1 + static_cast<int>(rng() % 7);
      if (kind == 2) own.steps = 1 + static_cast<int>(rng() % 3000);  // lopsided: a few long segments
      own.ease = kEases[rng() % std::size(kEases)];
    }
    const SegmentTiming t(list, timing, 1 + static_cast<int>(rng() % 50));
    int j = 0;
    for (std::int64_t k = 0; k <= t.last_step(); ++k) {
      while (j + 2 < t.n() && t.keyframe_step(j + 1) <= k) ++j;
      ASSERT_EQ(t.segment_at(k), j) << "round " << round << ", step " << k;
      const double want =
          k == t.last_step()
              ? t.n() - 1
              : j + ease_value(t.segment_ease(j), static_cast<double>(k - t.keyframe_step(j)) /
                                                      static_cast<double>(t.keyframe_step(j + 1) - t.keyframe_step(j)));
      ASSERT_EQ(t.t_at(k), want) << "round " << round << ", step " << k;
      // The guess that asks for the keyframes' memory early is never past the answer.
      ASSERT_LE(t.segment_hint(k), j) << "round " << round << ", step " << k;
      ASSERT_GE(t.segment_hint(k), 0);
    }
  }
}

// A table kept up to date by splices answers as the timing written out here from the list's own KeyTimings does:
// C_0 = 0, C_{j+1} = C_j + (steps or S), t = j + e_j((k - C_j) / s_j), the segment of every step, the hint never
// past it, uniform exactly when every segment is S steps and linear. Random edits of every kind the list makes: K's
// split, D's merge and keyframes at the ends replaced in place (the total kept: the table must follow each), and
// insertions, removals and a segment retimed anywhere (the table may refuse those; it is then built again, as
// KeyframeList does).
TEST(SegmentTiming, ASplicedTableAnswersAsTheListsTimingSays) {
  std::mt19937 rng(41);
  const auto random_timing = [&] {
    KeyTiming own;
    const int kind = static_cast<int>(rng() % 4);
    if (kind == 1) own.steps = 1 + static_cast<int>(rng() % 7);
    if (kind == 2) own.steps = 1 + static_cast<int>(rng() % 300);
    own.ease = rng() % 5 == 0 ? Ease::bezier : kEases[rng() % std::size(kEases)];
    if (own.ease == Ease::bezier)
      own.curve = {0.1 * static_cast<int>(rng() % 10), 0.5, 0.3, 0.1 * static_cast<int>(rng() % 20)};
    return own;
  };
  int refused = 0, followed = 0;
  for (int round = 0; round < 40; ++round) {
    const int s = 1 + static_cast<int>(rng() % 12);
    std::vector<KeyTiming> list(4 + rng() % 30);
    if (round % 2 == 1) {
      for (auto& own : list) own = random_timing();
    }
    SegmentTiming table(list.size(), list, s);
    for (int edit = 0; edit < 60; ++edit) {
      const std::size_t n = list.size() - 2;
      std::size_t index = 0, removed = 0;
      std::vector<KeyTiming> added;
      bool keeps_total = true;
      const int kind = static_cast<int>(rng() % 6);
      if (kind == 0 && n >= 3) {  // K: segment j split at a step inside it, the total kept
        const int j = static_cast<int>(rng() % (n - 1));
        const int steps = list[static_cast<std::size_t>(j) + 1].steps.value_or(s);
        if (steps < 2) continue;
        const int left = 1 + static_cast<int>(rng() % static_cast<unsigned>(steps - 1));
        index = static_cast<std::size_t>(j) + 1;
        removed = 1;
        KeyTiming first = list[index];
        first.steps = left;
        added = {first, KeyTiming{steps - left}};
      } else if (kind == 1 && n >= 4) {  // D: keyframe j >= 1 removed, its steps added to the segment before it
        const std::size_t j = 1 + rng() % (n - 3);
        KeyTiming before = list[j];
        before.steps = list[j].steps.value_or(s) + list[j + 1].steps.value_or(s);
        index = j;
        removed = 2;
        added = {before};
      } else if (kind == 5) {  // an end's two keyframes replaced in place (an undo there), its one segment's steps kept
        const bool first = rng() % 2 == 0;
        index = first ? 0 : list.size() - 2;
        removed = 2;
        KeyTiming kept = random_timing();
        kept.steps = list[1].steps.value_or(s);
        added = first ? std::vector<KeyTiming>{random_timing(), kept} : std::vector<KeyTiming>{random_timing(), {}};
      } else if (kind == 2) {  // n: a keyframe inserted anywhere, the ends too
        index = rng() % (list.size() + 1);
        added = {random_timing()};
        keeps_total = false;
      } else if (kind == 3 && list.size() > 4) {  // d: a keyframe removed anywhere
        index = rng() % list.size();
        removed = 1;
        keeps_total = false;
      } else {  // a keyframe's timing set ('e', '[', ']', the timeline's drag)
        index = rng() % list.size();
        removed = 1;
        added = {random_timing()};
        keeps_total = false;
      }
      const auto at = list.begin() + static_cast<std::ptrdiff_t>(index);
      list.erase(at, at + static_cast<std::ptrdiff_t>(removed));
      list.insert(list.begin() + static_cast<std::ptrdiff_t>(index), added.begin(), added.end());
      const std::string where = "round " + std::to_string(round) + ", edit " + std::to_string(edit);
      if (table.splice(index, removed, added)) {
        ++followed;
      } else {
        ASSERT_FALSE(keeps_total) << where << ": an edit that keeps the total refused";
        ++refused;
        table = SegmentTiming(list.size(), list, s);
      }
      // The timing the list says, written out.
      std::vector<std::int64_t> c{0};
      bool uniform = true;
      for (std::size_t j = 1; j + 2 < list.size(); ++j) {
        const int steps = list[j].steps.value_or(s);
        if (steps != s || list[j].ease != Ease::linear) uniform = false;
        c.push_back(c.back() + steps);
      }
      ASSERT_EQ(table.n(), static_cast<int>(list.size()) - 2) << where;
      ASSERT_EQ(table.last_step(), c.back()) << where;
      ASSERT_EQ(table.uniform(), uniform) << where;
      int j = 0;
      for (std::int64_t k = 0; k <= c.back(); ++k) {
        while (j + 2 < static_cast<int>(c.size()) && c[static_cast<std::size_t>(j) + 1] <= k) ++j;
        ASSERT_EQ(table.segment_at(k), j) << where << ", step " << k;
        ASSERT_LE(table.segment_hint(k), j) << where << ", step " << k;
        const auto js = static_cast<std::size_t>(j);
        const double want =
            k == c.back() ? static_cast<double>(c.size() - 1)
            : uniform
                ? static_cast<double>(k) / s
                : j + ease_value(list[js + 1], static_cast<double>(k - c[js]) / static_cast<double>(c[js + 1] - c[js]));
        ASSERT_EQ(table.t_at(k), want) << where << ", step " << k;
      }
      for (std::size_t i = 0; i < c.size(); ++i) ASSERT_EQ(table.keyframe_step(static_cast<int>(i)), c[i]) << where;
    }
  }
  // Both kinds of edit were made many times: those the table follows and those it refuses.
  EXPECT_GT(followed, 500);
  EXPECT_GT(refused, 300);
}

// frame_at_step, which asks for the guessed segment's keyframes first, gives exactly frame_at(t_at(k)) at every
// step of uniform and of timed, eased animations, linear and Catmull-Rom.
TEST(SegmentTiming, TheFrameAtAStepIsTheFrameAtItsT) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-2, 2);
  for (const Interpolation mode : {Interpolation::linear, Interpolation::catmull_rom}) {
    for (const bool timed : {false, true}) {
      const std::size_t list = 12;
      std::vector<Frame> keys(list, Frame(3));
      for (auto& f : keys) {
        for (auto& r : f)
          r = RigTForm(Vec3(u(rng), u(rng), u(rng)), glm::normalize(Quat(u(rng), u(rng), u(rng), u(rng))));
      }
      std::vector<KeyTiming> timing(list);
      if (timed) {
        for (std::size_t i = 0; i < list; ++i) timing[i] = {1 + static_cast<int>(rng() % 40), kEases[i % 5]};
      }
      const AnimationSnapshot snap(keys, mode);
      const SegmentTiming t(list, timing, 17);
      EXPECT_EQ(t.uniform(), !timed);
      for (std::int64_t k = -3; k <= t.last_step() + 3; ++k) {
        const Frame want = snap.frame_at(t.t_at(k)), got = frame_at_step(snap, t, k);
        for (std::size_t i = 0; i < want.size(); ++i) {
          ASSERT_EQ(got[i].t, want[i].t) << "step " << k;
          ASSERT_EQ(got[i].r, want[i].r) << "step " << k;
        }
      }
    }
  }
}

// A Sampler (one reader's context, remembering the last step's segment) samples into the caller's memory exactly
// what frame_at_step gives, in playback order, backwards, at random and after a jump; for a scene of any number
// of nodes (1, 22, 100), and the same whichever order the steps come in.
TEST(Sampler, EveryStepInAnyOrderIsTheFrameAtItsStep) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-2, 2);
  for (const std::size_t nodes : {std::size_t{1}, std::size_t{22}, std::size_t{100}}) {
    for (const Interpolation mode : {Interpolation::linear, Interpolation::catmull_rom}) {
      const std::size_t list = 9;
      std::vector<Frame> keys(list, Frame(nodes));
      for (auto& f : keys) {
        for (auto& r : f)
          r = RigTForm(Vec3(u(rng), u(rng), u(rng)), glm::normalize(Quat(u(rng), u(rng), u(rng), u(rng))));
      }
      std::vector<KeyTiming> timing(list);
      for (std::size_t i = 0; i < list; ++i) timing[i] = {1 + static_cast<int>(rng() % 30), kEases[i % 5]};
      const AnimationSnapshot snap(keys, mode);
      ASSERT_EQ(snap.nodes(), nodes);
      const SegmentTiming t(list, timing, 17);
      std::vector<std::int64_t> order;
      for (std::int64_t k = -2; k <= t.last_step() + 2; ++k) order.push_back(k);  // playback order
      for (std::int64_t k = t.last_step(); k >= 0; --k) order.push_back(k);       // backwards
      for (int i = 0; i < 300; ++i)
        order.push_back(static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(t.last_step() + 1)));
      Sampler sampler(snap, t);
      Frame pose(nodes);
      for (const std::int64_t k : order) {
        sampler.sample_step(k, pose);
        const Frame want = frame_at_step(snap, t, k);
        for (std::size_t i = 0; i < nodes; ++i) {
          ASSERT_EQ(pose[i].t, want[i].t) << nodes << " nodes, step " << k;
          ASSERT_EQ(pose[i].r, want[i].r) << nodes << " nodes, step " << k;
        }
      }
    }
  }
}

// The cursor form of t_at gives t_at's answer bit for bit whatever segment it is handed, and leaves the segment of
// the step in it.
TEST(SegmentTiming, TheCursorFormIsTAtAndFindsTheSegment) {
  std::mt19937 rng(31);
  std::vector<KeyTiming> timing(20);
  for (auto& k : timing) k = {1 + static_cast<int>(rng() % 25), kEases[rng() % 5]};
  const SegmentTiming t(20, timing, 12);
  for (int round = 0; round < 2000; ++round) {
    const auto k = static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(t.last_step() + 1));
    int segment = static_cast<int>(rng() % 40) - 10;  // any value, even one that is no segment
    ASSERT_EQ(t.t_at(k, segment), t.t_at(k)) << "step " << k;
    if (k < t.last_step()) {
      ASSERT_EQ(segment, t.segment_at(k)) << "step " << k;
    }
  }
}

// Sampling writes into the caller's span, which must be one RBT per node: another size is refused, not overrun.
TEST(AnimationSnapshot, SamplingIntoASpanOfTheWrongSizeIsRefused) {
  const AnimationSnapshot snap(std::vector<Frame>(5, Frame(4)));
  Frame small(3), large(5), right(4);
  EXPECT_THROW(snap.sample(0.5, small), std::logic_error);
  EXPECT_THROW(snap.sample(0.5, large), std::logic_error);
  EXPECT_NO_THROW(snap.sample(0.5, right));
}

}  // namespace
}  // namespace kf
