// libFuzzer target: the glTF importer (the check is in fuzz_gltf.h).
#include "fuzz_gltf.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return kf::fuzz::check_gltf(data, size);
}
