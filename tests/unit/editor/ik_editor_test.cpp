// IK posing in the editor ('k', docs/manual.md "Posing by the end") through script lines and pose files: the drag
// puts the end where the spec's rules put the target, bends only the chain's two joints, gives the same pose in
// one move or eight, is one undo step, and is refused on what is not an end.
#include <gtest/gtest.h>

#include "editor_harness.h"
#include "engine/anim/scene_frame.h"
#include "engine/math/arcball.h"
#include "engine/math/two_bone_ik.h"
#include "tagged_frames.h"

namespace kf::test {
namespace {

using IkTest = EditorRulesTest;

RigTForm world_of(const Frame& pose, const std::string& name) {
  Scene scene = make_robot_scene();
  frame_to_scene(pose, scene.rbt_nodes);
  return *path_accumulated_rbt(scene.root, scene.rbt_nodes[*frame_index_of(scene, name)].get());
}

std::size_t index_of(const std::string& name) { return *frame_index_of(make_robot_scene(), name); }

// The target of section 11 for a drag of (dx, dy) pixels (y up) from the end point c0, at 512 x 512 from the sky.
Vec3 spec_target(const Frame& pose, const Vec3& c0, int dx, int dy) {
  const RigTForm eye = world_of(pose, "sky");
  const Vec3 c = inv(eye).apply_to_point(c0);
  const double s = screen_to_eye_scale(c.z, frustum_fovy_degrees(512, 512), 512);
  return c0 +
         s * (static_cast<double>(dx) * (eye.r * Vec3(1, 0, 0)) + static_cast<double>(dy) * (eye.r * Vec3(0, 1, 0)));
}

TEST_F(IkTest, ADragPutsTheEndAtTheTargetAndBendsOnlyTheChain) {
  fake_.next_pick = pick_id_of("robot1_lower_right_arm");
  const std::string said =
      run("key p\nclick left 10 10\nkey k\npose before.json\ndrag left 300 200 270 180 8\n"
          "pose after.json\n");
  EXPECT_NE(said.find("IK posing: on"), std::string::npos) << said;
  EXPECT_NE(editor_->status_line().find("| IK"), std::string::npos);
  const Frame before = read_pose("before.json"), after = read_pose("after.json");
  const std::size_t a = index_of("robot1_upper_right_arm"), b = index_of("robot1_lower_right_arm");
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (i == a || i == b) {
      EXPECT_EQ(after[i].t, before[i].t) << i;  // translations kept
      EXPECT_NE(after[i].r, before[i].r) << i;  // both joints turned
    } else {
      EXPECT_EQ(after[i], before[i]) << "node " << i << " moved";
    }
  }
  // The end: the lower arm's origin plus (0.7, 0, 0) in its frame; 30 px left and 20 up (reachable: inwards).
  const Vec3 c0 = world_of(before, "robot1_lower_right_arm").apply_to_point({0.7, 0, 0});
  const Vec3 end = world_of(after, "robot1_lower_right_arm").apply_to_point({0.7, 0, 0});
  EXPECT_LT(glm::length(end - spec_target(before, c0, -30, 20)), 1e-9);
  // The arm was straight: the elbow bends towards the lower arm's local +z (towards the sky camera here).
  const Vec3 elbow = world_of(after, "robot1_lower_right_arm").t;
  const Vec3 shoulder = world_of(after, "robot1_upper_right_arm").t;
  EXPECT_GT(elbow.z - shoulder.z, 0.05);
  // The solver's own answer, from the chain at the press.
  const RigTForm wa = world_of(before, "robot1_upper_right_arm"), wb = world_of(before, "robot1_lower_right_arm");
  const TwoBoneChain chain{wa.t, wb.t, c0, wa.r, wb.r};
  const TwoBonePose pose = solve_two_bone(chain, spec_target(before, c0, -30, 20), chain_pole(chain));
  EXPECT_LT(test::quat_distance_up_to_sign(world_of(after, "robot1_upper_right_arm").r, pose.ra), 1e-12);
  EXPECT_LT(test::quat_distance_up_to_sign(world_of(after, "robot1_lower_right_arm").r, pose.rb), 1e-12);
}

TEST_F(IkTest, OneMoveOrEightGiveTheSamePoseAndUndoGivesBackThePoseBefore) {
  fake_.next_pick = pick_id_of("robot2_lower_left_leg");
  run("key p\nclick left 10 10\nkey k\npose before.json\ndrag left 300 300 320 280 8\npose eight.json\nkey ctrl+z\n"
      "pose undone.json\ndrag left 300 300 320 280 1\npose one.json\n");
  EXPECT_EQ(read_pose("eight.json"), read_pose("one.json"));
  EXPECT_NE(read_pose("eight.json"), read_pose("before.json"));
  EXPECT_EQ(read_pose("undone.json"), read_pose("before.json"));
  EXPECT_EQ(editor_->undo_depth(), 1u);  // the second drag: one step
}

TEST_F(IkTest, WhatIsNotAnEndIsRefusedInOneLineAndNothingMoves) {
  fake_.next_pick = pick_id_of("robot1_upper_right_arm");
  std::string said =
      run("key p\nclick left 10 10\nkey k\npose before.json\ndrag left 300 200 270 180\npose after.json\n");
  EXPECT_NE(said.find("IK: robot1_upper_right_arm is not the end of a two-bone chain; pick a lower arm or a lower leg"),
            std::string::npos)
      << said;
  EXPECT_EQ(read_pose("after.json"), read_pose("before.json"));
  said = run("key p\nclick left 10 10\n");  // picks the upper arm again: fake renderer
  fake_.next_pick = 0;
  said = run("key p\nclick left 10 10\ndrag left 300 200 270 180\npose nothing.json\n");
  EXPECT_NE(said.find("IK: nothing picked"), std::string::npos) << said;
  EXPECT_EQ(read_pose("nothing.json"), read_pose("before.json"));
  // Off again: the same drag turns the sky camera as before.
  run("key k\ndrag left 300 200 270 180\npose off.json\n");
  EXPECT_NE(read_pose("off.json"), read_pose("before.json"));
}

}  // namespace
}  // namespace kf::test
