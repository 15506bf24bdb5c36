// The editor on a scene of your own (docs/manual.md, "A scene of your own"): drags under a scaled parent, the
// refusal under a non-uniform one, and the animation file naming its scene.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "editor_harness.h"
#include "engine/anim/pose.h"
#include "engine/math/arcball.h"
#include "engine/render/renderer.h"
#include "engine/scene/gltf_scene.h"

#include <glm/gtc/quaternion.hpp>
#include <set>
#include "engine/anim/gltf_import.h"
#include "test_characters.h"
#include "test_util.h"
#include "tools/gltf/scene_export.h"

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
  // The world motion is the pixels times section 4's world-per-pixel scale at the arcball centre's depth (the arm's
  // origin, seen by the unrotated sky camera of a 512 x 512 window: fovy 60 degrees), computed here.
  const RigTForm sky = editor_->scene().sky->rbt();
  ASSERT_EQ(sky.r, Quat(1, 0, 0, 0));
  const double per_pixel = (sky.t.z - before.z) * std::tan(glm::radians(30.0)) * 2.0 / 512.0;
  EXPECT_NEAR(after.x - before.x, 40.0 * per_pixel, 1e-9);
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
  // A zero scale hides what is below: a drag there is refused too, saying so.
  GltfBuilder hidden = scaled_arm({0, 0, 0});
  open(hidden);
  fake_.next_pick = 2;
  run("key p\nclick left 300 250\n");
  const std::string zero = run("drag left 300 250 340 280 4\n");
  EXPECT_NE(zero.find("drag: refused: holder above arm has a zero scale (0, 0, 0): what is below it is hidden"),
            std::string::npos)
      << zero;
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
  // The text alone: resolved against the file's folder, an absolute name kept, nothing for a file of another kind.
  EXPECT_EQ(scene_named_in(R"({"scene": "m.glb", "nodes": []})", "dir/a.json"), "dir/m.glb");
  EXPECT_EQ(scene_named_in(R"({"nodes": [], "scene": "/abs/m.glb"})", "dir/a.json"), "/abs/m.glb");
  EXPECT_EQ(scene_named_in("2 22\n", "dir/a.txt"), "");
  EXPECT_EQ(scene_named_in(R"({"asset": {"version": "2.0"}})", "dir/a.gltf"), "");
  // A name with a quote and a backslash is written as JSON and read back.
  EXPECT_EQ(json_quote("a\"b\\c\n"), "\"a\\\"b\\\\c\\u000a\"");
}

TEST(MirrorName, OneMarkerStandingAloneBetweenSeparatorsSwaps) {
  const std::set<std::string> names{"upper_arm.L", "upper_arm.R", "Left_hand", "Right_hand", "leg-l",   "leg-r",
                                    "foot left",   "foot right",  "LeftFoot",  "RightFoot",  "L_arm_L", "L_arm_R"};
  auto pair = [&](const std::string& n) {
    return mirror_name(n, [&](const std::string& s) { return names.count(s) > 0; }).value_or("-");
  };
  EXPECT_EQ(pair("upper_arm.L"), "upper_arm.R");
  EXPECT_EQ(pair("upper_arm.R"), "upper_arm.L");
  EXPECT_EQ(pair("Left_hand"), "Right_hand");
  EXPECT_EQ(pair("leg-l"), "leg-r");
  EXPECT_EQ(pair("foot left"), "foot right");
  EXPECT_EQ(pair("LeftFoot"), "-");       // not standing alone
  EXPECT_EQ(pair("L_arm_L"), "L_arm_R");  // the last marker whose swap names a node
  EXPECT_EQ(pair("hips"), "-");
}

