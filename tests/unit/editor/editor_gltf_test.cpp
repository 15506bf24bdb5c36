// The editor reads glTF (docs/manual.md, "Animation files"): `i` and --load take a .gltf or .glb by content, `w`
// then writes NAME.json beside it (a glTF file is read, never written), and a broken glTF changes nothing.
#include <fstream>

#include "editor_harness.h"
#include "tagged_frames.h"
#include "tools/gltf/gltf_export.h"

namespace kf::test {
namespace {

using EditorGltfTest = EditorRulesTest;

void write_bytes(const fs::path& p, const std::vector<std::uint8_t>& bytes) {
  std::ofstream(p, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

TEST_F(EditorGltfTest, ReadsAGlbAndWritesJsonBesideIt) {
  Animation anim;
  anim.keyframes = keyframes_of(tagged_frames(6));
  const std::vector<std::uint8_t> glb = gltf_file_bytes(anim, 40, true);
  write_bytes(out_dir_ / "moves.glb", glb);
  make_editor("moves.glb");
  const std::string out = run("key i\n");
  EXPECT_NE(out.find("read 6 keyframes from moves.glb"), std::string::npos) << out;
  ASSERT_EQ(editor_->keyframes().size(), 6u);
  EXPECT_NEAR(tag_of(editor_->keyframes().at(2)), 3.0, 1e-6);  // keyframe 1 (the list's third), tagged 3
  EXPECT_EQ(editor_->clock().steps_per_segment(), 40);
  EXPECT_EQ(editor_->write_path(), "moves.json");
  const std::string wrote = run("key n\nkey w\n");
  EXPECT_NE(wrote.find("wrote 7 keyframes to moves.json (moves.glb is glTF, read and never written"), std::string::npos)
      << wrote;
  std::ifstream in(out_dir_ / "moves.glb", std::ios::binary);
  const std::vector<std::uint8_t> after((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(after, glb);  // untouched
  EXPECT_EQ(read_animation_file((out_dir_ / "moves.json").string(), make_robot_scene().node_names()).keyframes.size(),
            7u);
}

TEST_F(EditorGltfTest, ABrokenGltfChangesNothing) {
  write_animation("animation.json", tagged_frames(5));
  make_editor();
  run("key i\nkey >\n");
  std::ofstream(out_dir_ / "animation.json")
      << R"({"asset": {"version": "2.0"}, "animations": [{"channels": [{"sampler": 7, "target": {"node": 0, "path": "translation"}}], "samplers": []}], "nodes": [{"name": "robot1"}]})";
  const std::size_t depth = editor_->undo_depth();
  const Frame scene = editor_->scene_frame();
  const std::string out = run("key i\n");
  EXPECT_NE(out.find("i: animation.json: animation 0, channel 0: no sampler 7; nothing changed"), std::string::npos)
      << out;
  EXPECT_EQ(editor_->keyframes().size(), 5u);
  EXPECT_EQ(editor_->keyframes().current_index(), 1u);
  EXPECT_EQ(editor_->undo_depth(), depth);
  expect_same_frame(editor_->scene_frame(), scene);
}

}  // namespace
}  // namespace kf::test
