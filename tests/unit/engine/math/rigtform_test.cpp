#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/math/rigtform.h"
#include "test_util.h"

namespace kf {
namespace {

using test::quat_distance_up_to_sign;
using test::random_unit_quat;
using test::random_vec;

bool has_nan(const Quat& q) { return std::isnan(q.w) || std::isnan(q.x) || std::isnan(q.y) || std::isnan(q.z); }

TEST(Quat, CnNegatesOnlyWhenWIsNegative) {
  const Quat q(-0.5, 0.5, -0.5, 0.5);
  const Quat c = cn(q);
  EXPECT_EQ(c.w, 0.5);
  EXPECT_EQ(c.x, -0.5);
  EXPECT_EQ(c.y, 0.5);
  EXPECT_EQ(c.z, -0.5);
  const Quat p(0.5, 0.5, -0.5, 0.5);
  EXPECT_EQ(cn(p), p);
}

TEST(Slerp, ExactEndpoints) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 1000; ++i) {
    const Quat q0 = random_unit_quat(rng), q1 = random_unit_quat(rng);
    const Quat at0 = slerp(q0, q1, 0.0);
    EXPECT_EQ(at0.w, q0.w);
    EXPECT_EQ(at0.x, q0.x);
    EXPECT_EQ(at0.y, q0.y);
    EXPECT_EQ(at0.z, q0.z);
    EXPECT_LT(quat_distance_up_to_sign(slerp(q0, q1, 1.0), q1), 1e-15 * 8);
  }
}

TEST(Slerp, AgreesWithGlmUpToSignOnRandomPairs) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> a01(0.0, 1.0);
  double worst = 0;
  for (int i = 0; i < 10000; ++i) {
    const Quat q0 = random_unit_quat(rng), q1 = random_unit_quat(rng);
    const double a = a01(rng);
    worst = std::max(worst, quat_distance_up_to_sign(slerp(q0, q1, a), glm::slerp(q0, q1, a)));
  }
  EXPECT_LT(worst, 1e-12);
}

// slerp's hot path computes the angle without atan2; it must equal the assignment's formula, written here
// with pow (atan2) and glm's quaternion product, to 1e-12.
TEST(Slerp, EqualsTheSeedFormulaTo1e12) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> a01(0.0, 1.0);
  auto seed = [](const Quat& q0, const Quat& q1, double a) { return pow(cn(q1 * glm::conjugate(q0)), a) * q0; };
  double worst = 0;
  for (int i = 0; i < 10000; ++i) {
    const Quat q0 = random_unit_quat(rng), q1 = random_unit_quat(rng);
    const double a = a01(rng);
    const Quat got = slerp(q0, q1, a), want = seed(q0, q1, a);
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(got[c] - want[c]));
  }
  EXPECT_LT(worst, 1e-12);
  // Near the identity, near the acos/asin switch, and near a half turn.
  const Quat id(1, 0, 0, 0);
  for (double degrees : {1e-7, 1e-3, 1.0, 91.0, 91.1478, 91.2, 179.0, 179.9999999}) {
    const Quat q1 = quat_from_axis_angle(Vec3(1, -2, 0.5), degrees);
    for (double a : {0.1, 0.5, 0.9}) {
      const Quat got = slerp(id, q1, a), want = seed(id, q1, a);
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], want[c], 1e-12) << degrees << " " << a;
    }
  }
}

// Equal rotations: the same rotation at every alpha, exactly where q0 conj(q0) comes out the identity (no turn,
// in the branch-free formula the Sampler shares: sin 0 and cos 0 exact), to rounding otherwise; an alpha outside
// [0, 1] extrapolates the turn, as the assignment's formula does.
TEST(Slerp, EqualRotationsStayAndAlphaOutsideExtrapolates) {
  std::mt19937_64 rng(5);
  auto seed = [](const Quat& q0, const Quat& q1, double a) { return pow(cn(q1 * glm::conjugate(q0)), a) * q0; };
  for (int i = 0; i < 1000; ++i) {
    const Quat q0 = random_unit_quat(rng), q1 = random_unit_quat(rng);
    for (const double a : {0.0, 0.25, 0.999}) EXPECT_LT(quat_distance_up_to_sign(slerp(q0, q0, a), q0), 1e-15);
    for (const double a : {-0.5, 1.5, 3.0}) {
      const Quat got = slerp(q0, q1, a), want = seed(q0, q1, a);
      for (int c = 0; c < 4; ++c) ASSERT_NEAR(got[c], want[c], 1e-12) << i << " " << a;
    }
  }
  for (const Quat& q :
       {Quat(1, 0, 0, 0), quat_from_axis_angle(Vec3(1, 0, 0), 90.0), quat_from_axis_angle(Vec3(0, 0, 1), -30.0)})
    for (const double a : {0.0, 0.3, 1.0}) EXPECT_EQ(slerp(q, q, a), q) << a;
}

TEST(Slerp, QAndMinusQGiveTheSameRotation) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 1000; ++i) {
    const Quat q0 = random_unit_quat(rng), q1 = random_unit_quat(rng);
    const double a = (i % 10) / 9.0;
    const Quat r = slerp(q0, q1, a);
    EXPECT_LT(quat_distance_up_to_sign(r, slerp(q0, -q1, a)), 1e-12);
    EXPECT_LT(quat_distance_up_to_sign(r, slerp(-q0, q1, a)), 1e-12);
    const Vec3 v = random_vec(rng);
    EXPECT_LT(test::max_abs(r * v, slerp(-q0, -q1, a) * v), 1e-11);
  }
}

