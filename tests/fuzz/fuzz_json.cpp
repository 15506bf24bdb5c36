// libFuzzer target: the JSON animation reader.
#include <optional>

#include "fuzz_animation.h"

namespace {

// The same keyframes bit for bit, the same S and the same interpolation.
bool same_animation(const kf::Animation& a, const kf::Animation& b) {
  if (a.keyframes.size() != b.keyframes.size() || a.steps_per_segment != b.steps_per_segment ||
      a.interpolation != b.interpolation) {
    return false;
  }
  for (std::size_t k = 0; k < a.keyframes.size(); ++k) {
    if (a.keyframes[k].size() != b.keyframes[k].size() ||
        std::memcmp(a.keyframes[k].data(), b.keyframes[k].data(), a.keyframes[k].size() * sizeof(kf::RigTForm)) != 0) {
      return false;
    }
  }
  return true;
}

}  // namespace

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
  if (full && !same_animation(*with_fast, *full)) std::abort();
  // The fast path split in two halves on two threads (as it reads a long list) accepts only what the full
  // reader accepts, with the same doubles.
  if (const auto split = kf::parse_json_animation_fast(text, kf::fuzz::names(), 0)) {
    if (!full || !same_animation(*split, *full)) std::abort();
  }
  // A byte-order mark changes nothing: a text with one reads as the text without it (both formats).
  if (text.substr(0, 3) == "\xEF\xBB\xBF") {
    std::optional<kf::Animation> marked, plain;
    try {
      marked = kf::parse_animation(text, "fuzz", kf::fuzz::names());
    } catch (const kf::AnimationFileError&) {
    }
    try {
      plain = kf::parse_animation(text.substr(3), "fuzz", kf::fuzz::names());
    } catch (const kf::AnimationFileError&) {
    }
    if (marked.has_value() != plain.has_value() || (plain && !same_animation(*marked, *plain))) std::abort();
  }
  return kf::fuzz::check(data, size, kf::parse_json_animation, kf::AnimationFormat::json);
}
