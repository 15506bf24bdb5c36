#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "engine/runtime/animation_snapshot.h"
#include "engine/runtime/playback_clock.h"
#include "test_util.h"

namespace kf {
namespace {

// Keyframe j (j = -1 .. n) has translation (10 j, 0, 0) and a rotation of 30 j degrees about z.
AnimationSnapshot make_snapshot(int n) {
  std::vector<Frame> keys;
  for (int j = -1; j <= n; ++j) {
    keys.push_back(Frame{RigTForm(Vec3(10.0 * j, 0, 0), quat_from_axis_angle(Vec3(0, 0, 1), 30.0 * j))});
  }
  return AnimationSnapshot(keys);
}

double angle_about_z(const Quat& q) { return glm::degrees(2 * std::atan2(q.z, q.w)); }

TEST(Interpolator, NeedsFourKeyframes) {
  EXPECT_FALSE(AnimationSnapshot(std::vector<Frame>(3, Frame{RigTForm()})).playable());
  EXPECT_TRUE(AnimationSnapshot(std::vector<Frame>(4, Frame{RigTForm()})).playable());
  EXPECT_EQ(make_snapshot(2).n(), 2);
  EXPECT_EQ(make_snapshot(2).last_t(), 1.0);
}

TEST(Interpolator, KeyframesAreHitExactly) {
  const auto snap = make_snapshot(5);
  for (int j = 0; j <= 4; ++j) {
    const Frame f = snap.frame_at(j);
    EXPECT_EQ(f[0], snap.keyframe(j)[0]) << j;
  }
}

// At an integer t = j the frame is keyframe j itself, bit for bit (compared as bytes, against the list given,
// not through the snapshot), for every node, in both modes: an off-by-one or a blend at alpha 0 shows here.
TEST(Interpolator, KeyframeJIsBitExactAtIntegerTJ) {
  std::mt19937_64 rng(5);
  std::vector<Frame> keys;
  for (int j = -1; j <= 6; ++j) {
    Frame f;
    for (int r = 0; r < 22; ++r) f.push_back(RigTForm(test::random_vec(rng), test::random_unit_quat(rng)));
    keys.push_back(f);
  }
  for (Interpolation mode : {Interpolation::linear, Interpolation::catmull_rom}) {
    const AnimationSnapshot snap(keys, mode);
    for (int j = 0; j <= 5; ++j) {
      const Frame got = snap.frame_at(static_cast<double>(j));
      const Frame& want = keys[static_cast<std::size_t>(j + 1)];  // the list's first element is keyframe -1
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t r = 0; r < want.size(); ++r) {
        EXPECT_EQ(std::memcmp(&got[r].t, &want[r].t, sizeof(Vec3)), 0) << "t = " << j << ", rbt " << r;
        EXPECT_EQ(std::memcmp(&got[r].r, &want[r].r, sizeof(Quat)), 0) << "t = " << j << ", rbt " << r;
      }
    }
  }
}

TEST(Interpolator, EdgesAroundIntegersAndTheEnds) {
  const auto snap = make_snapshot(5);  // shows t in [0, 4]
  const double eps = 1e-9;
  EXPECT_EQ(snap.frame_at(0.0)[0].t.x, 0.0);
  EXPECT_NEAR(snap.frame_at(eps)[0].t.x, 10 * eps, 1e-12);
  EXPECT_NEAR(snap.frame_at(2 - eps)[0].t.x, 20 - 10 * eps, 1e-9);
  EXPECT_NEAR(snap.frame_at(2 + eps)[0].t.x, 20 + 10 * eps, 1e-9);
  EXPECT_NEAR(angle_about_z(snap.frame_at(2 - eps)[0].r), 60.0, 1e-6);
  EXPECT_NEAR(snap.frame_at(2.5)[0].t.x, 25.0, 1e-12);
  EXPECT_NEAR(angle_about_z(snap.frame_at(2.5)[0].r), 75.0, 1e-9);
  EXPECT_NEAR(snap.frame_at(4 - eps)[0].t.x, 40 - 10 * eps, 1e-9);
  EXPECT_EQ(snap.frame_at(4.0)[0], snap.keyframe(4)[0]);
  // Never beyond the shown range: keyframes -1 and n are not shown.
  EXPECT_EQ(snap.frame_at(7.0)[0], snap.keyframe(4)[0]);
  EXPECT_EQ(snap.frame_at(-1.0)[0], snap.keyframe(0)[0]);
}

TEST(Interpolator, OutOfOrderSeeksGiveTheSameFrames) {
  const auto snap = make_snapshot(40);
  const double ts[] = {37.25, 0.5, 12.75, 0.5, 39.0, 3.125, 37.25};
  for (double t : ts) {
    const Frame f = snap.frame_at(t);
    const int i = static_cast<int>(std::floor(t));
    EXPECT_EQ(f[0], lerp(snap.keyframe(i)[0], snap.keyframe(std::min(i + 1, 40))[0], t - i)) << t;
  }
}

TEST(PlaybackClock, StepsPerSegmentRules) {
  PlaybackClock clock;
  EXPECT_EQ(clock.steps_per_segment(), 120);
  clock.slower();
  EXPECT_EQ(clock.steps_per_segment(), 121);
  EXPECT_TRUE(clock.faster());
  EXPECT_TRUE(clock.faster());
  EXPECT_EQ(clock.steps_per_segment(), 119);
  clock.set_steps_per_segment(2);
  EXPECT_TRUE(clock.faster());
  EXPECT_EQ(clock.steps_per_segment(), 1);
  EXPECT_FALSE(clock.faster());
  EXPECT_EQ(clock.steps_per_segment(), 1);
  clock.set_steps_per_segment(-5);
  EXPECT_EQ(clock.steps_per_segment(), 1);
}

TEST(PlaybackClock, TIsStepOverSExactlyAndStopsAtTheEnd) {
  PlaybackClock clock;
  clock.set_steps_per_segment(7);
  clock.start();
  EXPECT_TRUE(clock.playing());
  EXPECT_EQ(clock.t(), 0.0);
  const int last_t = 3;  // n = 4
  int ended_at = -1;
  for (int k = 1; k <= 100; ++k) {
    const bool ended = clock.tick(last_t);
    EXPECT_EQ(clock.t(), static_cast<double>(std::min(k, 21)) / 7.0);
    if (ended) {
      ended_at = k;
      break;
    }
  }
  EXPECT_EQ(ended_at, 21);
  EXPECT_FALSE(clock.playing());
  EXPECT_EQ(clock.t(), 3.0);
  EXPECT_FALSE(clock.tick(last_t));  // a stopped clock does not move
  EXPECT_EQ(clock.step(), 21);
}

TEST(PlaybackClock, ChangingSWhilePlayingKeepsT) {
  PlaybackClock clock;
  clock.start();
  for (int k = 0; k < 60; ++k) clock.tick(10);  // t = 0.5
  clock.set_steps_per_segment(60);
  EXPECT_EQ(clock.step(), 30);
  EXPECT_EQ(clock.t(), 0.5);
}

TEST(PlaybackClock, SeekClamps) {
  PlaybackClock clock;
  clock.seek(1000000, 2);
  EXPECT_EQ(clock.step(), 240);
  clock.seek(-3, 2);
  EXPECT_EQ(clock.step(), 0);
}

}  // namespace
}  // namespace kf
