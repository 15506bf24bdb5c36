// libFuzzer target: the JSON animation reader (simdjson's On-Demand parser under our schema).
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
    const kf::Frame fa = a.keyframes[k].frame(), fb = b.keyframes[k].frame();
    if (fa.size() != fb.size() || std::memcmp(fa.data(), fb.data(), fa.size() * sizeof(kf::RigTForm)) != 0) {
      return false;
    }
  }
  return true;
}

}  // namespace

// Whatever the input: one line naming the file, or a sound animation that writes and reads back bit for bit
// (fuzz::check). And a byte-order mark changes nothing: a text with one reads as the text without it.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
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
