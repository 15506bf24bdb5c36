#pragma once
// RigTForm: a rigid body transform (rotation then translation), in doubles, as in the course code.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace kf {

using Vec3 = glm::dvec3;
using Quat = glm::dquat;  // glm stores (x, y, z, w); construct with Quat(w, x, y, z)

// Conditional negate: negate all four entries when w is negative.
Quat cn(const Quat& q);
// Power of a unit quaternion through its angle from atan2.
Quat pow(const Quat& q, double exponent);
// slerp(q0, q1, a) = (cn(q1 q0^-1))^a q0
Quat slerp(const Quat& q0, const Quat& q1, double alpha);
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

// Rotation of `degrees` about a unit axis.
Quat quat_from_axis_angle(const Vec3& axis, double degrees);

}  // namespace kf