TEST(Slerp, ConstantAngularSpeedAndUnitLength) {
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 100; ++trial) {
    const Quat q0 = random_unit_quat(rng), q1 = random_unit_quat(rng);
    const int steps = 16;
    double first_step = -1;
    for (int k = 0; k < steps; ++k) {
      const Quat a = slerp(q0, q1, double(k) / steps), b = slerp(q0, q1, double(k + 1) / steps);
      EXPECT_NEAR(glm::length(a), 1.0, 1e-14);
      const double angle = 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(a, b))));
      if (first_step < 0) first_step = angle;
      EXPECT_NEAR(angle, first_step, 1e-9);
    }
  }
}

TEST(Pow, HalfSquaredIsQ) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 1000; ++i) {
    const Quat q = cn(random_unit_quat(rng));
    const Quat h = pow(q, 0.5);
    EXPECT_LT(quat_distance_up_to_sign(h * h, q), 1e-14);
  }
}

TEST(Pow, MatchesAngleScaling) {
  const Quat q = quat_from_axis_angle(Vec3(0, 1, 0), 90.0);
  EXPECT_LT(quat_distance_up_to_sign(pow(q, 1.0 / 3.0), quat_from_axis_angle(Vec3(0, 1, 0), 30.0)), 1e-15);
}

TEST(Slerp, DegenerateInputsGiveNoNaN) {
  const Quat id(1, 0, 0, 0);
  const Quat tiny = quat_from_axis_angle(Vec3(1, 2, 3), glm::degrees(1e-9));
  const Quat half_turn = quat_from_axis_angle(Vec3(0, 0, 1), 180.0);
  const Quat half_turn_neg_w(-1e-17, 0, 0, 1);
  for (double a : {0.0, 0.25, 0.5, 1.0}) {
    EXPECT_FALSE(has_nan(slerp(id, id, a)));
    EXPECT_FALSE(has_nan(slerp(id, tiny, a)));
    EXPECT_FALSE(has_nan(slerp(tiny, id, a)));
    EXPECT_FALSE(has_nan(slerp(id, half_turn, a)));
    EXPECT_FALSE(has_nan(slerp(id, half_turn_neg_w, a)));
    EXPECT_FALSE(has_nan(pow(id, a)));
    EXPECT_FALSE(has_nan(pow(-id, a)));
  }
  EXPECT_NEAR(glm::length(slerp(id, half_turn, 0.5)), 1.0, 1e-15);
  // Halfway through a half turn about z is a quarter turn about z.
  EXPECT_LT(quat_distance_up_to_sign(slerp(id, half_turn, 0.5), quat_from_axis_angle(Vec3(0, 0, 1), 90.0)), 1e-15);
  // A near-identity slerp stays near the identity and keeps the axis.
  const Quat mid = slerp(id, tiny, 0.5);
  EXPECT_NEAR(mid.x / mid.z, 1.0 / 3.0, 1e-6);
}

TEST(Lerp, Vectors) {
  const Vec3 a(1, 2, 3), b(5, -2, 7);
  EXPECT_EQ(lerp(a, b, 0.0), a);
  EXPECT_EQ(lerp(a, b, 1.0), b);
  EXPECT_EQ(lerp(a, b, 0.25), Vec3(2, 1, 4));
}

TEST(RigTForm, CompositionInverseAndApplication) {
  std::mt19937_64 rng(6);
  for (int i = 0; i < 200; ++i) {
    const RigTForm a(random_vec(rng), random_unit_quat(rng));
    const RigTForm b(random_vec(rng), random_unit_quat(rng));
    const Vec3 p = random_vec(rng), v = random_vec(rng);
    // (a * b) p = a (b p)
    EXPECT_LT(test::max_abs((a * b).apply_to_point(p), a.apply_to_point(b.apply_to_point(p))), 1e-12);
    // a^-1 a p = p
    EXPECT_LT(test::max_abs(inv(a).apply_to_point(a.apply_to_point(p)), p), 1e-12);
    const RigTForm id = a * inv(a);
    EXPECT_LT(test::max_abs(id.t, Vec3(0)), 1e-12);
    EXPECT_LT(quat_distance_up_to_sign(id.r, Quat(1, 0, 0, 0)), 1e-15);
    // vectors ignore translation
    EXPECT_LT(test::max_abs(a.apply_to_vector(v), a.r * v), 1e-15);
    // matrix form agrees
    const glm::dvec4 m = rigtform_to_matrix(a) * glm::dvec4(p, 1.0);
    EXPECT_LT(test::max_abs(Vec3(m), a.apply_to_point(p)), 1e-12);
  }
  const RigTForm t(Vec3(1, 2, 3));
  EXPECT_EQ(t.apply_to_point(Vec3(1, 1, 1)), Vec3(2, 3, 4));
  EXPECT_EQ(t.apply_to_vector(Vec3(1, 1, 1)), Vec3(1, 1, 1));
  const RigTForm r(quat_from_axis_angle(Vec3(0, 0, 1), 90.0));
  EXPECT_LT(test::max_abs(r.apply_to_point(Vec3(1, 0, 0)), Vec3(0, 1, 0)), 1e-15);
}

TEST(RigTForm, LerpAppliesBothComponentwise) {
  const RigTForm a(Vec3(0, 0, 0), Quat(1, 0, 0, 0));
  const RigTForm b(Vec3(2, 4, 6), quat_from_axis_angle(Vec3(1, 0, 0), 90.0));
  const RigTForm m = lerp(a, b, 0.5);
  EXPECT_EQ(m.t, Vec3(1, 2, 3));
  EXPECT_LT(quat_distance_up_to_sign(m.r, quat_from_axis_angle(Vec3(1, 0, 0), 45.0)), 1e-15);
}

}  // namespace
}  // namespace kf
