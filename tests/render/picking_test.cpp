// Picking through the real id pass: a click on each shape of the default view gives its RBT node.
#include "harness.h"

namespace kf::test {
namespace {

using PickingTest = VulkanTest;

TEST_F(PickingTest, TheClickedShapeGivesItsRbtNode) {
  auto picked = [&](const std::string& click) {
    run("key p\n" + click + "\n");
    EXPECT_FALSE(editor_->picking_armed());
    return editor_->picked() ? editor_->picked()->name() : std::string("nothing");
  };
  EXPECT_EQ(picked("click left 40 160"), "robot1");  // the torso picks the whole robot
  EXPECT_EQ(picked("click left 30 30"), "robot1_head");
  EXPECT_EQ(picked("click left 127 87"), "robot1_upper_right_arm");
  EXPECT_EQ(picked("click left 205 87"), "robot1_lower_right_arm");
  EXPECT_EQ(picked("click left 470 160"), "robot2");
  EXPECT_EQ(picked("click left 256 480"), "nothing");  // the ground
  EXPECT_EQ(picked("click left 256 40"), "nothing");   // the sky
  // Without 'p' a click picks nothing new.
  run("key p\nclick left 40 160\nclick left 30 30\n");
  EXPECT_EQ(editor_->picked()->name(), "robot1");
}

}  // namespace
}  // namespace kf::test
