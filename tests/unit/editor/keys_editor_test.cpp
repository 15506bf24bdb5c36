// K and D through the editor (docs/manual.md, "Keys of one node at a time"): a key of the picked node at the
// playhead, into the keyframe there or a new one that splits the segment, its removal (and its keyframe's, when it
// was the last key), undo and redo of each, every refusal, and playback of the result against the manual's values.
#include "editor_harness.h"
#include "tagged_frames.h"

namespace kf::test {
namespace {

constexpr const char* kArm = "robot1_lower_right_arm";

class KeysEditorTest : public EditorScriptTest {
 protected:
  // Six tagged keyframes at S = 10 (shown 0 .. 3 at steps 0, 10, 20, 30), read in; the arm picked.
  void open_and_pick() {
    write_animation("animation.json", tagged_frames(6), 10);
    run("key i\n");
    fake_.next_pick = pick_id_of(kArm);
    ASSERT_NE(run("key p\nclick left 300 250\n").find("picked " + std::string(kArm)), std::string::npos);
  }
  std::size_t arm() const { return *frame_index_of(editor_->scene(), std::string(kArm)); }
  std::vector<std::int64_t> steps() const {
    std::vector<std::int64_t> out;
    const SegmentTiming& t = editor_->timing();
    for (int j = 0; j < t.n(); ++j) out.push_back(t.keyframe_step(j));
    return out;
  }
  // Robot1's x (which tells the t shown for every node but the arm) while playing, at each step of `at`.
  std::vector<double> played_tags(const std::vector<int>& at) {
    std::vector<double> out;
    run("key y\n");
    int step = 0;
    for (const int k : at) {
      run("tick " + std::to_string(k - step) + "\npose p.json\n");
      step = k;
      out.push_back(tag_of(read_pose("p.json")));
    }
    run("key y\n");
    return out;
  }
};

// K between keyframes: a new keyframe at the playhead holding the arm's key alone; the segment it splits keeps its
// ease in its first part, the total steps stay, every other keyframe keeps its step, and every other node plays
// as before. Undo takes the whole edit back in one step; redo puts it back.
TEST_F(KeysEditorTest, KeyBetweenKeyframesSplitsTheSegmentAndKeysThePickedNodeOnly) {
  open_and_pick();
  for (int i = 0; i < 6; ++i) run("key .\n");  // from keyframe 1 of 6 (shown 0, step 0)
  EXPECT_EQ(editor_->playhead(), 6);
  const RigTForm arm_at_6 = editor_->scene_frame()[arm()];
  const std::string said = run("key K\n");
  EXPECT_NE(said.find("K: keyed " + std::string(kArm) + " in a new keyframe 3 of 7 at step 6"), std::string::npos)
      << said;
  ASSERT_EQ(editor_->keyframes().size(), 7u);
  const Frame& added = editor_->keyframes().at(2);
  EXPECT_EQ(key_count(added), 1u);
  EXPECT_EQ(added[arm()], arm_at_6);
  EXPECT_EQ(steps(), (std::vector<std::int64_t>{0, 6, 10, 20, 30}));
  EXPECT_EQ(editor_->keyframes().timing_at(1).steps, 6);
  EXPECT_EQ(editor_->keyframes().timing_at(2), (KeyTiming{4, Ease::linear}));
  EXPECT_EQ(editor_->keyframes().current_index(), 2u);
  // Robot1 has no key in the new keyframe: its channel still runs from tag 2 at step 0 to tag 3 at step 10, and on.
  const std::vector<double> tags = played_tags({3, 5, 14, 27});
  const double want[] = {2.3, 2.5, 3.4, 4.7};
  for (std::size_t i = 0; i < tags.size(); ++i) EXPECT_NEAR(tags[i], want[i], 1e-12) << i;

  run("key ctrl+z\n");
  EXPECT_EQ(editor_->keyframes().size(), 6u);
  EXPECT_EQ(steps(), (std::vector<std::int64_t>{0, 10, 20, 30}));
  EXPECT_FALSE(editor_->keyframes().timing_at(1).steps);
  run("key ctrl+shift+z\n");
  EXPECT_EQ(editor_->keyframes().size(), 7u);
  EXPECT_EQ(editor_->keyframes().at(2)[arm()], arm_at_6);
}

// K on a keyframe replaces the picked node's key there and nothing else; with nothing picked it keys every node.
TEST_F(KeysEditorTest, KeyOnAKeyframeReplacesThePickedNodesKeyThere) {
  open_and_pick();
  run("key >\nkey >\n");  // from keyframe 1 of 6 (keyframe -1, not shown) to 3 (shown 1), at step 10
  const Frame old = editor_->keyframes().at(2);
  run("drag left 300 250 330 260 3\n");  // turn the arm
  const RigTForm turned = editor_->scene_frame()[arm()];
  ASSERT_NE(turned, old[arm()]);
  EXPECT_NE(run("key K\n").find("K: keyed " + std::string(kArm) + " in keyframe 3 of 6 (step 10)"), std::string::npos);
  Frame want = old;
  want[arm()] = turned;
  EXPECT_EQ(editor_->keyframes().at(2), want);
  EXPECT_EQ(editor_->keyframes().size(), 6u);
  run("key ctrl+z\n");
  EXPECT_EQ(editor_->keyframes().at(2), old);
}

// D removes the picked node's key from the keyframe at the playhead; its last key takes the keyframe with it, the
// steps of its segment going to the one before, so every other keyframe keeps its step. Undo gives both back.
TEST_F(KeysEditorTest, UnkeyRemovesTheKeyAndAKeyframeLeftEmpty) {
  open_and_pick();
  for (int i = 0; i < 6; ++i) run("key .\n");
  run("key K\n");  // a keyframe at step 6 holding the arm alone, current
  ASSERT_EQ(editor_->keyframes().size(), 7u);
  const std::string said = run("key D\n");
  EXPECT_NE(said.find("its keyframe's last: the keyframe is removed"), std::string::npos) << said;
  EXPECT_EQ(editor_->keyframes().size(), 6u);
  EXPECT_EQ(steps(), (std::vector<std::int64_t>{0, 10, 20, 30}));
  run("key ctrl+z\n");
  EXPECT_EQ(editor_->keyframes().size(), 7u);
  EXPECT_EQ(key_count(editor_->keyframes().at(2)), 1u);
  EXPECT_EQ(steps(), (std::vector<std::int64_t>{0, 6, 10, 20, 30}));
}

// On a keyframe that keeps other keys, only the picked node's goes: its slot says "no key", the rest stays.
TEST_F(KeysEditorTest, UnkeyOnAFullKeyframeRemovesOneKey) {
  open_and_pick();
  run("key >\nkey >\n");  // keyframe 3 of 6, step 10
  const Frame old = editor_->keyframes().at(2);
  run("key D\n");
  EXPECT_FALSE(is_key(editor_->keyframes().at(2)[arm()]));
  EXPECT_EQ(key_count(editor_->keyframes().at(2)), old.size() - 1);
  EXPECT_EQ(editor_->keyframes().size(), 6u);
  run("key ctrl+z\n");
  EXPECT_EQ(editor_->keyframes().at(2), old);
}

// Every refusal is one line and changes nothing (no undo step either).
TEST_F(KeysEditorTest, EveryRefusalIsOneLineAndChangesNothing) {
  write_animation("animation.json", tagged_frames(3), 10);
  run("key i\n");
  EXPECT_EQ(run("key K\n"), "K: keying a node needs at least 4 keyframes (there are 3)\n");
  EXPECT_EQ(run("key D\n"), "D: unkeying a node needs at least 4 keyframes (there are 3)\n");
  write_animation("animation.json", tagged_frames(6), 10);
  run("key i\n");
  const std::size_t depth = editor_->undo_depth();
  EXPECT_EQ(run("key D\n"), "D: nothing picked: pick the node whose key to remove (nothing changes)\n");
  fake_.next_pick = pick_id_of(kArm);
  run("key p\nclick left 300 250\nkey .\nkey .\n");
  const std::size_t picked_depth = editor_->undo_depth();
  EXPECT_EQ(run("key D\n"), "D: no keyframe at step 2 (nothing changes)\n");
  run("key K\n");         // the arm keyed alone at step 2
  run("key >\n");         // keyframe 4 of 7 (step 10)
  run("key D\nkey <\n");  // its arm key goes; back at step 2's keyframe
  EXPECT_EQ(run("key >\nkey D\n"),
            "now at keyframe 4 of 7\nD: " + std::string(kArm) + " has no key in keyframe 4 (nothing changes)\n");
  EXPECT_EQ(editor_->undo_depth(), picked_depth + 5);  // K, >, D, <, > each one step; the refusals none
  EXPECT_EQ(depth, picked_depth);                      // picking and stepping the playhead are no edits
  run("key y\n");
  EXPECT_EQ(run("key K\n"), "key K: refused while playback is running (press y to stop)\n");
  EXPECT_EQ(run("key D\n"), "key D: refused while playback is running (press y to stop)\n");
}

// A list with gaps written and read back keeps every key where it was; space on a keyframe puts each node's value
// there (the arm, unkeyed, between its neighbours) into the scene.
TEST_F(KeysEditorTest, AListWithGapsSavesReadsAndCopiesValues) {
  open_and_pick();
  for (int i = 0; i < 5; ++i) run("key .\n");
  run("key K\nkey w\n");
  const Animation back = read_animation_file((out_dir_ / "animation.json").string(), make_robot_scene().node_names());
  ASSERT_EQ(back.keyframes.size(), 7u);
  EXPECT_EQ(key_count(back.keyframes[2]), 1u);
  EXPECT_TRUE(is_key(back.keyframes[2][arm()]));
  // Keyframe 3 of 7 holds only the arm: space shows robot1 where its channel is at step 5, halfway from tag 2 to 3.
  run("key space\n");
  EXPECT_NEAR(tag_of(editor_->scene_frame()), 2.5, 1e-12);
}

}  // namespace
}  // namespace kf::test
