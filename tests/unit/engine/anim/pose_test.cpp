// Reusing poses (docs/manual.md, "Reusing poses"): mirror ('x') and copy / paste (ctrl+c, ctrl+v).
#include <cstring>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "editor_harness.h"
#include "engine/anim/pose.h"
#include "engine/anim/scene_frame.h"
#include "test_util.h"

namespace kf::test {
namespace {

constexpr std::size_t kRobot1 = 2, kUpperRightArm = 3, kLowerRightArm = 4, kUpperLeftArm = 5, kLowerLeftArm = 6,
                      kHead = 11, kRobot2 = 12;

bool same_bits(const Frame& a, const Frame& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(RigTForm)) == 0;
}

TEST(Pose, MirrorTwiceIsTheIdentityBitForBit) {
  const Scene scene = make_robot_scene();
  std::mt19937_64 rng(3);
  Frame f;
  for (std::size_t i = 0; i < kRbtNodeCount; ++i) f.push_back(RigTForm(random_vec(rng), random_unit_quat(rng)));
  for (const char* robot : {"robot1", "robot2"}) {
    const RobotSlots slots = robot_slots(scene.node_names(), robot);
    EXPECT_EQ(slots.joints.size(), 9u);
    EXPECT_EQ(slots.mirror_pairs.size(), 4u);  // the arms' and legs' upper and lower parts
    EXPECT_EQ(slots.on_the_plane.size(), 1u);  // the head
    Frame m = f;
    mirror_robot(m, slots);
    EXPECT_FALSE(same_bits(m, f));
    EXPECT_EQ(m[slots.torso], f[slots.torso]);  // the torso does not change
    mirror_robot(m, slots);
    EXPECT_TRUE(same_bits(m, f)) << robot;
  }
  // The rest pose is symmetric: mirrored, each joint has its partner's rest RBT.
  Frame rest = frame_from_scene(scene.rbt_nodes);
  Frame mirrored = rest;
  mirror_robot(mirrored, robot_slots(scene.node_names(), "robot1"));
  EXPECT_EQ(mirrored[kUpperRightArm], rest[kUpperRightArm]);
  EXPECT_EQ(mirrored[kLowerLeftArm], rest[kLowerLeftArm]);
}

// The mirror formula against explicit numbers: t -> (-tx, ty, tz), q = (w, x, y, z) -> (w, x, -y, -z).
TEST(Pose, ReflectedNegatesTxAndTheQuaternionsYAndZ) {
  const RigTForm a(Vec3(1.5, -2.0, 3.25), Quat(0.5, 0.1, 0.7, -0.5));
  const RigTForm m = reflected(a);
  EXPECT_EQ(m.t, Vec3(-1.5, -2.0, 3.25));
  EXPECT_EQ(m.r.w, 0.5);
  EXPECT_EQ(m.r.x, 0.1);
  EXPECT_EQ(m.r.y, -0.7);
  EXPECT_EQ(m.r.z, 0.5);
}

// And against the geometry it stands for, computed another way: with M = diag(-1, 1, 1), the reflected transform
// maps M p to M (a p) for every point p: its matrix is M A M.
TEST(Pose, ReflectedIsTheTransformConjugatedByTheXPlanesReflection) {
  std::mt19937_64 rng(11);
  const glm::dmat4 mirror = glm::scale(glm::dmat4(1.0), glm::dvec3(-1.0, 1.0, 1.0));
  for (int round = 0; round < 100; ++round) {
    const RigTForm a(random_vec(rng), random_unit_quat(rng));
    const glm::dmat4 want = mirror * rigtform_to_matrix(a) * mirror, got = rigtform_to_matrix(reflected(a));
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(got[c][r], want[c][r], 1e-12) << "round " << round;
    }
  }
}

// mirror_robot on explicit numbers: the right upper arm takes the left's RBT reflected, and the other way round.
TEST(Pose, MirrorRobotSwapsPartnersReflectedWithExplicitNumbers) {
  const Scene scene = make_robot_scene();
  Frame f = frame_from_scene(scene.rbt_nodes);
  f[kUpperLeftArm] = RigTForm(Vec3(0.8, 0.1, 0.0), Quat(0.6, 0.0, 0.8, 0.0));
  f[kUpperRightArm] = RigTForm(Vec3(-0.8, 0.2, 0.3), Quat(0.0, 1.0, 0.0, 0.0));
  mirror_robot(f, robot_slots(scene.node_names(), "robot1"));
  EXPECT_EQ(f[kUpperRightArm], RigTForm(Vec3(-0.8, 0.1, 0.0), Quat(0.6, 0.0, -0.8, -0.0)));
  EXPECT_EQ(f[kUpperLeftArm], RigTForm(Vec3(0.8, 0.2, 0.3), Quat(0.0, 1.0, -0.0, -0.0)));
}