class MannequinTest : public EditorHarness {
 protected:
  FrameRenderer& frame_renderer() override { return fake_; }
  void SetUp() override {
    EditorHarness::SetUp();
    make_editor("animation.json", 512, 512, (source_dir() / "assets/characters/mannequin.glb").string());
  }
  SgRbtNode& node(const std::string& name) {
    return *editor_->scene().rbt_nodes[*frame_index_of(editor_->scene(), name)];
  }
  // The id pass's id for joint `name` of the mannequin's skin: the ground is 1, then one id per joint in skin order.
  std::uint32_t joint_id(const std::string& name) {
    const MeshSkin& skin = editor_->scene().meshes->skins.at(0);
    for (std::size_t j = 0; j < skin.joints.size(); ++j)
      if (editor_->scene().rbt_nodes[skin.joints[j]]->name() == name) return static_cast<std::uint32_t>(2 + j);
    return 0;
  }
  void pick(const std::string& name) {
    fake_.next_pick = joint_id(name);
    EXPECT_NE(run("key p\nclick left 10 10\n").find("picked " + name), std::string::npos);
  }
  FakeRenderer fake_;
};

TEST_F(MannequinTest, TheMannequinHasItsJointsNamesAndCamera) {
  const Scene& s = editor_->scene();
  EXPECT_GE(s.meshes->skins.at(0).joints.size(), 15u);
  for (const char* name :
       {"hips", "spine", "neck", "head", "upper_arm.L", "forearm.R", "hand.L", "thigh.R", "shin.L", "foot.R"})
    EXPECT_TRUE(frame_index_of(s, std::string(name))) << name;
  EXPECT_EQ(view_names(s), "sky or front_camera");
  EXPECT_EQ(run("key v\n"), "view: front_camera\n");
}

TEST_F(MannequinTest, MirrorSwapsLeftAndRightByNameAndTwiceGivesThePoseBack) {
  const glm::dquat turn = glm::angleAxis(0.8, glm::normalize(glm::dvec3(0.3, 0.5, 1.0)));
  const RigTForm rest_l = node("forearm.L").rbt(), rest_r = node("forearm.R").rbt();
  node("forearm.L").set_rbt(RigTForm(rest_l.t, turn));
  const Frame posed = editor_->scene_frame();
  EXPECT_NE(run("key x\n").find("mirrored the scene (left and right swapped by name)"), std::string::npos);
  // The figure is symmetric in x in rest, so the right forearm takes the left's turn reflected: (w, x, -y, -z).
  const Quat r = node("forearm.R").rbt().r;
  EXPECT_NEAR(std::abs(glm::dot(r, Quat(turn.w, turn.x, -turn.y, -turn.z))), 1.0, 1e-9);
  EXPECT_NEAR(glm::length(node("forearm.R").rbt().t - rest_r.t), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(glm::dot(node("forearm.L").rbt().r, rest_l.r)), 1.0, 1e-9);  // the right one was at rest
  run("key x\n");
  const Frame back = editor_->scene_frame();
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_NEAR(glm::length(back[i].t - posed[i].t), 0.0, 1e-9) << i;
    EXPECT_NEAR(std::abs(glm::dot(back[i].r, posed[i].r)), 1.0, 1e-9) << i;
  }
  // With a node picked, its subtree mirrors in its frame and the node itself stays.
  node("hips").set_rbt(RigTForm(node("hips").rbt().t, glm::angleAxis(0.4, glm::dvec3(0, 1, 0))));
  const RigTForm hips = node("hips").rbt();
  pick("hips");
  EXPECT_NE(run("key x\n").find("mirrored hips's subtree"), std::string::npos);
  EXPECT_EQ(node("hips").rbt(), hips);
  EXPECT_NEAR(std::abs(glm::dot(node("forearm.R").rbt().r, Quat(turn.w, turn.x, -turn.y, -turn.z))), 1.0, 1e-9);
}

TEST_F(MannequinTest, CopyAndPasteASubtreeByNameKeepingItsTop) {
  node("forearm.L").set_rbt(RigTForm(node("forearm.L").rbt().t, glm::angleAxis(0.5, glm::dvec3(0, 0, 1))));
  node("hand.L").set_rbt(RigTForm(node("hand.L").rbt().t, glm::angleAxis(0.3, glm::dvec3(1, 0, 0))));
  pick("upper_arm.L");
  EXPECT_NE(run("key ctrl+c\n").find("copied upper_arm.L's pose (its subtree: 3 RBTs)"), std::string::npos);
  const RigTForm forearm = node("forearm.L").rbt(), hand = node("hand.L").rbt();
  node("forearm.L").set_rbt(RigTForm(forearm.t));
  node("hand.L").set_rbt(RigTForm(hand.t));
  const RigTForm moved_top(node("upper_arm.L").rbt().t, glm::angleAxis(1.0, glm::dvec3(0, 1, 0)));
  node("upper_arm.L").set_rbt(moved_top);
  EXPECT_NE(run("key ctrl+v\n").find("pasted upper_arm.L's pose (2 RBTs below it)"), std::string::npos);
  EXPECT_EQ(node("forearm.L").rbt(), forearm);
  EXPECT_EQ(node("hand.L").rbt(), hand);
  EXPECT_EQ(node("upper_arm.L").rbt(), moved_top);  // the top keeps its RBT, as a robot's torso does
  run("key ctrl+z\n");
  EXPECT_EQ(node("forearm.L").rbt(), RigTForm(forearm.t));
}

