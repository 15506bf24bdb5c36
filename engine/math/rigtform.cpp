#include "engine/math/rigtform.h"

#include <cmath>

namespace kf {

Quat cn(const Quat& q) { return q.w < 0.0 ? Quat(-q.w, -q.x, -q.y, -q.z) : q; }

Quat pow(const Quat& q, double exponent) {
  const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  if (s == 0.0) return Quat(1.0, 0.0, 0.0, 0.0);  // identity (or its negative): no axis to turn about
  const double half_angle = std::atan2(s, q.w);
  const double k = exponent * half_angle;
  const double sk = std::sin(k) / s;
  return Quat(std::cos(k), q.x * sk, q.y * sk, q.z * sk);
}

Quat slerp(const Quat& q0, const Quat& q1, double alpha) {
  // (cn(q1 q0^-1))^alpha q0, written out: a unit quaternion's inverse is its conjugate, so d = q1 * conj(q0).
  double w = q1.w * q0.w + q1.x * q0.x + q1.y * q0.y + q1.z * q0.z;
  double x = -q1.w * q0.x + q1.x * q0.w - q1.y * q0.z + q1.z * q0.y;
  double y = -q1.w * q0.y + q1.x * q0.z + q1.y * q0.w - q1.z * q0.x;
  double z = -q1.w * q0.z - q1.x * q0.y + q1.y * q0.x + q1.z * q0.w;
  // cn, without a branch (random inputs would mispredict it half the time): multiply by w's sign.
  const double sign = std::copysign(1.0, w);
  w *= sign;
  x *= sign;
  y *= sign;
  z *= sign;
  const double s2 = x * x + y * y + z * z;
  if (s2 == 0.0) return q0;  // d is the identity: every power of it is too
  const double s = std::sqrt(s2);
  // The half angle atan2(s, w) for w >= 0, from whichever of acos and asin is well conditioned there: the same
  // angle as pow's atan2 to rounding (tested to 1e-12), at a quarter of atan2's cost.
  const double half_angle = w < 0.7 ? std::acos(w) : std::asin(s);
  double sn, cs;
  ::sincos(alpha * half_angle, &sn, &cs);  // sine and cosine together
  const double f = sn / s;
  const double pw = cs, px = x * f, py = y * f, pz = z * f;
  return Quat(pw * q0.w - px * q0.x - py * q0.y - pz * q0.z, pw * q0.x + px * q0.w + py * q0.z - pz * q0.y,
              pw * q0.y - px * q0.z + py * q0.w + pz * q0.x, pw * q0.z + px * q0.y - py * q0.x + pz * q0.w);
}

Vec3 lerp(const Vec3& c0, const Vec3& c1, double alpha) { return (1.0 - alpha) * c0 + alpha * c1; }

RigTForm inv(const RigTForm& a) {
  const Quat ri = glm::conjugate(a.r);
  return {-(ri * a.t), ri};
}

RigTForm lerp(const RigTForm& a, const RigTForm& b, double alpha) {
  return {lerp(a.t, b.t, alpha), slerp(a.r, b.r, alpha)};
}

glm::dmat4 rigtform_to_matrix(const RigTForm& a) {
  glm::dmat4 m = glm::mat4_cast(a.r);
  m[3] = glm::dvec4(a.t, 1.0);
  return m;
}

Quat quat_from_axis_angle(const Vec3& axis, double degrees) {
  const double h = glm::radians(degrees) * 0.5;
  const Vec3 v = glm::normalize(axis) * std::sin(h);
  return Quat(std::cos(h), v.x, v.y, v.z);
}

}  // namespace kf
