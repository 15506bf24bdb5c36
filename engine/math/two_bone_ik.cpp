#include "engine/math/two_bone_ik.h"

#include <algorithm>
#include <cmath>

namespace kf {

namespace {

constexpr double kTiny = 1e-12;

// The part of v perpendicular to the unit vector n.
Vec3 perpendicular(const Vec3& v, const Vec3& n) { return v - glm::dot(v, n) * n; }

Vec3 unit_or_zero(const Vec3& v) {
  const double l = glm::length(v);
  return l > kTiny ? v / l : Vec3(0.0);
}

Quat about(const Vec3& unit_axis, double radians) {
  const double h = 0.5 * radians;
  return Quat(std::cos(h), unit_axis.x * std::sin(h), unit_axis.y * std::sin(h), unit_axis.z * std::sin(h));
}

// The shortest rotation taking the direction of `from` to that of `to` (the identity where either is zero; a half
// turn about any perpendicular where they are opposite).
Quat rotation_between(const Vec3& from, const Vec3& to) {
  const Vec3 u = unit_or_zero(from), v = unit_or_zero(to);
  if (glm::length(u) == 0.0 || glm::length(v) == 0.0) return Quat(1, 0, 0, 0);
  const double c = std::clamp(glm::dot(u, v), -1.0, 1.0);
  Vec3 axis = glm::cross(u, v);
  if (glm::length(axis) < 1e-15) {
    if (c > 0.0) return Quat(1, 0, 0, 0);
    axis = glm::cross(u, std::abs(u.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0));
  }
  return about(glm::normalize(axis), std::acos(c));
}

// The signed angle from u to v about the unit axis n.
double signed_angle(const Vec3& u, const Vec3& v, const Vec3& n) {
  return std::atan2(glm::dot(glm::cross(u, v), n), glm::dot(u, v));
}

// Any unit vector perpendicular to the unit vector n.
Vec3 any_perpendicular(const Vec3& n) {
  return glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
}

}  // namespace

Vec3 chain_pole(const TwoBoneChain& chain) {
  const Vec3 ac = unit_or_zero(chain.c - chain.a);
  if (glm::length(ac) == 0.0) return Vec3(0.0);
  const Vec3 knee = perpendicular(chain.b - chain.a, ac);
  if (glm::length(knee) > 1e-9 * std::max(1.0, glm::length(chain.b - chain.a))) return knee;
  return perpendicular(chain.rb * Vec3(0, 0, 1), ac);
}

constexpr double kStraight = 1e-6;

TwoBonePose solve_two_bone(const TwoBoneChain& chain, const Vec3& target, const Vec3& pole) {
  const Vec3 A = chain.a, B = chain.b;
  Vec3 C = chain.c;
  Quat ra = chain.ra, rb = chain.rb;
  const double a = glm::length(B - A), b = glm::length(C - B);
  if (a < kTiny || b < kTiny) return {ra, rb, C};  // a bone of no length: nothing to bend
  const double d = std::clamp(glm::length(target - A), std::abs(a - b), a + b);
  const double bend = std::acos(std::clamp((a * a + b * b - d * d) / (2.0 * a * b), -1.0, 1.0));  // theta'

  // 1. Bend: about the normal of the plane of A, C and P, through B.
  Vec3 ac = unit_or_zero(C - A);
  if (glm::length(ac) == 0.0) ac = unit_or_zero(B - A);  // C at A: the line is the upper bone's
  Vec3 p = unit_or_zero(perpendicular(pole, ac));
  if (glm::length(p) == 0.0) p = unit_or_zero(perpendicular(B - A, ac));
  if (glm::length(p) == 0.0) p = any_perpendicular(ac);
  const Vec3 n = glm::normalize(glm::cross(ac, p));
  const Vec3 u = A - B, v = C - B;
  const double now = signed_angle(u, v, n);
  // Of the two bends to theta', the one that leaves B on P's side of the line from A to the new C.
  Quat best(1, 0, 0, 0);
  double best_side = -1e300;
  for (const double sign : {1.0, -1.0}) {
    const Quat q = about(n, sign * bend - now);
    const Vec3 c2 = B + q * v;
    const Vec3 line = unit_or_zero(c2 - A);
    const double side = glm::length(line) == 0.0 ? 0.0 : glm::dot(perpendicular(B - A, line), p);
    if (side > best_side) {
      best_side = side;
      best = q;
    }
  }
  rb = best * rb;
  C = B + best * v;

  // 2. Aim: the shortest turn of A taking C - A to T - A.
  const Quat aim = rotation_between(C - A, target - A);
  ra = aim * ra;
  rb = aim * rb;
  Vec3 b2 = A + aim * (B - A);
  C = A + aim * (C - A);

  // 3. Pole: about T - A, the knee (B - A's part perpendicular to it) along P's part perpendicular to it.
  const Vec3 axis = unit_or_zero(target - A);
  if (glm::length(axis) > 0.0) {
    const Vec3 knee = perpendicular(b2 - A, axis), want = perpendicular(pole, axis);
    // A chain straight to within its bones' length times kStraight has no knee to turn: what is left of B - A
    // across the axis is rounding (from the bend's acos, about the square root of it), and turning that noise
    // along the pole would twist the straight chain about its own axis by an angle of no meaning.
    if (glm::length(knee) > kStraight * (a + b) && glm::length(want) > kTiny) {
      const Quat turn = about(axis, signed_angle(knee, want, axis));
      ra = turn * ra;
      rb = turn * rb;
      b2 = A + turn * (b2 - A);
      C = A + turn * (C - A);
    }
  }
  return {glm::normalize(ra), glm::normalize(rb), C};
}

}  // namespace kf
