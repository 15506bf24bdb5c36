// glTF out of a scene of your own (docs/formats.md, "glTF out of a scene of your own"): exports that read back. An
// image that a `data:` URI holds is kept (in the file's buffer, as a view), an external image's URI is rewritten
// relative to the output's folder, and a skinned mesh's node that has children keeps its channels; each export is
// read again, by Keyframer's own reader, with its pixels and motion.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/anim/gltf_import.h"
#include "engine/anim/scene_frame.h"
#include "engine/io/child_process.h"
#include "engine/scene/gltf_scene.h"
#include "test_characters.h"
#include "tools/gltf/gltf_export.h"
#include "tools/gltf/scene_export.h"

namespace kf::test {
namespace {

namespace fs = std::filesystem;

const fs::path kOut = fs::path(KEYFRAMER_TEST_OUTPUT_DIR) / "scene_export";

void write(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Four keyframes of the scene's own pose, the first node turned a little more in each.
Animation still_animation(const Scene& scene) {
  Animation anim;
  Frame f = frame_from_scene(scene.rbt_nodes);
  for (int k = 0; k < 4; ++k) {
    f[2].r = glm::angleAxis(0.1 * k, Vec3(0, 1, 0));
    anim.keyframes.push_back(f);
  }
  return anim;
}

// The Khronos glTF-Validator (tools/gltf/validate.cjs, from npm) finds no error in the file.
void expect_valid(const fs::path& file) {
  ChildProcess node({"node", std::string(KEYFRAMER_SOURCE_DIR) + "/tools/gltf/validate.cjs", file.string()});
  EXPECT_EQ(node.finish(), "") << file;
}

const std::vector<std::uint8_t> kPixels = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};

TEST(SceneExport, AnImageADataUriHeldIsKeptAndReadsBack) {
  GltfBuilder b = textured_quad();
  // The quad's texture as a data: URI instead of a buffer view.
  RgbaImage image;
  image.width = image.height = 2;
  image.pixels = kPixels;
  const std::string png = encode_png(image);
  b.doc()["images"][0] = {
      {"uri", "data:image/png;base64," + base64(std::vector<std::uint8_t>(png.begin(), png.end()))}};
  const fs::path in = kOut / "data_uri" / "quad.gltf";
  write(in, b.gltf());
  const Scene scene = read_gltf_scene(in.string());
  ASSERT_EQ(scene.meshes->images.at(0).rgba, kPixels);
  for (const bool glb : {false, true}) {
    const auto bytes =
        scene_gltf_bytes(scene, still_animation(scene), 30, "turn", glb, (kOut / "data_uri" / "o").string());
    const nlohmann::json doc = gltf_json(bytes);
    const auto& img = doc["images"][0];
    EXPECT_FALSE(img.contains("uri")) << img;
    ASSERT_TRUE(img.contains("bufferView")) << img;
    EXPECT_GE(img["bufferView"].get<int>(), 0);
    EXPECT_EQ(img["mimeType"], "image/png");
    const fs::path out = kOut / "data_uri" / (glb ? "out.glb" : "out.gltf");
    write(out, std::string(bytes.begin(), bytes.end()));
    const Scene back = read_gltf_scene(out.string());
    EXPECT_EQ(back.meshes->images.at(0).rgba, kPixels) << out;
    expect_valid(out);
  }
}

TEST(SceneExport, AnExternalImagesUriIsRewrittenRelativeToTheOutput) {
  RgbaImage image;
  image.width = image.height = 2;
  image.pixels = kPixels;
  const fs::path dir = kOut / "external";
  fs::remove_all(dir);
  write(dir / "a" / "tex" / "q r.png", encode_png(image));
  GltfBuilder b = textured_quad();
  b.doc()["images"][0] = {{"uri", "tex/q%20r.png"}};
  write(dir / "a" / "quad.gltf", b.gltf());
  const Scene scene = read_gltf_scene((dir / "a" / "quad.gltf").string());
  ASSERT_EQ(scene.meshes->images.at(0).rgba, kPixels);
  const fs::path out = dir / "b" / "deeper" / "out.gltf";
  const auto bytes = scene_gltf_bytes(scene, still_animation(scene), 30, "turn", false, out.string());
  EXPECT_EQ(gltf_json(bytes)["images"][0]["uri"], "../../a/tex/q%20r.png");
  write(out, std::string(bytes.begin(), bytes.end()));
  EXPECT_EQ(read_gltf_scene(out.string()).meshes->images.at(0).rgba, kPixels);
  expect_valid(out);
  // Without an output path (a caller that does not write a file) the URI stays as the file wrote it.
  EXPECT_EQ(gltf_json(scene_gltf_bytes(scene, still_animation(scene), 30, "turn", false))["images"][0]["uri"],
            "tex/q%20r.png");
}

TEST(SceneExport, ASkinnedMeshsNodeWithChildrenKeepsItsChannels) {
  // three.js's layout: the skeleton's root under the skinned mesh's node, which moves it.
  GltfBuilder b = skinned_arm();
  b.doc()["nodes"][0]["children"] = {1};
  b.doc()["scenes"] = {{{"nodes", {0}}}};
  const fs::path in = kOut / "skinned" / "arm.glb";
  write(in, b.glb());
  const Scene scene = read_gltf_scene(in.string());
  ASSERT_EQ(scene.node_names(), (std::vector<std::string>{"sky", "ground", "arm", "upper", "lower"}));
  const Animation anim = still_animation(scene);  // turns "arm" (frame index 2)
  const auto bytes = scene_gltf_bytes(scene, anim, 30, "turn", true);
  const nlohmann::json doc = gltf_json(bytes);
  int arm_channels = 0;
  for (const auto& a : doc["animations"])
    for (const auto& c : a["channels"]) arm_channels += c["target"]["node"] == 0 ? 1 : 0;
  EXPECT_EQ(arm_channels, 2);
  write(kOut / "skinned" / "out.glb", std::string(bytes.begin(), bytes.end()));
  expect_valid(kOut / "skinned" / "out.glb");
  const GltfImport back = import_gltf(std::string(bytes.begin(), bytes.end()), "arm.glb", scene.node_names());
  const std::vector<Frame> values = keyframe_values(back.animation);
  ASSERT_EQ(values.size(), anim.keyframes.size());
  for (std::size_t j = 1; j + 1 < values.size(); ++j)
    EXPECT_NEAR(std::abs(glm::dot(values[j][2].r, anim.keyframes[j][2].r)), 1.0, 1e-6) << j;
  // Without children, as before: no channel on the skinned mesh's node.
  GltfBuilder plain = skinned_arm();
  write(kOut / "skinned" / "plain.glb", plain.glb());
  const Scene flat = read_gltf_scene((kOut / "skinned" / "plain.glb").string());
  const nlohmann::json flat_doc = gltf_json(scene_gltf_bytes(flat, still_animation(flat), 30, "turn", true));
  for (const auto& a : flat_doc["animations"])
    for (const auto& c : a["channels"]) EXPECT_NE(c["target"]["node"], 0);
}

// An empty node `{}` (an unnamed group), an empty texture and a second scene with nothing in it are glTF that
// tinygltf writes as `null`, which no reader takes (fuzz_scene found it): each is written as an object that says the
// same (the node the identity's translation, the texture and the scene a name), and the export reads back.
TEST(SceneExport, EmptyObjectsAreWrittenAsObjects) {
  GltfBuilder b = textured_quad();
  b.doc()["nodes"][0]["children"] = {1};
  b.doc()["nodes"].push_back(nlohmann::json::object());
  b.doc()["textures"].push_back(nlohmann::json::object());
  b.doc()["scenes"].push_back(nlohmann::json::object());
  const fs::path in = kOut / "empty" / "quad.gltf";
  write(in, b.gltf());
  const Scene scene = read_gltf_scene(in.string());
  for (const bool glb : {false, true}) {
    const auto bytes = scene_gltf_bytes(scene, still_animation(scene), 30, "turn", glb);
    const nlohmann::json doc = gltf_json(bytes);
    EXPECT_EQ(doc["nodes"][1], (nlohmann::json{{"translation", {0.0, 0.0, 0.0}}}));
    EXPECT_EQ(doc["textures"][1], (nlohmann::json{{"name", "texture 1"}}));
    EXPECT_EQ(doc["scenes"][1], (nlohmann::json{{"name", "scene 1"}}));
    const fs::path out = kOut / "empty" / (glb ? "out.glb" : "out.gltf");
    write(out, std::string(bytes.begin(), bytes.end()));
    EXPECT_EQ(read_gltf_scene(out.string()).node_names(), scene.node_names());
    expect_valid(out);
  }
}

}  // namespace
}  // namespace kf::test
