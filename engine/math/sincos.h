#pragma once
// Sine and cosine together of an angle in [0, pi/2], the range slerp's turns take (alpha in [0, 1] times a half
// angle in [0, pi/2]), without a branch, so that a loop of them vectorizes. fdlibm's kernels (k_sin.c and
// k_cos.c, FreeBSD's msun, public domain; minimax polynomials on [-pi/4, pi/4]), with the angle above pi/4 turned
// into pi/2 - x in two parts (Cody and Waite: pi/2's high part less x is exact there, the low part goes in as the
// kernels' tail). Within 0.78 ulp of the true sine and cosine over the whole range
// (tests/unit/engine/math/sincos_test.cpp against long double); glibc's sincos, which checks and reduces any argument,
// cost a third of a rig's sampling. Outside [0, pi/2] the result is wrong: callers keep to the range.
namespace kf {

inline void sincos_to_right_angle(double x, double& sine, double& cosine) {
  constexpr double kQuarterPi = 0.78539816339744830962;
  constexpr double kHalfPiHigh = 1.57079632679489655800e+00;  // 0x3FF921FB54442D18
  constexpr double kHalfPiLow = 6.12323399573676603587e-17;   // pi/2 - kHalfPiHigh
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03, S3 = -1.98412698298579493134e-04,
                   S4 = 2.75573137070700676789e-06, S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03, C3 = 2.48015872894767294178e-05,
                   C4 = -2.75573143513906633035e-07, C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const bool high = x > kQuarterPi;
  const double reflected = kHalfPiHigh - x;     // computed either way: a select, not a branch, picks it
  const double y = high ? reflected : x;        // the kernels' argument, in [0, pi/4]
  const double tail = high ? kHalfPiLow : 0.0;  // what y lacks
  const double z = y * y;
  const double v = z * y;
  const double s = y - ((z * (0.5 * tail - v * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6))))) - tail) - v * S1);
  const double w = z * z;
  const double r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const double hz = 0.5 * z;
  const double one_less = 1.0 - hz;
  const double c = one_less + (((1.0 - one_less) - hz) + (z * r - y * tail));
  sine = high ? c : s;  // sin x = cos(pi/2 - x)
  cosine = high ? s : c;
}

}  // namespace kf