using PoseTest = EditorRulesTest;

// An arm raised on the right, mirrored, is the same arm raised on the left: reflected through the robot's plane.
TEST_F(PoseTest, MirroringARightArmPoseGivesTheLeftArms) {
  fake_.next_pick = pick_id_of("robot1_upper_right_arm");
  run("key p\nclick left 10 10\ndrag left 300 200 330 150\npose raised.json\n");
  const Frame raised = read_pose("raised.json");
  ASSERT_NE(raised[kUpperRightArm], make_robot_scene().rbt_nodes[kUpperRightArm]->rbt());
  const std::string said = run("key x\npose mirrored.json\n");
  EXPECT_NE(said.find("mirrored robot1's pose"), std::string::npos) << said;
  const Frame m = read_pose("mirrored.json");
  EXPECT_EQ(m[kUpperLeftArm], reflected(raised[kUpperRightArm]));
  EXPECT_EQ(m[kUpperRightArm], reflected(raised[kUpperLeftArm]));
  EXPECT_EQ(m[kLowerLeftArm], reflected(raised[kLowerRightArm]));
  EXPECT_EQ(m[kHead], reflected(raised[kHead]));
  EXPECT_EQ(m[kRobot1], raised[kRobot1]);
  for (std::size_t i = kRobot2; i < kRbtNodeCount; ++i) EXPECT_EQ(m[i], raised[i]) << "robot2 moved: " << i;
  run("key ctrl+z\npose undone.json\n");  // undoable
  EXPECT_TRUE(same_bits(read_pose("undone.json"), raised));
}

TEST_F(PoseTest, MirrorActsOnTheEyesRobotWhenNothingIsPickedAndSaysWhyWithNeither) {
  const std::string refused = run("key x\n");
  EXPECT_NE(refused.find("x: pick a part of a robot"), std::string::npos) << refused;
  EXPECT_EQ(editor_->undo_depth(), 0u);
  EXPECT_NE(run("key v\nkey v\nkey x\n").find("mirrored robot2's pose"), std::string::npos);
}

TEST_F(PoseTest, ARobotsPoseCopiedOntoTheOtherLeavesItsTorsoInPlace) {
  fake_.next_pick = pick_id_of("robot1_lower_left_arm");
  run("key p\nclick left 10 10\ndrag left 300 200 330 150\nkey ctrl+c\npose source.json\n");
  const Frame source = read_pose("source.json");
  fake_.next_pick = pick_id_of("robot2_head");
  const std::string said = run("key p\nclick left 10 10\nkey ctrl+v\npose pasted.json\n");
  EXPECT_NE(said.find("pasted robot1's pose onto robot2"), std::string::npos) << said;
  const Frame pasted = read_pose("pasted.json");
  EXPECT_EQ(pasted[kRobot2], source[kRobot2]);  // robot2's torso stays where it is
  for (std::size_t j = 1; j <= 9; ++j) EXPECT_EQ(pasted[kRobot2 + j], source[kRobot1 + j]) << "joint " << j;
  for (std::size_t i = 0; i < kRobot2; ++i) EXPECT_EQ(pasted[i], source[i]) << i;
  EXPECT_EQ(editor_->keyframes().size(), 0u);  // keyframes change only through u or n
  run("key ctrl+z\npose undone.json\n");
  EXPECT_TRUE(same_bits(read_pose("undone.json"), source));
}

TEST_F(PoseTest, TheScenesPoseCopiedAndPastedReplacesAll22) {
  const std::string nothing = run("key ctrl+v\n");
  EXPECT_NE(nothing.find("ctrl+v: nothing copied yet"), std::string::npos) << nothing;
  run("drag left 300 250 360 220\npose before.json\nkey ctrl+c\ndrag right 100 100 160 140\nkey ctrl+v\npose "
      "after.json\n");
  EXPECT_TRUE(same_bits(read_pose("after.json"), read_pose("before.json")));
  // ctrl+c works while playing; ctrl+v does not.
  write_animation("animation.json", std::vector<Frame>(4, read_pose("before.json")));
  const std::string playing = run("key i\nkey y\nkey ctrl+c\nkey ctrl+v\n");
  EXPECT_NE(playing.find("copied the scene's pose"), std::string::npos) << playing;
  EXPECT_NE(playing.find("key ctrl+v: refused while playback is running"), std::string::npos) << playing;
}

}  // namespace
}  // namespace kf::test
