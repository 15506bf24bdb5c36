#pragma once
// Keyframes one can tell apart, for the editor's tests: the rest pose with robot1 moved to x = tag and turned
// 20 * tag degrees about y, so a pose read back from a `pose` file says which keyframe (or which t) it shows.
#include <gtest/gtest.h>

#include <vector>

#include "engine/anim/scene_frame.h"
#include "engine/runtime/frame.h"
#include "engine/scene/robot_scene.h"
#include "test_util.h"

namespace kf::test {

inline constexpr std::size_t kRobot1 = 2;

inline Frame tagged(double tag) {
  Frame f = frame_from_scene(make_robot_scene().rbt_nodes);
  f[kRobot1] = RigTForm(Vec3(tag, 1, 0), quat_from_axis_angle(Vec3(0, 1, 0), 20.0 * tag));
  return f;
}
inline double tag_of(const Frame& f) { return f[kRobot1].t.x; }

inline std::vector<Frame> tagged_frames(int count) {
  std::vector<Frame> out;
  for (int i = 0; i < count; ++i) out.push_back(tagged(i + 1));
  return out;
}

inline void expect_same_frame(const Frame& a, const Frame& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t, b[i].t) << "rbt " << i;
    EXPECT_EQ(a[i].r, b[i].r) << "rbt " << i;
  }
}

using EditorScriptTest = EditorRulesTest;

}  // namespace kf::test
