// keyframer-diff's key lines (docs/tools.md): a key that one file has and the other has not is named, one line
// each, by node and step, in the table and the JSON; files keyed alike name none.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "editor_harness.h"
#include "tagged_frames.h"
#include "tools/diff/anim_diff.h"

namespace kf::test {
namespace {

Animation tagged_animation() {
  Animation a;
  a.keyframes = keyframes_of(tagged_frames(6));
  a.steps_per_segment = 10;
  a.rest = frame_from_scene(make_robot_scene().rbt_nodes);
  return a;
}

TEST(AnimDiff, KeysOneFileHasAndTheOtherLacksAreNamedOneLineEach) {
  const std::vector<std::string> names = make_robot_scene().node_names();
  const Animation a = tagged_animation();
  Animation b = a;
  b.keyframes[2].set(kRobot1, kNoKey);  // shown keyframe 1, step 10: robot1's key only in A
  b.keyframes[3].set(0, kNoKey);        // shown keyframe 2, step 20: the sky's only in A
  DiffOptions o;
  const AnimationDiff d = diff_animations(a, b, names, o);
  ASSERT_EQ(d.keys_only.size(), 2u);
  EXPECT_EQ(d.keys_only[0].node, "sky");
  EXPECT_EQ(d.keys_only[0].step, 20);
  EXPECT_EQ(d.keys_only[1].node, names[kRobot1]);
  EXPECT_EQ(d.keys_only[1].step, 10);
  EXPECT_EQ(d.keys_only[1].file, 'A');
  const std::string table = diff_table(d, o);
  EXPECT_NE(table.find("key " + names[kRobot1] + " at step 10: only in A\n"), std::string::npos) << table;
  EXPECT_NE(table.find("key sky at step 20: only in A\n"), std::string::npos) << table;
  const nlohmann::json j = nlohmann::json::parse(diff_json(d, o));
  ASSERT_EQ(j["keys_only"].size(), 2u);
  EXPECT_EQ(j["keys_only"][1]["only_in"], "A");
  // The other way round, B's.
  const AnimationDiff back = diff_animations(b, a, names, o);
  ASSERT_EQ(back.keys_only.size(), 2u);
  EXPECT_EQ(back.keys_only[1].file, 'B');
  // Keyed alike: none.
  EXPECT_TRUE(diff_animations(a, a, names, o).keys_only.empty());
  EXPECT_EQ(diff_table(diff_animations(a, a, names, o), o).find("key "), std::string::npos);
}

}  // namespace
}  // namespace kf::test