TEST_F(MannequinTest, AutosaveRecoveryAndTheClassicFormatKeepTheScene) {
  run("key n\nkey n\n");
  ASSERT_TRUE(editor_->autosave());
  const std::string autosave = editor_->autosave_path();
  const Animation saved = read_animation_file(autosave, editor_->scene().node_names());
  EXPECT_EQ(saved.scene, std::filesystem::path(scene_relative_to(editor_->scene().source, autosave)).generic_string());
  EXPECT_TRUE(fs::equivalent(scene_named_by(autosave), source_dir() / "assets/characters/mannequin.glb"));
  const auto recovery = editor_->save_recovery();
  ASSERT_TRUE(recovery);
  EXPECT_FALSE(scene_named_by(*recovery).empty());
  // The classic format holds the scene's frames (its node count) but cannot name it: read back with the scene.
  node("head").set_rbt(RigTForm(node("head").rbt().t, glm::angleAxis(0.3, glm::dvec3(1, 0, 0))));
  run("key u\n");
  make_editor("pose.txt", 512, 512, (source_dir() / "assets/characters/mannequin.glb").string());
  node("head").set_rbt(RigTForm(node("head").rbt().t, glm::angleAxis(0.3, glm::dvec3(1, 0, 0))));
  run("key n\nkey w\n");
  std::ifstream in(out_dir_ / "pose.txt");
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "1 21");
  EXPECT_EQ(scene_named_by((out_dir_ / "pose.txt").string()), "");
  const Animation back = read_animation_file((out_dir_ / "pose.txt").string(), editor_->scene().node_names());
  EXPECT_NEAR(std::abs(glm::dot(back.keyframes[0][*frame_index_of(editor_->scene(), std::string("head"))].r,
                                Quat(glm::angleAxis(0.3, glm::dvec3(1, 0, 0))))),
              1.0, 1e-12);
}

// IK on a scene of your own: the picked node's origin is the end, its parent B and grandparent A bend. The hand is
// dragged 40 pixels in (left) and 30 up: it lands on T = C0 + s (dx X + dy Y), within reach; only A's and B's rotations
// change. (Outward it could not reach: the T-posed arm is straight.)
TEST_F(MannequinTest, IkDragsAPickedNodesOriginWithItsParentAndGrandparent) {
  const Scene& s = editor_->scene();
  const std::size_t hand = *frame_index_of(s, std::string("hand.L"));
  const Vec3 c0 = world_placement(s, hand).rigid.t;
  const Frame before = editor_->scene_frame();
  pick("hand.L");
  EXPECT_NE(run("key k\n").find("drag a picked node by its origin"), std::string::npos);
  run("drag left 300 200 260 170 6\n");
  const RigTForm eye = world_placement(s, 0).rigid;
  const Vec3 in_eye = inv(eye).apply_to_point(c0);
  const double scale = screen_to_eye_scale(in_eye.z, frustum_fovy_degrees(512, 512), 512);
  const Vec3 target = c0 + scale * (-40.0 * (eye.r * Vec3(1, 0, 0)) + 30.0 * (eye.r * Vec3(0, 1, 0)));
  EXPECT_NEAR(glm::length(world_placement(s, hand).rigid.t - target), 0.0, 1e-9);
  const Frame after = editor_->scene_frame();
  for (std::size_t i = 0; i < after.size(); ++i) {
    const std::string& name = s.rbt_nodes[i]->name();
    EXPECT_EQ(after[i].t, before[i].t) << name;
    if (name != "upper_arm.L" && name != "forearm.L") {
      EXPECT_EQ(after[i].r, before[i].r) << name;
    }
  }
  EXPECT_NE(after[*frame_index_of(s, std::string("forearm.L"))].r,
            before[*frame_index_of(s, std::string("forearm.L"))].r);
  // The skeleton root's child has no grandparent in the file: not an end.
  pick("hips");
  EXPECT_NE(run("drag left 300 200 330 180 6\n").find("IK: hips is not the end of a two-bone chain"),
            std::string::npos);
}

