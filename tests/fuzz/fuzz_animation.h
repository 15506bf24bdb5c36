#pragma once
// Shared by the two reader fuzzers: whatever the input, the reader either throws AnimationFileError (one line,
// naming the file) or returns frames of unit, finite quaternions that write and read back bit for bit.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "engine/anim/animation_file.h"
#include "engine/scene/robot_scene.h"

namespace kf::fuzz {

inline const std::vector<std::string>& names() {
  static const std::vector<std::string> n = make_robot_scene().node_names();
  return n;
}

// What every reader must give back: frames of the scene's size, each holding a key, unit finite quaternions and
// finite translations in every key (a slot without one is kNoKey), and a file in `format` that reads back bit for
// bit.
inline void expect_sound(const Animation& anim, AnimationFormat format) {
  for (const Keyframe& keyframe : anim.keyframes) {
    if (keyframe.size() != names().size()) std::abort();
    if (keyframe.key_count() == 0) std::abort();  // a keyframe holds at least one key
    for (const RigTForm& r : keyframe.frame()) {
      if (!is_key(r)) {  // no key of this node: exactly kNoKey, bit for bit
        if (std::memcmp(&r, &kNoKey, sizeof r) != 0) std::abort();
        continue;
      }
      const double n = glm::length(r.r);
      if (!std::isfinite(n) || std::abs(n - 1.0) > 1e-9) std::abort();
      // Translations may be huge (only NaN and infinity are errors), but never non-finite.
      if (!std::isfinite(r.t.x) || !std::isfinite(r.t.y) || !std::isfinite(r.t.z)) std::abort();
    }
  }
  const Animation back = parse_animation(format_animation(anim, names(), format), "again", names());
  if (back.keyframes.size() != anim.keyframes.size()) std::abort();
  for (std::size_t k = 0; k < anim.keyframes.size(); ++k) {
    const Frame a = anim.keyframes[k].frame(), b = back.keyframes[k].frame();
    if (std::memcmp(b.data(), a.data(), a.size() * sizeof(RigTForm)) != 0) {
      std::abort();
    }
  }
}

// A reader either throws AnimationFileError (one line naming the file) or returns a sound animation.
template <typename Reader>
int check(const std::uint8_t* data, std::size_t size, Reader read, AnimationFormat format) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Animation anim;
  try {
    anim = read(text, "fuzz", names());
  } catch (const AnimationFileError& e) {
    const std::string m = e.what();
    if (m.rfind("fuzz", 0) != 0 || m.find('\n') != std::string::npos) std::abort();
    return 0;
  }
  expect_sound(anim, format);
  return 0;
}

}  // namespace kf::fuzz
