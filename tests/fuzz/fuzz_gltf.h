#pragma once
// The glTF importer's fuzz check (fuzz_gltf.cpp; the corpus test replays it): the importer (tinygltf, then our checks,
// mapping and time rules). Whatever the input, it throws AnimationFileError (one line naming the file) or returns
// keyframes of unit, finite quaternions with valid timing, which write and read back as a Keyframer file bit for bit.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "engine/anim/gltf_import.h"
#include "engine/runtime/segment_timing.h"
#include "engine/scene/robot_scene.h"
#include "fuzz_animation.h"

namespace kf::fuzz {

inline int check_gltf(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  GltfImport im;
  try {
    im = import_gltf(bytes, "fuzz-nowhere/fuzz.gltf", names());
  } catch (const AnimationFileError& e) {
    const std::string m = e.what();
    if (m.rfind("fuzz-nowhere/fuzz.gltf", 0) != 0 || m.find('\n') != std::string::npos) std::abort();
    return 0;
  }
  const Animation& anim = im.animation;
  if (anim.keyframes.size() < 4) std::abort();
  for (const KeyTiming& own : anim.timing) {
    if (own.steps && (*own.steps < kMinStepsPerSegment || *own.steps > kMaxStepsPerSegment)) std::abort();
  }
  expect_sound(anim, AnimationFormat::json);
  return 0;
}

}  // namespace kf::fuzz
