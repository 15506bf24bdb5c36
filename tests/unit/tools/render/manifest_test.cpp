// Frame manifests: SHA-256 as the standard gives it, a manifest read back as written, and a broken one refused in
// one line naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/io/file_io.h"
#include "tools/render/manifest.h"

namespace kf {
namespace {

namespace fs = std::filesystem;

TEST(Manifest, Sha256IsTheStandardOne) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  RgbaImage one;
  one.width = one.height = 1;
  one.pixels = {'a', 'b', 'c', 'd'};
  EXPECT_EQ(pixels_sha256(one), sha256_hex("abcd"));
}

TEST(Manifest, ReadsBackWhatWasWrittenOneFrameALine) {
  const fs::path dir = fs::path(KEYFRAMER_TEST_OUTPUT_DIR) / "Manifest";
  fs::create_directories(dir);
  Manifest m;
  m.animation = "/a/wave.json";
  m.animation_sha256 = sha256_hex("x");
  m.width = 64;
  m.height = 48;
  m.view = "robot1";
  m.steps_per_segment = 7;
  m.interpolation = "catmull_rom";
  m.onion = true;
  m.trails = {"robot1_head"};
  m.loops = 3;
  m.device = "llvmpipe";
  m.driver_version = 42;
  m.vulkan_api = "1.3.230";
  m.frames = {{0, 10, sha256_hex("p0"), sha256_hex("r0")}, {1, 11, sha256_hex("p1"), sha256_hex("r1")}};
  const std::string path = (dir / "m.json").string();
  write_manifest(path, m);
  const Manifest back = read_manifest(path);
  EXPECT_EQ(back.animation, m.animation);
  EXPECT_EQ(back.view, "robot1");
  EXPECT_EQ(back.loops, 3);
  EXPECT_EQ(back.trails, m.trails);
  EXPECT_EQ(back.driver_version, 42u);
  EXPECT_EQ(back.frames, m.frames);
  const std::string text = read_file(path);
  const std::string line = "\n{\"frame\":1,\"pixels_sha256\":\"" + sha256_hex("r1") + "\",\"png_sha256\":\"" +
                           sha256_hex("p1") + "\",\"step\":11}";
  EXPECT_NE(text.find(line), std::string::npos) << text;
}

TEST(Manifest, ABrokenManifestIsOneLineNamingTheFile) {
  const fs::path dir = fs::path(KEYFRAMER_TEST_OUTPUT_DIR) / "Manifest";
  fs::create_directories(dir);
  const std::string path = (dir / "bad.json").string();
  const std::pair<std::string, std::string> cases[] = {
      {"{not json", "not a manifest"},
      {"{\"format\": \"keyframer-animation\"}", "not a keyframer-manifest file"},
      {"{\"format\": \"keyframer-manifest\", \"version\": 2}", "manifest version 2 is not supported"},
      {"{\"format\": \"keyframer-manifest\", \"version\": 1}", "a broken manifest: "},
  };
  for (const auto& [text, words] : cases) {
    std::ofstream(path, std::ios::trunc) << text;
    try {
      read_manifest(path);
      ADD_FAILURE() << "no error for " << text;
    } catch (const FileError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
      EXPECT_NE(what.find(words), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace kf
