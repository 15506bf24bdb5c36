// sincos_to_right_angle (engine/math/sincos.h): the sine and cosine slerp's turns take, against long double.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/math/sincos.h"

namespace kf {
namespace {

constexpr double kHalfPi = 1.5707963267948966;  // the double nearest pi/2 (below it)

// |got - want| in units of the last place of want, rounded to double (want in long double).
double ulps(double got, long double want) {
  const double w = static_cast<double>(want);
  const double ulp = std::nextafter(std::fabs(w), INFINITY) - std::fabs(w);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - want) / ulp);
}

TEST(SinCos, WithinOneUlpFromZeroToARightAngle) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(0.0, kHalfPi);
  double worst_sine = 0, worst_cosine = 0;
  for (int i = 0; i < 400000; ++i) {
    // Evenly over the range, a thousand evenly spaced (both ends and pi/4, where the reduction switches), and
    // small angles (slerps of nearly equal rotations, near the end of a segment).
    double x = i < 1001 ? kHalfPi * i / 1000 : angle(rng);
    if (i % 5 == 0) x *= 1e-7;
    double s = 0, c = 0;
    sincos_to_right_angle(x, s, c);
    worst_sine = std::max(worst_sine, ulps(s, std::sin(static_cast<long double>(x))));
    worst_cosine = std::max(worst_cosine, ulps(c, std::cos(static_cast<long double>(x))));
  }
  // Within one ulp: the result is one of the two doubles either side of the true value (0.78 ulp found).
  EXPECT_LT(worst_sine, 1.0);
  EXPECT_LT(worst_cosine, 1.0);
}

TEST(SinCos, ExactWhereTheValuesAreExact) {
  double s = 1, c = 0;
  sincos_to_right_angle(0.0, s, c);
  EXPECT_EQ(s, 0.0);  // no turn is no turn: slerp between equal rotations gives the rotation back
  EXPECT_EQ(c, 1.0);
  sincos_to_right_angle(kHalfPi, s, c);
  EXPECT_EQ(s, 1.0);
  EXPECT_EQ(c, std::cos(kHalfPi));  // 6.123e-17: pi/2 - kHalfPi, from the reduction's low part
  sincos_to_right_angle(1e-300, s, c);
  EXPECT_EQ(s, 1e-300);
  EXPECT_EQ(c, 1.0);
}

}  // namespace
}  // namespace kf
