// The HUD timeline's layout (editor/timeline.h): marks a pixel column apart at most, clicks, keyframes at their
// times.
#include <set>

#include "editor/timeline.h"
#include "editor_harness.h"
#include "tagged_frames.h"

namespace kf::test {
namespace {

// ---- the HUD timeline's layout ----

TEST(Timeline, AtMostOneMarkAPixelColumn) {
  const float x0 = 12, x1 = 500;  // a 512-pixel window's strip
  const auto all = timeline_marks(9, x0, x1);
  EXPECT_EQ(all, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
  for (std::size_t count : {489u, 490u, 1000u, 10000u, 1000000u}) {
    const auto marks = timeline_marks(count, x0, x1);
    EXPECT_LE(marks.size(), static_cast<std::size_t>(x1 - x0) + 1) << count;
    if (count <= 10000) {  // exactly one mark for every column some keyframe falls in
      std::set<float> columns;
      for (std::size_t i = 0; i < count; ++i) columns.insert(std::floor(timeline_mark_x(i, count, x0, x1)));
      EXPECT_EQ(marks.size(), columns.size()) << count;
    }
    EXPECT_EQ(marks.front(), 0u);
    for (std::size_t k = 1; k < marks.size(); ++k) {
      const float a = std::floor(timeline_mark_x(marks[k - 1], count, x0, x1));
      const float b = std::floor(timeline_mark_x(marks[k], count, x0, x1));
      EXPECT_LT(a, b) << count << ": two marks in column " << a;
    }
  }
}

TEST(Timeline, AClickSelectsTheNearestMarkWithinTheRadius) {
  EXPECT_EQ(timeline_pick(3, 20, 492, 20, 6), 0u);
  EXPECT_EQ(timeline_pick(3, 20, 492, 259, 6), 1u);
  EXPECT_EQ(timeline_pick(3, 20, 492, 140, 6), std::nullopt);
  EXPECT_EQ(timeline_pick(0, 20, 492, 20, 6), std::nullopt);
  // With 10,000 keyframes many marks lie within the radius: one click still selects one keyframe.
  EXPECT_EQ(timeline_pick(10000, 20, 492, 256, 6), 5000u);
}

TEST(Timeline, KeyframesStandAtTheirTimes) {
  const float x0 = 12, x1 = 500;
  const SegmentTiming even(9, {}, 120);
  const TimelineLayout plain(9, x0, x1, even);
  for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(plain.x(i), timeline_mark_x(i, 9, x0, x1)) << i;
  // A list of 7 (keyframes 0 .. 4 shown) with C = 0, 30, 130, 140, 190.
  std::vector<KeyTiming> own(7);
  own[1] = {30, Ease::linear};
  own[3] = {10, Ease::hold};
  own[4] = {50, Ease::out};
  const SegmentTiming timed(7, own, 100);
  const TimelineLayout layout(7, x0, x1, timed);
  const float a = layout.range_begin(), b = layout.range_end();
  EXPECT_EQ(layout.x(0), x0);  // the neighbours stay at the ends
  EXPECT_EQ(layout.x(6), x1);
  EXPECT_FLOAT_EQ(layout.x(1), a);
  EXPECT_FLOAT_EQ(layout.x(2), a + (b - a) * 30.0f / 190.0f);
  EXPECT_FLOAT_EQ(layout.x(4), a + (b - a) * 140.0f / 190.0f);
  EXPECT_FLOAT_EQ(layout.x(5), b);
  EXPECT_EQ(layout.pick(layout.x(3) + 2, 6), 3u);
  EXPECT_EQ(layout.pick(layout.x(3) - 20, 6), std::nullopt);  // keyframe 3 is 22 px before keyframe 4
  for (std::int64_t k : {0, 30, 99, 140, 190}) EXPECT_EQ(layout.step_at(layout.x_of_step(k)), k);
  EXPECT_EQ(layout.marks().size(), 7u);
}

}  // namespace
}  // namespace kf::test
