// Mouse manipulation through `click` / `drag` script lines, with the poses checked (docs/manual.md, "Mouse").
// The renderer is a fake: a 'p' click picks what the test says it lands on.
#include <cmath>

#include "editor_harness.h"
#include "engine/math/arcball.h"
#include "test_util.h"

namespace kf::test {
namespace {

constexpr std::size_t kSky = 0, kRobot1 = 2, kRobot1Head = 11;
// robot1's torso centre (-2, 1, 0) seen from the default sky camera, in window pixels (origin top left).
constexpr int kTorsoX = 34, kTorsoY = 172;
// World units per pixel at the depth of robot1 (4 in front of the sky camera), 512 x 512.
const double kScaleAtRobot1 = screen_to_eye_scale(-4.0, 60.0, 512);

double angle_degrees(const Quat& q) {
  return glm::degrees(2 * std::atan2(std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z), std::abs(q.w)));
}

class ManipulationTest : public EditorRulesTest {
 protected:
  void SetUp() override {
    EditorRulesTest::SetUp();
    fake_.next_pick = pick_id_of("robot1");  // where kTorsoX, kTorsoY lands in the real id pass
  }
};

TEST_F(ManipulationTest, APickedRobotDraggedRightTurnsAboutPlusYAndKeepsItsOrigin) {
  run("key p\nclick left " + std::to_string(kTorsoX) + " " + std::to_string(kTorsoY) + "\n");
  ASSERT_NE(editor_->picked(), nullptr);
  ASSERT_EQ(editor_->picked()->name(), "robot1");
  run("drag left 34 172 74 172\npose p.json\n");
  const RigTForm r = read_pose("p.json")[kRobot1];
  EXPECT_LT(max_abs(r.t, Vec3(-2, 1, 0)), 1e-12);
  EXPECT_GT(angle_degrees(r.r), 5.0);
  const Vec3 axis = glm::normalize(Vec3(r.r.x, r.r.y, r.r.z)) * (r.r.w < 0 ? -1.0 : 1.0);
  EXPECT_NEAR(axis.y, 1.0, 1e-4);  // the torso's centre is a fraction of a pixel off the drag's row
  // The head turned with it: it is still 0.75 above the torso, now rotated about y (a pure y turn keeps it above).
  EXPECT_EQ(read_pose("p.json")[kRobot1Head], make_robot_scene().rbt_nodes[kRobot1Head]->rbt());
}

TEST_F(ManipulationTest, ARightDragMovesAlongTheEyesXByTheArcballScale) {
  run("key p\nclick left 34 172\ndrag right 34 172 74 162\npose p.json\n");
  const RigTForm r = read_pose("p.json")[kRobot1];
  EXPECT_NEAR(r.t.x, -2 + 40 * kScaleAtRobot1, 1e-9);
  EXPECT_NEAR(r.t.y, 1 + 10 * kScaleAtRobot1, 1e-9);  // moving up is +y
  EXPECT_NEAR(r.t.z, 0.0, 1e-12);
  EXPECT_LT(quat_distance_up_to_sign(r.r, Quat(1, 0, 0, 0)), 1e-15);
}

TEST_F(ManipulationTest, AMiddleDragMovesAlongTheEyesZUpIsAway) {
  run("key p\nclick left 34 172\ndrag middle 34 172 34 132\npose a.json\n");
  EXPECT_NEAR(read_pose("a.json")[kRobot1].t.z, -40 * kScaleAtRobot1, 1e-9);
  // Shift+left and left+right do the same as middle.
  make_editor();
  run("key p\nclick left 34 172\ndrag shift+left 34 172 34 132\npose b.json\n");
  EXPECT_NEAR(read_pose("b.json")[kRobot1].t.z, -40 * kScaleAtRobot1, 1e-9);
}

// Buttons join a drag that is held (editor/gesture.h, the shape drag): left, then right pressed while left is
// held, moves in z as middle does (up is away, by the arcball scale held since the second press); releasing one
// button does not end the drag, releasing both does; the whole drag is one undo step.
TEST_F(ManipulationTest, ARightButtonJoiningALeftDragMovesInZAndTheDragIsOneUndoStep) {
  run("key p\nclick left 34 172\n");
  ASSERT_NE(editor_->picked(), nullptr);
  editor_->mouse_move(34, 172);
  editor_->mouse_down(MouseButton::left, 34, 172, false);
  editor_->mouse_down(MouseButton::right, 34, 172, false);
  for (int y = 168; y >= 132; y -= 4) editor_->mouse_move(34, y);
  editor_->mouse_up(MouseButton::right, 34, 132);  // left still held: the drag goes on, turning now
  run("pose z.json\n");
  // World units per pixel 4 in front of the eye, worked out here: 2 * 4 * tan(60 degrees / 2) over 512 pixels.
  const double scale = 2.0 * 4.0 * std::tan(M_PI / 6.0) / 512.0;
  EXPECT_NEAR(read_pose("z.json")[kRobot1].t.z, -40 * scale, 1e-9);
  EXPECT_LT(quat_distance_up_to_sign(read_pose("z.json")[kRobot1].r, Quat(1, 0, 0, 0)), 1e-15);
  editor_->mouse_move(74, 132);
  editor_->mouse_up(MouseButton::left, 74, 132);
  run("pose turned.json\n");
  EXPECT_GT(angle_degrees(read_pose("turned.json")[kRobot1].r), 5.0);
  run("key ctrl+z\npose undone.json\n");  // one step: both the move and the turn go
  EXPECT_EQ(read_pose("undone.json")[kRobot1], make_robot_scene().rbt_nodes[kRobot1]->rbt());
}

TEST_F(ManipulationTest, AWorldSkyDragOrbitsTheWorldOrigin) {
  run("drag left 300 250 360 220\npose p.json\n");
  const RigTForm sky = read_pose("p.json")[kSky];
  const RigTForm rest = make_robot_scene().sky->rbt();
  EXPECT_GT(angle_degrees(sky.r), 5.0);
  // The origin stays put in the eye's view, and the camera keeps its distance from it.
  EXPECT_LT(max_abs(inv(sky).apply_to_point(Vec3(0)), inv(rest).apply_to_point(Vec3(0))), 1e-12);
  EXPECT_NEAR(glm::length(sky.t), glm::length(rest.t), 1e-12);
  // Nothing else moved.
  const Frame f = read_pose("p.json");
  for (std::size_t i = 1; i < f.size(); ++i) EXPECT_EQ(f[i], make_robot_scene().rbt_nodes[i]->rbt());
}

TEST_F(ManipulationTest, WorldSkyInvertsTheMotion) {
  // Dragging right in world-sky mode turns the camera about -y (the world appears to turn about +y).
  run("drag left 256 284 296 284\npose p.json\n");
  const Quat q = read_pose("p.json")[kSky].r;
  EXPECT_LT(q.y * (q.w < 0 ? -1 : 1), 0.0);
}

TEST_F(ManipulationTest, SkySkyTurnsTheCameraInPlace) {
  const std::string out = run("key m\ndrag left 200 200 260 180\npose p.json\n");
  EXPECT_NE(out.find("sky-sky"), std::string::npos);
  const RigTForm sky = read_pose("p.json")[kSky];
  EXPECT_LT(max_abs(sky.t, Vec3(0, 0.25, 4)), 1e-12);
  EXPECT_NEAR(angle_degrees(sky.r), std::hypot(60.0, 20.0), 5.0);  // about a degree a pixel
  // Ego motion inverts only the rotation: moving right turns the eye about -y.
  EXPECT_LT(sky.r.y * (sky.r.w < 0 ? -1 : 1), 0.0);
}

TEST_F(ManipulationTest, FromARobotsEyeEgoMotionMovesThatRobot) {
  run("key v\ndrag right 256 256 306 256\npose p.json\n");
  const Frame f = read_pose("p.json");
  EXPECT_NEAR(f[kRobot1].t.x, -2 + 50 * 0.02, 1e-12);  // no arcball: 0.02 per pixel, translation not inverted
  EXPECT_EQ(f[kSky], make_robot_scene().sky->rbt());
  EXPECT_FALSE(editor_->frame_desc().arcball.has_value());  // ego motion draws no arcball
}

}  // namespace
}  // namespace kf::test
