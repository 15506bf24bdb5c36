// Seeing motion (docs/manual.md, "Seeing motion"): playback modes and ranges, stepping, onion skins and motion
// trails, through the editor's keys and the pose files a script writes, over the fake renderer.
#include <gtest/gtest.h>

#include "editor/display_names.h"
#include "editor_harness.h"
#include "engine/anim/motion.h"
#include "engine/anim/scene_frame.h"
#include "engine/runtime/playback_range.h"
#include "tagged_frames.h"

namespace kf::test {
namespace {

// ---- the mapping from playback steps to timeline steps ----

TEST(RangePlayback, LoopAndPingPongRepeatWhatOnceShows) {
  const SegmentTiming timing(7, {}, 10);  // keyframes 0 .. 4, 10 steps each
  const KeyRange range{1, 3};             // steps 10 .. 30: T = 20
  const RangePlayback once(timing, range, PlaybackMode::once);
  const RangePlayback loop(timing, range, PlaybackMode::loop);
  const RangePlayback ping(timing, range, PlaybackMode::ping_pong);
  EXPECT_EQ(once.begin(), 10);
  EXPECT_EQ(once.total(), 20);
  for (std::int64_t k = 0; k <= 20; ++k) EXPECT_EQ(once.timeline_step(k), 10 + k);
  EXPECT_EQ(once.timeline_step(25), 30);  // once holds its end
  EXPECT_TRUE(once.ends_at(20));
  EXPECT_FALSE(loop.ends_at(1000));
  for (std::int64_t k = 0; k < 100; ++k) {
    EXPECT_EQ(loop.timeline_step(20 + k), loop.timeline_step(k)) << k;  // step T + k shows step k
    if (k < 20) {
      EXPECT_EQ(loop.timeline_step(k), once.timeline_step(k)) << k;  // the first pass is once's
    }
    EXPECT_EQ(ping.timeline_step(40 + k), ping.timeline_step(k)) << k;  // period 2T
  }
  for (std::int64_t k = 0; k <= 20; ++k) {
    EXPECT_EQ(ping.timeline_step(20 + k), ping.timeline_step(20 - k)) << k;  // step T + k shows step T - k
    EXPECT_EQ(ping.timeline_step(k), once.timeline_step(k)) << k;
  }
  EXPECT_FALSE(ping.backward(20));
  EXPECT_TRUE(ping.backward(21));
  EXPECT_FALSE(ping.backward(40));
}

TEST(RangePlayback, APlaybackStepOfAShownStepShowsItGoingTheSameWay) {
  const SegmentTiming timing(7, {}, 10);
  for (const PlaybackMode mode : kPlaybackModes) {
    const RangePlayback p(timing, {1, 4}, mode);
    for (std::int64_t k = 0; k < 2 * p.total(); ++k) {
      const std::int64_t step = p.timeline_step(k);
      const std::int64_t back = p.playback_step_of(step, p.backward(k));
      EXPECT_EQ(p.timeline_step(back), step) << playback_mode_name(mode) << " " << k;
      if (step != p.begin() && step != p.end()) {
        EXPECT_EQ(p.backward(back), p.backward(k)) << k;
      }
    }
  }
}

TEST(RangePlayback, AChosenRangeThatNoLongerFitsFallsBackToTheWholeAnimation) {
  EXPECT_EQ(effective_range(std::nullopt, 5), (KeyRange{0, 4}));
  EXPECT_EQ(effective_range(KeyRange{1, 3}, 5), (KeyRange{1, 3}));
  EXPECT_EQ(effective_range(KeyRange{1, 6}, 5), (KeyRange{1, 4}));  // the end clamped to n - 1
  EXPECT_EQ(effective_range(KeyRange{4, 6}, 5), (KeyRange{0, 4}));  // nothing left between: the whole
  EXPECT_EQ(playback_mode_from_name("ping_pong"), PlaybackMode::ping_pong);
  EXPECT_EQ(playback_mode_from_name("pingpong"), std::nullopt);
  EXPECT_EQ(next_playback_mode(PlaybackMode::ping_pong), PlaybackMode::once);
}

// ---- the editor: modes through pose files ----

// Six keyframes (-1 .. 4) tagged 1 .. 6 at S = 10: keyframe j shows robot1 at x = j + 2, so with linear
// interpolation a pose's x - 2 is the t it shows. Shown keyframes 0 .. 3: C_{n-1} = 30.
class PlaybackModeTest : public EditorRulesTest {
 protected:
  void SetUp() override {
    EditorRulesTest::SetUp();
    write_animation("animation.json", tagged_frames(6), 10);
  }
  // The poses of `steps` steps of playback, read back from pose files (step 0 first).
  std::vector<double> played(const std::string& keys_before, int steps) {
    make_editor();
    run("key i\n" + keys_before + "key y\npose p.json\n");
    std::vector<double> t{tag_of(read_pose("p.json")) - 2};
    for (int k = 1; k <= steps; ++k) {
      run("tick 1\npose p.json\n");
      t.push_back(tag_of(read_pose("p.json")) - 2);
    }
    return t;
  }
};

TEST_F(PlaybackModeTest, LoopShowsAtStepTPlusKWhatOnceShowsAtStepK) {
  const std::vector<double> once = played("", 30);
  EXPECT_FALSE(editor_->playing());
  EXPECT_DOUBLE_EQ(once[30], 3.0);
  const std::vector<double> loop = played("key l\n", 95);
  for (int k = 0; k <= 95; ++k)
    EXPECT_EQ(loop[static_cast<std::size_t>(k)], once[static_cast<std::size_t>(k % 30)]) << k;
  EXPECT_TRUE(editor_->playing());  // a loop runs until 'y'
  EXPECT_NE(run("key y\n").find("playback stopped"), std::string::npos);
  EXPECT_EQ(editor_->keyframes().current_index(), 1u + 95 % 30 / 10);  // the segment's first keyframe
}

TEST_F(PlaybackModeTest, PingPongShowsAtStepTPlusKWhatOnceShowsAtStepTMinusK) {
  const std::vector<double> once = played("", 30);
  const std::vector<double> ping = played("key l\nkey l\n", 125);
  for (int k = 0; k <= 125; ++k) {
    const int p = k % 60;
    EXPECT_EQ(ping[static_cast<std::size_t>(k)], once[static_cast<std::size_t>(p <= 30 ? p : 60 - p)]) << k;
  }
  EXPECT_TRUE(editor_->playing());
}

TEST_F(PlaybackModeTest, ARangePlaysOnlyItsKeyframesAndEndsOnItsLast) {
  // '[' on keyframe 1 (the third in the list), ']' on keyframe 2: T = 10 steps from step 10.
  const std::vector<double> t = played("key >\nkey >\nkey [\nkey >\nkey ]\n", 10);
  for (int k = 0; k <= 10; ++k) EXPECT_DOUBLE_EQ(t[static_cast<std::size_t>(k)], 1.0 + k / 10.0) << k;
  EXPECT_FALSE(editor_->playing());
  EXPECT_EQ(editor_->keyframes().current_index(), 3u);  // keyframe 2, the range's end
  // The loops repeat the range, and nothing outside it.
  const std::vector<double> loop = played("key >\nkey >\nkey [\nkey >\nkey ]\nkey l\n", 35);
  for (int k = 0; k <= 35; ++k) EXPECT_DOUBLE_EQ(loop[static_cast<std::size_t>(k)], 1.0 + (k % 10) / 10.0) << k;
}

TEST_F(PlaybackModeTest, ChangingTheModeWhilePlayingGoesOnFromThePoseOnScreen) {
  played("key l\nkey l\n", 40);  // ping-pong, going back: step 40 shows step 20
  EXPECT_NEAR(tag_of(editor_->scene_frame()) - 2, 2.0, 1e-12);
  EXPECT_NE(run("key l\n").find("playback mode: once"), std::string::npos);  // allowed while playing
  EXPECT_TRUE(editor_->playing());
  EXPECT_EQ(editor_->playback_step(), 20);
  run("tick 1\n");  // once goes forward from there
  EXPECT_EQ(editor_->playback_step(), 21);
}

TEST_F(PlaybackModeTest, TheModeAndTheRangeAreUndoableAndSavedInJson) {
  make_editor();
  run("key i\nkey >\nkey [\nkey >\nkey >\nkey ]\nkey l\nkey l\n");
  EXPECT_EQ(editor_->playback_mode(), PlaybackMode::ping_pong);
  EXPECT_EQ(editor_->shown_range(), (KeyRange{0, 2}));
  run("key w\n");
  const Animation saved = read_animation_file((out_dir_ / "animation.json").string(), make_robot_scene().node_names());
  EXPECT_EQ(saved.playback_mode, PlaybackMode::ping_pong);
  ASSERT_TRUE(saved.range);
  EXPECT_EQ(*saved.range, (KeyRange{0, 2}));
  run("key ctrl+z\nkey ctrl+z\n");
  EXPECT_EQ(editor_->playback_mode(), PlaybackMode::once);
  run("key ctrl+z\n");
  EXPECT_EQ(editor_->shown_range(), (KeyRange{0, 3}));  // ']' undone: the end back at n - 1
  make_editor();                                        // a fresh editor reads them back
  run("key i\n");
  EXPECT_EQ(editor_->playback_mode(), PlaybackMode::ping_pong);
  EXPECT_EQ(editor_->shown_range(), (KeyRange{0, 2}));
}

TEST_F(PlaybackModeTest, TheClassicFormatSaysItKeepsNoModeOrRange) {
  make_editor("animation.txt");
  write_animation("animation.txt", tagged_frames(6));
  const std::string out = run("key i\nkey l\nkey w\n");
  EXPECT_NE(out.find("the classic format keeps no playback mode or range"), std::string::npos) << out;
}

TEST_F(PlaybackModeTest, RangeKeysRefuseWhatCannotBeARangeAndChangeNothing) {
  make_editor();
  run("key i\n");  // at keyframe -1, which is not shown
  const std::size_t depth = editor_->undo_depth();
  const auto refused = [&](const std::string& keys, const std::string& words) {
    const std::string out = run(keys);
    const std::string last = out.substr(out.rfind('\n', out.size() - 2) + 1);
    EXPECT_NE(last.find(words), std::string::npos) << out;
  };
  refused("key [\n", "is not shown");
  refused("key >\nkey ]\n", "must come before its end");                // keyframe 0 is the range's start
  refused("key >\nkey >\nkey >\nkey [\n", "must come before its end");  // keyframe 3 is its end
  EXPECT_EQ(editor_->shown_range(), (KeyRange{0, 3}));
  EXPECT_FALSE(editor_->unsaved_changes());
  EXPECT_EQ(editor_->undo_depth(), depth + 4);  // only the four '>'
  write_animation("three.json", tagged_frames(3));
  make_editor("three.json");
  run("key i\nkey >\n");
  refused("key [\n", "needs at least 4 keyframes");
  refused("key l\n", "playback mode: loop");  // the mode needs no keyframes
}

// ---- stepping ----

TEST_F(PlaybackModeTest, StepsMoveThePlayheadAndShowThatStepsPose) {
  make_editor();
  run("key i\nkey >\n");  // keyframe 0: step 0
  const std::uint64_t revision = editor_->keyframes().revision();
  const Frame at_start = editor_->scene_frame();
  EXPECT_NE(run("key ,\n").find(",: already at the start of the range"), std::string::npos);
  expect_same_frame(editor_->scene_frame(), at_start);
  run("key .\npose p.json\n");
  EXPECT_EQ(editor_->playhead(), 1);
  EXPECT_NEAR(tag_of(read_pose("p.json")) - 2, 0.1, 1e-12);
  run("key .\nkey .\nkey ,\npose p.json\n");
  EXPECT_NEAR(tag_of(read_pose("p.json")) - 2, 0.2, 1e-12);
  EXPECT_EQ(editor_->keyframes().revision(), revision);  // no keyframe changed
  EXPECT_EQ(editor_->keyframes().current_index(), 1u);
  // From the last keyframe: '.' is at the end; ',' goes back into the last segment.
  run("key >\nkey >\nkey >\n");
  EXPECT_EQ(editor_->playhead(), 30);  // a new current keyframe: the playhead starts there
  const Frame at_end = editor_->scene_frame();
  EXPECT_NE(run("key .\n").find(".: already at the end of the range"), std::string::npos);
  expect_same_frame(editor_->scene_frame(), at_end);
  run("key ,\npose p.json\n");
  EXPECT_NEAR(tag_of(read_pose("p.json")) - 2, 2.9, 1e-12);
}

TEST_F(PlaybackModeTest, StepsStayInTheRangeAndNeedFourKeyframes) {
  make_editor();
  run("key i\nkey >\nkey >\nkey [\nkey >\nkey ]\nkey <\n");  // range keyframes 1 .. 2 (steps 10 .. 20)
  EXPECT_EQ(editor_->playhead(), 10);
  for (int i = 0; i < 10; ++i) run("key .\n");
  EXPECT_EQ(editor_->playhead(), 20);
  EXPECT_NE(run("key .\n").find("already at the end"), std::string::npos);
  write_animation("three.json", tagged_frames(3));
  make_editor("three.json");
  EXPECT_NE(run("key i\nkey .\n").find("stepping needs at least 4 keyframes"), std::string::npos);
}

// ---- onion skins and trails ----

std::size_t robot_parts() {
  std::size_t n = 0;
  const Scene scene = make_robot_scene();
  for (const DrawItem& item : collect_draw_list(scene.root))
    n += item.owner != scene.ground.get() ? std::size_t{1} : std::size_t{0};
  return n;
}

TEST_F(PlaybackModeTest, OnionSkinsAreTheNeighbouringKeyframesOrThePlayedSegmentsTwo) {
  make_editor();
  run("key i\nkey >\nkey >\n");
  EXPECT_EQ(editor_->frame_desc().ghosts, nullptr);
  EXPECT_NE(run("key o\n").find("onion skins: on"), std::string::npos);
  FrameDesc desc = editor_->frame_desc();
  ASSERT_NE(desc.ghosts, nullptr);
  ASSERT_EQ(desc.ghosts->size(), 2 * robot_parts());  // the keyframes before and after, robot parts only
  const auto& ghosts = *desc.ghosts;
  // The first ghost is keyframe 0 (x = 2), the second keyframe 2 (x = 4): robot1's torso is each one's first item.
  EXPECT_EQ(ghosts.front().colour, kOnionPreviousTint);
  EXPECT_EQ(ghosts.back().colour, kOnionNextTint);
  EXPECT_DOUBLE_EQ(ghosts[0].model[3].x, 2.0);
  EXPECT_DOUBLE_EQ(ghosts[robot_parts()].model[3].x, 4.0);
  for (const DrawItem& g : ghosts) EXPECT_EQ(g.pick_id, 0u);
  run("key <\nkey <\n");  // keyframe -1: nothing before it
  EXPECT_EQ(editor_->frame_desc().ghosts->size(), robot_parts());
  run("key y\ntick 15\n");  // playing segment 1 (keyframes 1 and 2: x = 3 and 4)
  desc = editor_->frame_desc();
  ASSERT_EQ(desc.ghosts->size(), 2 * robot_parts());
  EXPECT_DOUBLE_EQ((*desc.ghosts)[0].model[3].x, 3.0);
  EXPECT_DOUBLE_EQ((*desc.ghosts)[robot_parts()].model[3].x, 4.0);
  EXPECT_NE(run("key o\n").find("onion skins: off"), std::string::npos);  // allowed while playing
  EXPECT_EQ(editor_->frame_desc().ghosts, nullptr);
}

TEST_F(PlaybackModeTest, ATrailFollowsTheTorsosOrThePickedPartAndIsKeptUntilAnEdit) {
  make_editor();
  run("key i\n");
  EXPECT_NE(run("key t\n").find("motion trail: on, both robots' torsos"), std::string::npos);
  FrameDesc desc = editor_->frame_desc();
  ASSERT_EQ(desc.lines.size(), 2u);
  ASSERT_EQ(desc.lines[0].points->size(), 31u);  // every step 0 .. 30
  for (std::size_t k = 0; k <= 30; ++k) {
    EXPECT_NEAR((*desc.lines[0].points)[k].x, 2.0 + static_cast<double>(k) / 10.0, 1e-6) << k;  // robot1's x
  }
  ASSERT_NE(desc.markers, nullptr);
  EXPECT_EQ(desc.markers->size(), 2u * 4u);  // a dot at each shown keyframe, for each trail
  for (int i = 0; i < 5; ++i) editor_->frame_desc();
  EXPECT_EQ(editor_->trail_computations(), 1);  // not recomputed per frame
  run("key >\nkey >\nkey u\n");                 // an edit: the next frame recomputes it
  editor_->frame_desc();
  EXPECT_EQ(editor_->trail_computations(), 2);
  fake_.next_pick = pick_id_of("robot1_lower_left_arm");
  run("key p\nclick left 10 10\n");
  desc = editor_->frame_desc();
  ASSERT_EQ(desc.lines.size(), 1u);  // the picked part's alone
  EXPECT_EQ(editor_->trails().at(0).node, *frame_index_of(make_robot_scene(), "robot1_lower_left_arm"));
  EXPECT_NE(run("key t\n").find("motion trail: off"), std::string::npos);
  EXPECT_TRUE(editor_->frame_desc().lines.empty());
}

TEST_F(PlaybackModeTest, ATrailNeedsFourKeyframes) {
  write_animation("three.json", tagged_frames(3));
  make_editor("three.json");
  EXPECT_NE(run("key i\nkey t\n").find("t: a motion trail needs at least 4 keyframes (there are 3)"),
            std::string::npos);
  EXPECT_FALSE(editor_->motion_trail());
}

TEST(MotionTrail, PointsAreTheWorldOriginsOfTheNodeAtEveryStep) {
  const Scene scene = make_robot_scene();
  std::vector<Frame> frames = tagged_frames(5);
  const AnimationSnapshot snapshot(frames);
  const SegmentTiming timing(5, {}, 4);
  const std::size_t hand = *frame_index_of(scene, "robot1_lower_right_arm");
  const auto trails = motion_trails(snapshot, timing, {0, 2}, {hand}, scene);
  ASSERT_EQ(trails.size(), 1u);
  ASSERT_EQ(trails[0].points.size(), 9u);
  ASSERT_EQ(trails[0].keys.size(), 3u);
  Scene posed = make_robot_scene();
  for (std::size_t k = 0; k < 9; ++k) {
    frame_to_scene(snapshot.frame_at(timing.t_at(static_cast<std::int64_t>(k))), posed.rbt_nodes);
    const Vec3 expected = path_accumulated_rbt(posed.root, posed.rbt_nodes[hand].get())->t;
    EXPECT_NEAR(trails[0].points[k].x, expected.x, 1e-6);
    EXPECT_NEAR(trails[0].points[k].y, expected.y, 1e-6);
    EXPECT_NEAR(trails[0].points[k].z, expected.z, 1e-6);
  }
}

}  // namespace
}  // namespace kf::test
