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
  // Between the two (every sampler's alpha): the turn's sine and cosine within [0, pi/2]. Outside: extrapolated.
  if (!(alpha >= 0.0 && alpha <= 1.0)) return pow(cn(q1 * inv(q0)), alpha) * q0;
  return slerp_turn(slerp_delta(q0, q1), q0, alpha);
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

Quat shortest_rotation(const Vec3& from, const Vec3& to) {
  const double lf = glm::length(from), lt = glm::length(to);
  if (!(lf > 1e-12) || !(lt > 1e-12)) return Quat(1, 0, 0, 0);
  const Vec3 a = from / lf, b = to / lt;
  const double c = glm::dot(a, b);
  if (c < -1.0 + 1e-12) {  // opposite: a half turn about any axis across them
    const Vec3 u = glm::normalize(std::abs(a.x) < 0.9 ? glm::cross(a, Vec3(1, 0, 0)) : glm::cross(a, Vec3(0, 1, 0)));
    return Quat(0, u.x, u.y, u.z);
  }
  const Vec3 v = glm::cross(a, b);
  return glm::normalize(Quat(1.0 + c, v.x, v.y, v.z));
}

}  // namespace kf
