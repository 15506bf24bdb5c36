#pragma once
// RigTForm: a rigid body transform (rotation then translation), in doubles, as in the course code.
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <limits>

#include "engine/math/sincos.h"

namespace kf {

using Vec3 = glm::dvec3;
using Quat = glm::dquat;  // glm stores (x, y, z, w); construct with Quat(w, x, y, z)

// Conditional negate: negate all four entries when w is negative.
Quat cn(const Quat& q);
// Power of a unit quaternion through its angle from atan2.
Quat pow(const Quat& q, double exponent);
// slerp(q0, q1, a) = (cn(q1 q0^-1))^a q0
Quat slerp(const Quat& q0, const Quat& q1, double alpha);

// slerp in its two halves, for a sampler that keeps what does not depend on alpha while it samples one segment
// (engine/runtime/sampler.h): slerp(q0, q1, a) is slerp_turn(slerp_delta(q0, q1), q0, a), bit for bit.
// The delta d = cn(q1 conj(q0)): its vector part, that part's length s (0: no turn) and its half angle.
struct SlerpDelta {
  double x, y, z, s, half_angle;
};
inline SlerpDelta slerp_delta(const Quat& q0, const Quat& q1) {
  // A unit quaternion's inverse is its conjugate, so d = q1 * conj(q0), written out.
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
  if (s2 == 0.0) return {x, y, z, 0.0, 0.0};  // d is the identity: every power of it is too
  const double s = std::sqrt(s2);
  // The half angle atan2(s, w) for w >= 0, from whichever of acos and asin is well conditioned there: the same
  // angle as pow's atan2 to rounding (tested to 1e-12), at a quarter of atan2's cost.
  return {x, y, z, s, w < 0.7 ? std::acos(w) : std::asin(s)};
}
// d^alpha q0 for alpha in [0, 1], on scalars and without a branch, so that the Sampler's loop over a rig's nodes
// vectorizes and computes the same bits as slerp. No turn (s == 0, half angle 0) gives q0: sin 0 = 0 and cos 0 = 1
// exactly, and max() keeps 0 / 0 out (no s of a unit quaternion's turn is below DBL_MIN: s is a square root).
struct TurnedQuat {
  double w, x, y, z;
};
inline TurnedQuat turn_quat(double dx, double dy, double dz, double ds, double half_angle, double qw, double qx,
                            double qy, double qz, double alpha) {
  double sn, cs;
  sincos_to_right_angle(alpha * half_angle, sn, cs);
  const double f = sn / std::max(ds, std::numeric_limits<double>::min());
  const double pw = cs, px = dx * f, py = dy * f, pz = dz * f;
  return {pw * qw - px * qx - py * qy - pz * qz, pw * qx + px * qw + py * qz - pz * qy,
          pw * qy - px * qz + py * qw + pz * qx, pw * qz + px * qy - py * qx + pz * qw};
}
inline Quat slerp_turn(const SlerpDelta& d, const Quat& q0, double alpha) {
  const TurnedQuat q = turn_quat(d.x, d.y, d.z, d.s, d.half_angle, q0.w, q0.x, q0.y, q0.z, alpha);
  return Quat(q.w, q.x, q.y, q.z);
}
// Inverse of a unit quaternion: its conjugate.
inline Quat inv(const Quat& q) { return glm::conjugate(q); }
Vec3 lerp(const Vec3& c0, const Vec3& c1, double alpha);

struct RigTForm {
  Vec3 t{0.0, 0.0, 0.0};
  Quat r{1.0, 0.0, 0.0, 0.0};

  RigTForm() = default;
  RigTForm(const Vec3& translation, const Quat& rotation) : t(translation), r(rotation) {}
  explicit RigTForm(const Vec3& translation) : t(translation) {}
  explicit RigTForm(const Quat& rotation) : r(rotation) {}

  Vec3 apply_to_point(const Vec3& p) const { return t + r * p; }
  Vec3 apply_to_vector(const Vec3& v) const { return r * v; }
  RigTForm operator*(const RigTForm& b) const { return {t + r * b.t, r * b.r}; }
  bool operator==(const RigTForm&) const = default;
};

RigTForm inv(const RigTForm& a);
RigTForm lerp(const RigTForm& a, const RigTForm& b, double alpha);
glm::dmat4 rigtform_to_matrix(const RigTForm& a);

// The shortest rotation taking direction `from` to direction `to` (any lengths); the identity when either is zero,
// a half turn about an axis across them when they are opposite.
Quat shortest_rotation(const Vec3& from, const Vec3& to);

// Rotation of `degrees` about a unit axis.
Quat quat_from_axis_angle(const Vec3& axis, double degrees);

}  // namespace kf
