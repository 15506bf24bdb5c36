// Catmull-Rom interpolation (the course's Part II): exact at the keyframes, C1 across them, and equal to an
// independent evaluation of the formulas (Bernstein form for translations; axis-angle powers for rotations).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/runtime/animation_snapshot.h"
#include "test_util.h"

namespace kf {
namespace {

AnimationSnapshot random_snapshot(int keys, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<Frame> frames;
  Quat q = test::random_unit_quat(rng);
  for (int i = 0; i < keys; ++i) {
    // Neighbouring rotations within about 60 degrees, as posed animation keyframes are.
    q = glm::normalize(quat_from_axis_angle(test::random_vec(rng), 60.0 * (i % 3 + 1) / 3.0) * q);
    frames.push_back(Frame{RigTForm(test::random_vec(rng), q), RigTForm(test::random_vec(rng))});
  }
  return AnimationSnapshot(frames, Interpolation::catmull_rom);
}

// An independent evaluation: Bernstein polynomials for translations; for rotations the same control points
// built from glm's angle-axis, and de Casteljau with glm::slerp (shortest path, as cn does).
RigTForm reference(const RigTForm& b, const RigTForm& c0, const RigTForm& c1, const RigTForm& a, double s) {
  const Vec3 d = c0.t + (c1.t - b.t) / 6.0, e = c1.t - (a.t - c0.t) / 6.0;
  const double u = 1 - s;
  const Vec3 t = u * u * u * c0.t + 3 * u * u * s * d + 3 * u * s * s * e + s * s * s * c1.t;
  auto power = [](Quat q, double x) {
    if (q.w < 0) q = -q;
    const double angle = glm::angle(q);
    if (angle == 0.0) return Quat(1, 0, 0, 0);
    return glm::angleAxis(angle * x, glm::axis(q));
  };
  const Quat qd = power(c1.r * glm::conjugate(b.r), 1.0 / 6) * c0.r;
  const Quat qe = power(a.r * glm::conjugate(c0.r), -1.0 / 6) * c1.r;
  auto sl = [](const Quat& x, const Quat& y, double k) { return glm::slerp(x, y, k); };
  const Quat q01 = sl(c0.r, qd, s), q12 = sl(qd, qe, s), q23 = sl(qe, c1.r, s);
  return {t, sl(sl(q01, q12, s), sl(q12, q23, s), s)};
}

TEST(CatmullRom, ExactAtTheKeyframes) {
  const auto snap = random_snapshot(8, 1);  // n = 6: keyframes 0..5 shown
  for (int j = 0; j <= 5; ++j) {
    const Frame f = snap.frame_at(j);
    EXPECT_EQ(f[0], snap.keyframe(j)[0]) << j;
    EXPECT_EQ(f[1], snap.keyframe(j)[1]) << j;
  }
}

TEST(CatmullRom, AgreesWithAnIndependentEvaluation) {
  const auto snap = random_snapshot(10, 2);
  for (double t = 0.0; t < snap.last_t(); t += 0.0625) {
    const int i = static_cast<int>(std::floor(t));
    const double s = t - i;
    const RigTForm want =
        reference(snap.keyframe(i - 1)[0], snap.keyframe(i)[0], snap.keyframe(i + 1)[0], snap.keyframe(i + 2)[0], s);
    const RigTForm got = snap.frame_at(t)[0];
    EXPECT_LT(test::max_abs(got.t, want.t), 1e-12) << t;
    EXPECT_LT(test::quat_distance_up_to_sign(got.r, want.r), 1e-9) << t;
  }
}

TEST(CatmullRom, IsC1AcrossKeyframes) {
  const auto snap = random_snapshot(9, 3);
  const double h = 1e-6;
  for (int j = 1; j <= snap.n() - 2; ++j) {
    const RigTForm left = snap.frame_at(j - h)[0], at = snap.frame_at(j)[0], right = snap.frame_at(j + h)[0];
    // Translation: one-sided derivatives agree.
    const Vec3 dl = (at.t - left.t) / h, dr = (right.t - at.t) / h;
    EXPECT_LT(test::max_abs(dl, dr), 1e-3 * std::max(1.0, glm::length(dl))) << j;
    // Rotation: the angular velocity (as a vector) agrees on both sides.
    auto omega = [&](const Quat& a, const Quat& b) {
      Quat d = cn(b * glm::conjugate(a));
      return Vec3(d.x, d.y, d.z) * (2.0 / h);
    };
    const Vec3 wl = omega(left.r, at.r), wr = omega(at.r, right.r);
    EXPECT_LT(test::max_abs(wl, wr), 1e-3 * std::max(1.0, glm::length(wl))) << j;
  }
  // Linear interpolation is not C1 on the same keys: the check above can fail.
  std::vector<Frame> keys;
  for (int j = -1; j <= snap.n(); ++j) keys.push_back(snap.keyframe(j));
  const AnimationSnapshot linear(keys, Interpolation::linear);
  const Vec3 l = (linear.frame_at(2)[0].t - linear.frame_at(2 - h)[0].t) / h;
  const Vec3 r = (linear.frame_at(2 + h)[0].t - linear.frame_at(2)[0].t) / h;
  EXPECT_GT(test::max_abs(l, r), 1e-2);
}

TEST(CatmullRom, ThroughCollinearEvenlySpacedKeysIsLinear) {
  std::vector<Frame> keys;
  for (int j = -1; j <= 4; ++j)
    keys.push_back(Frame{RigTForm(Vec3(2.0 * j, 0, 0), quat_from_axis_angle(Vec3(0, 0, 1), 10.0 * j))});
  const AnimationSnapshot snap(keys, Interpolation::catmull_rom);
  EXPECT_NEAR(snap.frame_at(1.25)[0].t.x, 2.5, 1e-12);
  EXPECT_LT(test::quat_distance_up_to_sign(snap.frame_at(1.25)[0].r, quat_from_axis_angle(Vec3(0, 0, 1), 12.5)), 1e-12);
}

}  // namespace
}  // namespace kf
