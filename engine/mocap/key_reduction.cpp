#include "engine/mocap/key_reduction.h"

#include <algorithm>
#include <cmath>

namespace kf {

double rotation_difference(const Quat& a, const Quat& b) {
  const Quat d = b * inv(a);
  const double v = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  return 2.0 * std::atan2(v, std::abs(d.w));
}

namespace {

// Key i (a < i < b) as the channel plays between keys a and b.
RigTForm played(std::span<const RigTForm> keys, std::size_t a, std::size_t b, std::size_t i) {
  const double alpha = static_cast<double>(i - a) / static_cast<double>(b - a);
  return RigTForm(lerp(keys[a].t, keys[b].t, alpha), slerp(keys[a].r, keys[b].r, alpha));
}

}  // namespace

bool keys_fit(std::span<const RigTForm> keys, std::size_t a, std::size_t b, const KeyTolerance& tolerance) {
  for (std::size_t i = a + 1; i < b; ++i) {
    const RigTForm p = played(keys, a, b, i);
    if (glm::length(p.t - keys[i].t) > tolerance.length) return false;
    if (rotation_difference(p.r, keys[i].r) > tolerance.radians) return false;
  }
  return true;
}

std::vector<std::size_t> reduce_keys(std::span<const RigTForm> keys, const KeyTolerance& tolerance) {
  std::vector<std::size_t> kept;
  if (keys.empty()) return kept;
  kept.push_back(0);
  const std::size_t last = keys.size() - 1;
  std::size_t a = 0;
  while (a < last) {
    // Reach doubled while it fits, then halved between the last that fit and the first that did not.
    std::size_t good = a + 1, reach = 2;
    while (a + reach <= last && keys_fit(keys, a, a + reach, tolerance)) {
      good = a + reach;
      reach *= 2;
    }
    std::size_t bad = std::min(a + reach, last + 1);
    while (bad - good > 1) {
      const std::size_t mid = good + (bad - good) / 2;
      if (keys_fit(keys, a, mid, tolerance)) good = mid;
      else bad = mid;
    }
    kept.push_back(good);
    a = good;
  }
  return kept;
}

KeyError reduction_error(std::span<const RigTForm> keys, const std::vector<std::size_t>& kept) {
  KeyError e;
  for (std::size_t s = 0; s + 1 < kept.size(); ++s) {
    for (std::size_t i = kept[s] + 1; i < kept[s + 1]; ++i) {
      const RigTForm p = played(keys, kept[s], kept[s + 1], i);
      e.length = std::max(e.length, glm::length(p.t - keys[i].t));
      e.radians = std::max(e.radians, rotation_difference(p.r, keys[i].r));
    }
  }
  return e;
}

}  // namespace kf
