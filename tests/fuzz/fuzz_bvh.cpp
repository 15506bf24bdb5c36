// libFuzzer target: the BVH reader (the check is in fuzz_bvh.h).
#include "fuzz_bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return kf::fuzz::check_bvh(data, size);
}
