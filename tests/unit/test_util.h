#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/math/rigtform.h"

namespace kf::test {

inline Quat random_unit_quat(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return glm::normalize(Quat(n(rng), n(rng), n(rng), n(rng)));
}

inline Vec3 random_vec(std::mt19937_64& rng, double range = 5.0) {
  std::uniform_real_distribution<double> u(-range, range);
  return {u(rng), u(rng), u(rng)};
}

// Largest component difference between a and b, or between a and -b, whichever is smaller.
inline double quat_distance_up_to_sign(const Quat& a, const Quat& b) {
  double same = 0, flipped = 0;
  for (int i = 0; i < 4; ++i) {
    same = std::max(same, std::abs(a[i] - b[i]));
    flipped = std::max(flipped, std::abs(a[i] + b[i]));
  }
  return std::min(same, flipped);
}

inline double max_abs(const Vec3& a, const Vec3& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

}  // namespace kf::test
