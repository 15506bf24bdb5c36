// libFuzzer target: the JSON animation reader.
#include <optional>

#include "fuzz_animation.h"

// Also differential: the fast path and the full reader accept the same inputs with the same doubles.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::optional<kf::Animation> with_fast, full;
  try {
    with_fast = kf::parse_json_animation(text, "fuzz", kf::fuzz::names());
  } catch (const kf::AnimationFileError&) {
  }
  try {
    full = kf::parse_json_animation_full(text, "fuzz", kf::fuzz::names());
  } catch (const kf::AnimationFileError&) {
  }
  if (with_fast.has_value() != full.has_value()) std::abort();
  if (full) {
    if (with_fast->keyframes.size() != full->keyframes.size() ||
        with_fast->steps_per_segment != full->steps_per_segment || with_fast->interpolation != full->interpolation) {
      std::abort();
    }
    for (std::size_t k = 0; k < full->keyframes.size(); ++k) {
      if (std::memcmp(with_fast->keyframes[k].data(), full->keyframes[k].data(),
                      full->keyframes[k].size() * sizeof(kf::RigTForm)) != 0) {
        std::abort();
      }
    }
  }
  // The fast path split in two halves on two threads (as it reads a long list) accepts only what the full
  // reader accepts, with the same doubles.
  if (const auto split = kf::parse_json_animation_fast(text, kf::fuzz::names(), 0)) {
    if (!full || split->keyframes.size() != full->keyframes.size() ||
        split->steps_per_segment != full->steps_per_segment || split->interpolation != full->interpolation) {
      std::abort();
    }
    for (std::size_t k = 0; k < full->keyframes.size(); ++k) {
      if (std::memcmp(split->keyframes[k].data(), full->keyframes[k].data(),
                      full->keyframes[k].size() * sizeof(kf::RigTForm)) != 0) {
        std::abort();
      }
    }
  }
  return kf::fuzz::check(data, size, kf::parse_json_animation, kf::AnimationFormat::json);
}