// 'i' on a glTF file of the scene (here one keyframer-gltf would write): the animation by name, the nodes it does
// not animate (the sky camera, the ground) in the scene's own pose.
TEST_F(MannequinTest, ReadingAGltfAnimationOfTheScene) {
  Animation anim;
  Frame f = editor_->scene_frame();
  for (int k = 0; k < 4; ++k) {
    f[*frame_index_of(editor_->scene(), std::string("head"))].r = glm::angleAxis(0.1 * k, glm::dvec3(0, 1, 0));
    anim.keyframes.push_back(f);
  }
  const std::vector<std::uint8_t> glb = scene_gltf_bytes(editor_->scene(), anim, 30, "nod", true);
  std::ofstream((out_dir_ / "nod.glb").string(), std::ios::binary)
      .write(reinterpret_cast<const char*>(glb.data()), static_cast<std::streamsize>(glb.size()));
  const RigTForm sky = node("sky").rbt();
  make_editor("nod.glb", 512, 512, (source_dir() / "assets/characters/mannequin.glb").string());
  EXPECT_NE(run("key i\n").find("read 4 keyframes from nod.glb"), std::string::npos);
  ASSERT_EQ(editor_->keyframes().size(), 4u);
  EXPECT_EQ(editor_->keyframes().at(0)[0], sky);  // the sky camera: the scene's own
  EXPECT_NEAR(std::abs(glm::dot(editor_->keyframes().at(2)[*frame_index_of(editor_->scene(), std::string("head"))].r,
                                Quat(glm::angleAxis(0.2, glm::dvec3(0, 1, 0))))),
              1.0, 1e-6);
}

// Trails on a scene of your own: the picked node's origin through the world (its parents' motion included); nothing
// picked, the roots that hold the skin's joints or draw a mesh (the skeleton's root and the body's node).
TEST_F(MannequinTest, TrailsFollowThePickedNodeOrTheRootsHoldingTheCharacter) {
  const std::size_t hips = *frame_index_of(editor_->scene(), std::string("hips"));
  for (int k = 0; k < 4; ++k) {
    node("hips").set_rbt(RigTForm(Vec3(0.0, 1.0, 0.25 * k)));
    run("key n\n");
  }
  run("key t\n");
  editor_->frame_desc();  // trails are made for the frame
  ASSERT_EQ(editor_->trails().size(), 2u);
  EXPECT_EQ(editor_->scene().rbt_nodes[editor_->trails()[0].node]->name(), "mannequin");
  EXPECT_EQ(editor_->scene().rbt_nodes[editor_->trails()[1].node]->name(), "body");
  pick("hand.L");
  editor_->frame_desc();
  ASSERT_EQ(editor_->trails().size(), 1u);
  const MotionTrail& trail = editor_->trails()[0];
  // The hand rides on the hips: its dots (keyframes 0 .. n-1, list entries 1 .. 2) step 0.25 along z, at the hand's
  // rest offset from the hips.
  const Vec3 offset =
      world_placement(editor_->scene(), *frame_index_of(editor_->scene(), std::string("hand.L"))).rigid.t -
      world_placement(editor_->scene(), hips).rigid.t;
  for (std::size_t k = 0; k < trail.keys.size(); ++k)
    EXPECT_NEAR(glm::length(trail.keys[k] - (glm::dvec3(0.0, 1.0, 0.25 * static_cast<double>(k + 1)) + offset)), 0.0,
                1e-9)
        << k;
}

