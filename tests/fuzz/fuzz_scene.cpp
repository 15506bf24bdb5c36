// libFuzzer target: the glTF scene reader (the check is in fuzz_scene.h).
#include "fuzz_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return kf::fuzz::check_scene(data, size);
}
