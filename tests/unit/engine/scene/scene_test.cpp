#include <gtest/gtest.h>

#include <set>

#include "engine/scene/robot_scene.h"
#include "test_util.h"

namespace kf {
namespace {

const std::vector<std::string> kExpectedNames = {"sky",
                                                 "ground",
                                                 "robot1",
                                                 "robot1_upper_right_arm",
                                                 "robot1_lower_right_arm",
                                                 "robot1_upper_left_arm",
                                                 "robot1_lower_left_arm",
                                                 "robot1_upper_right_leg",
                                                 "robot1_lower_right_leg",
                                                 "robot1_upper_left_leg",
                                                 "robot1_lower_left_leg",
                                                 "robot1_head",
                                                 "robot2",
                                                 "robot2_upper_right_arm",
                                                 "robot2_lower_right_arm",
                                                 "robot2_upper_left_arm",
                                                 "robot2_lower_left_arm",
                                                 "robot2_upper_right_leg",
                                                 "robot2_lower_right_leg",
                                                 "robot2_upper_left_leg",
                                                 "robot2_lower_left_leg",
                                                 "robot2_head"};

std::shared_ptr<SgRbtNode> node(const Scene& s, const std::string& name) {
  for (const auto& n : s.rbt_nodes) {
    if (n->name() == name) return n;
  }
  return nullptr;
}

Vec3 world_position(const Scene& s, const std::string& name) {
  return path_accumulated_rbt(s.root, node(s, name).get())->t;
}

TEST(RobotScene, PreOrderDumpGivesThe22NamesInOrder) {
  const Scene s = make_robot_scene();
  EXPECT_EQ(s.node_names(), kExpectedNames);
  EXPECT_EQ(s.rbt_nodes.size(), kRbtNodeCount);
  for (const auto& name : s.node_names())
    EXPECT_EQ(name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_"), std::string::npos);
}

TEST(RobotScene, RestPoses) {
  const Scene s = make_robot_scene();
  EXPECT_EQ(s.sky->rbt(), RigTForm(Vec3(0, 0.25, 4)));
  EXPECT_EQ(s.ground->rbt(), RigTForm());
  EXPECT_EQ(s.robot1->rbt(), RigTForm(Vec3(-2, 1, 0)));
  EXPECT_EQ(s.robot2->rbt(), RigTForm(Vec3(2, 1, 0)));
  EXPECT_EQ(node(s, "robot2_lower_left_arm")->rbt(), RigTForm(Vec3(-0.7, 0, 0)));
  EXPECT_EQ(node(s, "robot1_upper_right_leg")->rbt(), RigTForm(Vec3(0.375, -0.75, 0)));
}

TEST(RobotScene, WorldPositionsOfJoints) {
  const Scene s = make_robot_scene();
  EXPECT_EQ(world_position(s, "robot1_head"), Vec3(-2, 1.75, 0));
  EXPECT_EQ(world_position(s, "robot1_lower_right_arm"), Vec3(-2 + 0.5 + 0.7, 1.75, 0));
  EXPECT_EQ(world_position(s, "robot2_lower_left_leg"), Vec3(2 - 0.375, 1 - 0.75 - 1, 0));
  EXPECT_EQ(world_position(s, "sky"), Vec3(0, 0.25, 4));
}

TEST(RobotScene, PathAccumulatedRbtComposesRotations) {
  Scene s = make_robot_scene();
  s.robot1->set_rbt(RigTForm(Vec3(-2, 1, 0), quat_from_axis_angle(Vec3(0, 1, 0), 90.0)));
  // A quarter turn about +y takes the arm's +x offset to -z.
  const Vec3 p = world_position(s, "robot1_upper_right_arm");
  EXPECT_LT(test::max_abs(p, Vec3(-2, 1.75, -0.5)), 1e-15);
  EXPECT_EQ(parent_rbt_node(s.root, node(s, "robot1_lower_right_arm").get()), node(s, "robot1_upper_right_arm").get());
  EXPECT_EQ(parent_rbt_node(s.root, s.robot1.get()), nullptr);
}

TEST(RobotScene, DrawListHolds21ShapesWithTransformsColoursAndPickIds) {
  const Scene s = make_robot_scene();
  const auto items = collect_draw_list(s.root);
  ASSERT_EQ(items.size(), 21u);
  std::set<std::uint32_t> ids;
  int red = 0, blue = 0, green = 0;
  for (const auto& item : items) {
    ids.insert(item.pick_id);
    if (item.colour == kRobot1Colour) ++red;
    if (item.colour == kRobot2Colour) ++blue;
    if (item.colour == kGroundColour) ++green;
    ASSERT_NE(item.owner, nullptr);
  }
  EXPECT_EQ(ids.size(), 21u);
  EXPECT_EQ(ids.count(0), 0u);
  EXPECT_EQ(red, 10);
  EXPECT_EQ(blue, 10);
  EXPECT_EQ(green, 1);
  // Ground: a plane at y = -2 spanning [-10, 10].
  const DrawItem& ground = items[0];
  EXPECT_EQ(ground.shape, ShapeKind::ground);
  EXPECT_EQ(ground.owner, s.ground.get());
  const glm::dvec4 corner = ground.model * glm::dvec4(1, 0, 1, 1);
  EXPECT_EQ(Vec3(corner), Vec3(10, -2, 10));
  // robot1's torso: a cube 1 x 1.5 x 0.25 at (-2, 1, 0), owned by robot1.
  const DrawItem& torso = items[1];
  EXPECT_EQ(torso.shape, ShapeKind::cube);
  EXPECT_EQ(torso.owner, s.robot1.get());
  EXPECT_EQ(Vec3(torso.model * glm::dvec4(0.5, 0.5, 0.5, 1)), Vec3(-1.5, 1.75, 0.125));
  // robot1's head: radius 0.35 sphere centred 0.525 above the head joint at (-2, 1.75, 0).
  const DrawItem& head = items[10];
  EXPECT_EQ(head.shape, ShapeKind::sphere);
  EXPECT_EQ(head.owner, node(s, "robot1_head").get());
  EXPECT_EQ(Vec3(head.model * glm::dvec4(0, 0, 0, 1)), Vec3(-2, 2.275, 0));
  EXPECT_EQ(Vec3(head.model * glm::dvec4(1, 0, 0, 1)), Vec3(-1.65, 2.275, 0));
  // The upper right arm: sphere scaled (0.35, 0.125, 0.125) centred 0.35 along +x from its joint.
  const DrawItem& arm = items[2];
  EXPECT_EQ(arm.owner, node(s, "robot1_upper_right_arm").get());
  EXPECT_LT(test::max_abs(Vec3(arm.model * glm::dvec4(1, 1, 0, 1)), Vec3(-2 + 0.5 + 0.7, 1.75 + 0.125, 0)), 1e-15);
  // Each id maps back to its node: the one for robot2's head.
  EXPECT_EQ(items[20].owner, node(s, "robot2_head").get());
  EXPECT_EQ(items[20].pick_id, 21u);
}

// A scale is uniform when its three factors agree to 1e-5 of the largest (section 10.3: exported rigs carry factors
// such as 0.9999998): the boundary itself, either side of it, and signs ignored.
TEST(UniformScale, FactorsAgreeingToOneHundredThousandthAreUniformAndNoFurther) {
  EXPECT_TRUE(uniform_scale({1, 1, 1}));
  EXPECT_TRUE(uniform_scale({0.9999998, 1, 1.0000001}));
  EXPECT_TRUE(uniform_scale({2, 2, 2 * (1 - 0.9e-5)}));
  EXPECT_FALSE(uniform_scale({2, 2, 2 * (1 - 1.1e-5)}));
  EXPECT_FALSE(uniform_scale({1, 1.00002, 1}));
  EXPECT_FALSE(uniform_scale({1, 1, 1.001}));
  EXPECT_FALSE(uniform_scale({1, 1, 1.05}));
  EXPECT_TRUE(uniform_scale({-3, 3, -3}));
  EXPECT_FALSE(uniform_scale({1, 2, 1}));
}

}  // namespace
}  // namespace kf