// The export of an animation in which every node moves (a random translation and rotation in every keyframe): every
// node of the file has one translation and one rotation channel, but the node that carries the skinned mesh (glTF
// ignores its transform), and importing the file back gives every node's every key (to float precision).
TEST_F(MannequinTest, TheExportHasEveryNodesChannelsAndARoundTripKeepsEveryMotion) {
  const Scene& scene = editor_->scene();
  std::mt19937_64 rng(36);
  Animation anim;
  for (int k = 0; k < 5; ++k) {
    Frame f = editor_->scene_frame();
    for (std::size_t i = 2; i < f.size(); ++i) f[i] = RigTForm(test::random_vec(rng, 1.0), test::random_unit_quat(rng));
    anim.keyframes.push_back(f);
  }
  const std::vector<std::uint8_t> glb = scene_gltf_bytes(scene, anim, 30, "every", true);
  const std::string bytes(glb.begin(), glb.end());
  const nlohmann::json doc = gltf_json(bytes);
  const auto& nodes = doc["nodes"];
  const nlohmann::json* every = nullptr;
  for (const auto& a : doc["animations"])
    if (a["name"] == "every") every = &a;
  ASSERT_NE(every, nullptr);
  std::map<std::pair<int, std::string>, int> channels;
  for (const auto& c : (*every)["channels"]) ++channels[{c["target"]["node"].get<int>(), c["target"]["path"]}];
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    const bool skinned_mesh = nodes[n].contains("mesh") && nodes[n].contains("skin");
    for (const char* path : {"translation", "rotation"})
      EXPECT_EQ((channels[{static_cast<int>(n), path}]), skinned_mesh ? 0 : 1)
          << nodes[n].value("name", "?") << " " << path;
  }
  const GltfImport back = import_gltf(bytes, "every.glb", scene.node_names());
  const std::vector<Frame> values = keyframe_values(back.animation);
  ASSERT_EQ(values.size(), anim.keyframes.size());  // keyframes 0 .. n-1 exported, -1 and n repeated on import
  for (std::size_t j = 1; j + 1 < anim.keyframes.size(); ++j) {
    for (std::size_t i = 2; i < scene.rbt_nodes.size(); ++i) {
      const std::string& name = scene.rbt_nodes[i]->name();
      if (name == "body") continue;  // the skinned mesh's node: not animated in the file
      EXPECT_LT(glm::length(values[j][i].t - anim.keyframes[j][i].t), 1e-6) << name << " keyframe " << j;
      EXPECT_LT(test::quat_distance_up_to_sign(values[j][i].r, anim.keyframes[j][i].r), 1e-6)
          << name << " keyframe " << j;
    }
  }
}

// keyframer-gltf --scene: the file as it was (its nodes, mesh, skin, image, camera, other animations) plus the
// keyframes as one animation of the given name, replacing one of that name.
TEST_F(MannequinTest, TheExportKeepsTheFileAndReplacesAnAnimationOfItsName) {
  Animation anim;
  for (int k = 0; k < 4; ++k) anim.keyframes.push_back(editor_->scene_frame());
  const auto once = scene_gltf_bytes(editor_->scene(), anim, 30, "nod", true);
  const std::string first(once.begin(), once.end());
  std::ofstream((out_dir_ / "first.glb").string(), std::ios::binary) << first;
  Scene with_nod = read_gltf_scene((out_dir_ / "first.glb").string());
  // Exported again under another name and then under "nod": "other" stays, "nod" is there once.
  const auto other = scene_gltf_bytes(with_nod, anim, 30, "other", true);
  std::ofstream((out_dir_ / "second.glb").string(), std::ios::binary)
      .write(reinterpret_cast<const char*>(other.data()), static_cast<std::streamsize>(other.size()));
  const Scene both = read_gltf_scene((out_dir_ / "second.glb").string());
  const auto again = scene_gltf_bytes(both, anim, 30, "nod", true);
  const std::string third(again.begin(), again.end());
  const Scene back = parse_gltf_scene(third, "third.glb");
  EXPECT_EQ(back.node_names(), editor_->scene().node_names());
  EXPECT_EQ(back.meshes->images.size(), 1u);
  EXPECT_EQ(back.meshes->skins.at(0).joints.size(), 16u);
  EXPECT_EQ(view_names(back), "sky or front_camera");
  EXPECT_EQ(back.meshes->primitives.at(0).vertices.size(), editor_->scene().meshes->primitives.at(0).vertices.size());
  GltfImportOptions pick;
  pick.animation = "other";
  EXPECT_NO_THROW(import_gltf(third, "third.glb", back.node_names(), pick));
  pick.animation = "nod";
  EXPECT_NO_THROW(import_gltf(third, "third.glb", back.node_names(), pick));
  // Two animations, not three: the second "nod" replaced the first.
  try {
    pick.animation = "2";
    import_gltf(third, "third.glb", back.node_names(), pick);
    ADD_FAILURE() << "a third animation";
  } catch (const AnimationFileError& e) {
    EXPECT_NE(std::string(e.what()).find("the file has 2"), std::string::npos) << e.what();
  }
}

