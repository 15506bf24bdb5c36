// The editor on a scene of your own (docs/manual.md, "A scene of your own"): drags under a scaled parent, the
// refusal under a non-uniform one, and the animation file naming its scene.
#include <gtest/gtest.h>

#include <fstream>

#include "editor_harness.h"
#include "engine/scene/gltf_scene.h"
#include "test_characters.h"

namespace kf::test {
namespace {

// The textured quad's mesh on "arm", a child (1, 0, 0) of "holder", which carries `scale`.
GltfBuilder scaled_arm(const std::vector<double>& scale) {
  GltfBuilder b = textured_quad();
  b.doc()["nodes"][0]["name"] = "arm";
  b.doc()["nodes"][0]["translation"] = {1, 0, 0};
  b.add("nodes", {{"name", "holder"}, {"scale", scale}, {"children", {0}}});
  b.doc()["scenes"] = {{{"nodes", {1}}}};
  return b;
}

class EditorSceneTest : public EditorHarness {
 protected:
  FrameRenderer& frame_renderer() override { return fake_; }
  Editor& open(GltfBuilder& b) {
    const std::string bytes = b.glb();
    std::ofstream((out_dir_ / "scene.glb").string(), std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return make_editor("animation.json", 512, 512, (out_dir_ / "scene.glb").string());
  }
  Vec3 world_of(const std::string& name) {
    const Scene& s = editor_->scene();
    return world_placement(s, *frame_index_of(s, name)).rigid.t;
  }
  FakeRenderer fake_;
};

TEST_F(EditorSceneTest, ADragUnderAUniformScaleMovesTheNodeInTheWorldAsOnTheRobots) {
  GltfBuilder b = scaled_arm({2, 2, 2});
  open(b);
  // Pick ids: the ground is 1, the arm's mesh 2.
  fake_.next_pick = 2;
  EXPECT_NE(run("key p\nclick left 300 250\n").find("picked arm"), std::string::npos);
  const Vec3 before = world_of("arm");
  EXPECT_NEAR(glm::length(before - Vec3(2, 0, 0)), 0.0, 1e-12);  // (1, 0, 0) stretched by the holder's 2
  const RigTForm local_before =
      editor_->scene().rbt_nodes[*frame_index_of(editor_->scene(), std::string("arm"))]->rbt();
  run("drag right 300 250 340 250 4\n");  // 40 pixels right, in the sky camera's frame (unrotated)
  const Vec3 after = world_of("arm");
  EXPECT_GT(after.x - before.x, 0.05);
  EXPECT_NEAR(after.y, before.y, 1e-9);
  EXPECT_NEAR(after.z, before.z, 1e-9);
  // The local offset moved by half the world's: the parent's scale is taken out.
  const RigTForm local_after = editor_->scene().rbt_nodes[*frame_index_of(editor_->scene(), std::string("arm"))]->rbt();
  EXPECT_NEAR(local_after.t.x - local_before.t.x, (after.x - before.x) / 2.0, 1e-9);
  // A turn about the arcball leaves the node's world origin where it is.
  run("drag left 300 250 330 280 4\n");
  EXPECT_NEAR(glm::length(world_of("arm") - after), 0.0, 1e-9);
  EXPECT_NE(editor_->scene().rbt_nodes[*frame_index_of(editor_->scene(), std::string("arm"))]->rbt().r, local_after.r);
}

TEST_F(EditorSceneTest, ADragUnderANonUniformScaleIsRefusedNamingTheNode) {
  GltfBuilder b = scaled_arm({1, 2, 1});
  open(b);
  fake_.next_pick = 2;
  run("key p\nclick left 300 250\n");
  const RigTForm before = editor_->scene().rbt_nodes[*frame_index_of(editor_->scene(), std::string("arm"))]->rbt();
  const std::string said = run("drag left 300 250 340 280 4\n");
  EXPECT_NE(said.find("drag: refused: holder above arm has a non-uniform scale (1, 2, 1)"), std::string::npos) << said;
  EXPECT_EQ(editor_->scene().rbt_nodes[*frame_index_of(editor_->scene(), std::string("arm"))]->rbt(), before);
  // Rig factors such as 0.9999998 count as uniform.
  GltfBuilder near = scaled_arm({1, 0.9999998, 1});
  open(near);
  fake_.next_pick = 2;
  run("key p\nclick left 300 250\n");
  EXPECT_EQ(run("drag left 300 250 340 280 4\n").find("refused"), std::string::npos);
}

TEST_F(EditorSceneTest, TheAnimationFileNamesItsSceneAndOpensItWithoutTheOption) {
  GltfBuilder b = scaled_arm({1, 1, 1});
  open(b);
  run("key n\nkey w\n");
  const std::string path = (out_dir_ / "animation.json").string();
  const Animation a = read_animation_file(path, editor_->scene().node_names());
  EXPECT_EQ(a.scene, "scene.glb");  // relative to the animation file
  EXPECT_EQ(scene_named_by(path), (out_dir_ / "scene.glb").string());
  EXPECT_EQ(scene_for(path, "other.glb"), "other.glb");  // --scene wins
  // The robots' files name no scene.
  EXPECT_EQ(scene_named_by((source_dir() / "assets/animations/wave.json").string()), "");
  // A name with a quote and a backslash is written as JSON and read back.
  EXPECT_EQ(json_quote("a\"b\\c\n"), "\"a\\\"b\\\\c\\u000a\"");
}

}  // namespace
}  // namespace kf::test
