#pragma once
// Key reduction (docs/manual.md, "Motion capture"): of a channel's per-step keys, keep few (its first and last
// always) such that playing the kept ones (lerp and slerp between neighbours, as a channel plays) differs from
// every per-step key by at most a rotation angle and a translation length.
#include <cstddef>
#include <span>
#include <vector>

#include "engine/math/rigtform.h"

namespace kf {

struct KeyTolerance {
  double radians = 0;  // local rotation
  double length = 0;   // local translation, scene units
};

// The angle of the rotation taking `a` to `b` (radians, 0 .. pi), well conditioned near 0.
double rotation_difference(const Quat& a, const Quat& b);

// The kept steps (indices into `keys`, increasing, first and last included). From each kept key the next is the
// farthest one found by doubling the reach and then halving it, where every key between the two is within the
// tolerance of their lerp and slerp: O(n log n) for n keys.
std::vector<std::size_t> reduce_keys(std::span<const RigTForm> keys, const KeyTolerance& tolerance);

// Whether keys a .. b played from the two ends alone stay within the tolerance.
bool keys_fit(std::span<const RigTForm> keys, std::size_t a, std::size_t b, const KeyTolerance& tolerance);

// The largest difference (rotation in radians, translation) between every key and the kept keys played.
struct KeyError {
  double radians = 0, length = 0;
};
KeyError reduction_error(std::span<const RigTForm> keys, const std::vector<std::size_t>& kept);

}  // namespace kf
