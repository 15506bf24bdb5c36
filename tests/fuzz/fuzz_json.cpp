// libFuzzer target: the JSON animation reader.
#include "fuzz_animation.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return kf::fuzz::check(data, size, kf::parse_json_animation, kf::AnimationFormat::json);
}