TEST_F(MannequinTest, BonesShowLinesAndDotsAndADotWithinSixPixelsPicksItsJoint) {
  EXPECT_EQ(run("key b\n"), "bones: shown\n");
  const FrameDesc desc = editor_->frame_desc();
  std::size_t over = 0;
  for (const FrameDesc::Polyline& line : desc.lines) {
    EXPECT_TRUE(line.over);
    EXPECT_EQ(line.colour, kArcballColour);
    ++over;
  }
  // 16 joints: 15 lines to a parent joint, 16 dots.
  EXPECT_EQ(over, 31u);
  // Each dot is a filled ring around its joint, facing the eye: 13 points round it (each twice, the first and last
  // the same), and spokes through the joint after every other one; 3 pixels across on screen, so all at one distance
  // from the joint, in the plane square to the eye's view.
  const Scene& scene = editor_->scene();
  const RigTForm eye = world_placement(scene, 0).rigid;
  std::size_t dots = 0;
  for (const FrameDesc::Polyline& line : desc.lines) {
    if (line.points->size() == 2) continue;  // a bone
    ++dots;
    ASSERT_EQ(line.points->size(), 33u);
    const glm::dvec3 centre((*line.points)[1]);
    const Vec3 in_eye = inv(eye).apply_to_point(centre);
    // 3 pixels at depth z with a 60-degree vertical field of view over 512 pixels: 3 * 2 |z| tan(30 deg) / 512.
    const double r = 3.0 * 2.0 * -in_eye.z * std::tan(glm::radians(30.0)) / 512.0;
    std::size_t at_centre = 0;
    for (const glm::vec3& p : *line.points) {
      const Vec3 d = inv(eye).apply_to_point(Vec3(p)) - in_eye;
      EXPECT_NEAR(d.z, 0.0, 1e-6);
      if (glm::length(d) < 1e-6) {
        ++at_centre;
      } else {
        EXPECT_NEAR(glm::length(d), r, 1e-6);
      }
    }
    EXPECT_EQ(at_centre, 7u);
  }
  EXPECT_EQ(dots, 16u);
  // The head joint's dot on screen: a click 5 pixels off picks it without the id pass; 8 pixels off, the id pass.
  const Scene& s = editor_->scene();
  const Vec3 head = world_placement(s, *frame_index_of(s, std::string("head"))).rigid.t;
  const Vec3 in_eye = inv(world_placement(s, 0).rigid).apply_to_point(head);
  const auto at = eye_to_screen(in_eye, frustum_fovy_degrees(512, 512), 512, 512);
  ASSERT_TRUE(at);
  const int x = static_cast<int>(std::lround(at->x)), y = 511 - static_cast<int>(std::lround(at->y));
  fake_.next_pick = 0;
  const std::size_t picks = fake_.picks.size();
  EXPECT_NE(run("key p\nclick left " + std::to_string(x + 3) + " " + std::to_string(y + 4) + "\n").find("picked head"),
            std::string::npos);
  EXPECT_EQ(fake_.picks.size(), picks);  // no id pass
  EXPECT_NE(run("key p\nclick left " + std::to_string(x + 8) + " " + std::to_string(y) + "\n").find("picked nothing"),
            std::string::npos);
  EXPECT_EQ(run("key b\n"), "bones: hidden\n");
  // Allowed while playing; a scene with no skin has no bones.
  make_editor();
  EXPECT_EQ(run("key b\n"), "b: this scene has no skin, so no bones to show\n");
}

}  // namespace
}  // namespace kf::test
