// libFuzzer target: the classic text animation reader.
#include "fuzz_animation.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return kf::fuzz::check(data, size, kf::parse_classic_animation, kf::AnimationFormat::classic);
}
