#pragma once
// The glTF importer's fuzz check (fuzz_gltf.cpp; the corpus test replays it): the importer (tinygltf, then our checks,
// mapping and time rules). Whatever the input, it throws AnimationFileError (one line naming the file) or returns
// keyframes of unit, finite quaternions with valid timing, which write and read back as a Keyframer file bit for bit.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "engine/anim/gltf_import.h"
#include "engine/anim/timing.h"
#include "engine/scene/robot_scene.h"

namespace kf::fuzz {

inline int check_gltf(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::string> names = make_robot_scene().node_names();
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  GltfImport im;
  try {
    im = import_gltf(bytes, "fuzz-nowhere/fuzz.gltf", names);
  } catch (const AnimationFileError& e) {
    const std::string m = e.what();
    if (m.rfind("fuzz-nowhere/fuzz.gltf", 0) != 0 || m.find('\n') != std::string::npos) std::abort();
    return 0;
  }
  const Animation& anim = im.animation;
  if (anim.keyframes.size() < 4) std::abort();
  for (const Frame& f : anim.keyframes) {
    if (f.size() != names.size()) std::abort();
    for (const RigTForm& r : f) {
      const double n = glm::length(r.r);
      if (!std::isfinite(n) || std::abs(n - 1.0) > 1e-9) std::abort();
      if (!std::isfinite(r.t.x) || !std::isfinite(r.t.y) || !std::isfinite(r.t.z)) std::abort();
    }
  }
  for (const KeyTiming& own : anim.timing) {
    if (own.steps && (*own.steps < kMinStepsPerSegment || *own.steps > kMaxStepsPerSegment)) std::abort();
  }
  const Animation back = parse_animation(format_animation(anim, names, AnimationFormat::json), "again", names);
  if (back.keyframes.size() != anim.keyframes.size()) std::abort();
  for (std::size_t k = 0; k < anim.keyframes.size(); ++k) {
    if (std::memcmp(back.keyframes[k].data(), anim.keyframes[k].data(), anim.keyframes[k].size() * sizeof(RigTForm)) !=
        0) {
      std::abort();
    }
  }
  return 0;
}

}  // namespace kf::fuzz
