#pragma once
// The BVH reader's fuzz check (fuzz_bvh.cpp; the corpus test replays it): whatever the input, parse_bvh throws
// MotionFileError (one line naming the file and its line) or gives a take whose joints come after their parents,
// whose poses are one per joint a frame, finite and with unit rotations, and which samples and poses the same way
// between its frames.
#include <cmath>
#include <cstdlib>
#include <string>

#include "engine/mocap/bvh.h"

namespace kf::fuzz {

inline bool finite(const RigTForm& p) {
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(p.t[k])) return false;
  return std::abs(glm::length(p.r) - 1.0) < 1e-9;
}

inline int check_bvh(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  MotionTake take;
  try {
    take = parse_bvh(text, "fuzz.bvh");
  } catch (const MotionFileError& e) {
    const std::string m = e.what();
    if (m.rfind("fuzz.bvh:", 0) != 0 || m.find('\n') != std::string::npos) std::abort();
    return 0;
  }
  const std::size_t n = take.joints.size();
  if (n == 0 || take.frames == 0 || !(take.frame_time > 0) || take.poses.size() != n * take.frames) std::abort();
  for (std::size_t j = 0; j < n; ++j)
    if (take.joints[j].parent >= static_cast<int>(j) || take.joints[j].parent < -1) std::abort();
  for (const RigTForm& p : take.poses)
    if (!finite(p)) std::abort();
  std::vector<RigTForm> local, world;
  for (const double t : {0.0, take.frame_time * 0.5, take.frame_time * static_cast<double>(take.frames)}) {
    take.sample(t, local);
    if (local.size() != n) std::abort();
    take.world(local, world);
    for (const RigTForm& p : local)
      if (!finite(p)) std::abort();
  }
  return 0;
}

}  // namespace kf::fuzz
