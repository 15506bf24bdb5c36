// Replays the fuzzers' seed corpora and every saved regression (tests/fuzz/regressions: each crash a fuzzer
// finds is added there) through the same checks the fuzz targets make, in the normal build.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../fuzz/fuzz_animation.h"
#include "../fuzz/fuzz_bvh.h"
#include "../fuzz/fuzz_gltf.h"
#include "../fuzz/fuzz_scene.h"

namespace kf {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> inputs(const std::string& target) {
  std::vector<std::string> out;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = fs::path(KEYFRAMER_TEST_DATA) / "fuzz" / kind / target;
    if (!fs::exists(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      std::ifstream in(e.path(), std::ios::binary);
      std::stringstream s;
      s << in.rdbuf();
      out.push_back(s.str());
    }
  }
  return out;
}

int replay(const std::string& target, int (*one)(const std::uint8_t*, std::size_t)) {
  int n = 0;
  for (const std::string& input : inputs(target)) {
    one(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
    ++n;
  }
  return n;
}

TEST(FuzzCorpus, JsonReaderHoldsOnEverySavedInput) {
  EXPECT_GE(
      replay("json", [](const std::uint8_t* d,
                        std::size_t n) { return fuzz::check(d, n, parse_json_animation, AnimationFormat::json); }),
      4);
}

TEST(FuzzCorpus, ClassicReaderHoldsOnEverySavedInput) {
  EXPECT_GE(replay("classic",
                   [](const std::uint8_t* d, std::size_t n) {
                     return fuzz::check(d, n, parse_classic_animation, AnimationFormat::classic);
                   }),
            4);
}

TEST(FuzzCorpus, GltfImporterHoldsOnEverySavedInput) { EXPECT_GE(replay("gltf", fuzz::check_gltf), 4); }
TEST(FuzzCorpus, SceneReaderHoldsOnEverySavedInput) { EXPECT_GE(replay("scene", fuzz::check_scene), 5); }
TEST(FuzzCorpus, BvhReaderHoldsOnEverySavedInput) { EXPECT_GE(replay("bvh", fuzz::check_bvh), 4); }

}  // namespace
}  // namespace kf
