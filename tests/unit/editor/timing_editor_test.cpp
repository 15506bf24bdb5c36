// Keyframes at their own times and eases through the editor (docs/manual.md, "Timing and easing"): playback
// read back from `pose` files, the keys that retime, dragging a keyframe in time, and the files.
#include "editor_harness.h"
#include "tagged_frames.h"

namespace kf::test {
namespace {

// ---- keyframes at their own times, eases ----

// Keyframes -1 .. 5 tagged 1 .. 7: keyframe j has robot1 at x = j + 2, so with linear interpolation a pose's x - 2
// is the t it shows. Segment 0 takes 30 steps, segment 1 the file's S = 100 easing in, segment 2 holds for 10,
// segment 3 takes 50 easing out: C = 0, 30, 130, 140, 190.
std::vector<KeyTiming> retimed() {
  std::vector<KeyTiming> timing(7);
  timing[1] = {30, Ease::linear};
  timing[2] = {std::nullopt, Ease::in};
  timing[3] = {10, Ease::hold};
  timing[4] = {50, Ease::out};
  return timing;
}

TEST_F(EditorScriptTest, PlaybackOfARetimedEasedFileFollowsTheFormula) {
  write_animation("animation.json", tagged_frames(7), 100, Interpolation::linear, retimed());
  run("key i\nkey y\n");
  const std::pair<int, double> expected[] = {
      {15, 0.5}, {15, 1.0}, {50, 1.25},           {49, 1 + 0.99 * 0.99},       {1, 2.0},
      {5, 2.0},  {5, 3.0},  {25, 3 + (1 - 0.25)}, {24, 3 + (1 - 0.02 * 0.02)}, {1, 4.0}};
  int step = 0;
  for (const auto& [ticks, t] : expected) {
    step += ticks;
    run("tick " + std::to_string(ticks) + "\npose p.json\n");
    EXPECT_NEAR(tag_of(read_pose("p.json")) - 2, t, 1e-12) << "step " << step;
  }
  EXPECT_FALSE(editor_->playing());                     // step 190 = C_{n-1}: the end
  EXPECT_EQ(editor_->keyframes().current_index(), 5u);  // keyframe n - 1
}

// A file with a Bezier ease, read and played: at chosen steps of the curved segment the pose shows t = 1 + e(a),
// e worked out here by bisection on the curve's x written from its control points (not the program's solver);
// 'e' on the curved segment turns it into linear, and undo gives the curve back.
TEST_F(EditorScriptTest, PlaybackOfABezierEaseFollowsTheCurve) {
  std::vector<KeyTiming> timing(6);
  const BezierEase c{0.25, 1.5, 0.6, -0.4};  // overshoots above 1 and below 0
  timing[2] = {std::nullopt, Ease::bezier, c};
  write_animation("animation.json", tagged_frames(6), 40, Interpolation::linear, timing);
  const auto e = [&](double a) {
    const auto x = [&](double t) { return 3 * (1 - t) * (1 - t) * t * c.x1 + 3 * (1 - t) * t * t * c.x2 + t * t * t; };
    double lo = 0, hi = 1;
    for (int i = 0; i < 200; ++i) (x(0.5 * (lo + hi)) < a ? lo : hi) = 0.5 * (lo + hi);
    const double t = 0.5 * (lo + hi);
    return 3 * (1 - t) * (1 - t) * t * c.y1 + 3 * (1 - t) * t * t * c.y2 + t * t * t;
  };
  run("key i\nkey y\ntick 40\n");  // segment 1 starts at step 40
  int step = 40;
  for (const int ticks : {3, 7, 10, 9, 11}) {
    step += ticks;
    run("tick " + std::to_string(ticks) + "\npose p.json\n");
    const double want = step < 80 ? 1 + e((step - 40) / 40.0) : 2 + (step - 80) / 40.0;
    EXPECT_NEAR(tag_of(read_pose("p.json")) - 2, want, 1e-9) << "step " << step;
  }
  const std::string said = run("key y\nkey <\nkey <\nkey <\nkey <\nkey >\nkey >\nkey e\n");
  EXPECT_NE(said.find("the segment after keyframe 3: 40 steps (S), ease linear"), std::string::npos) << said;
  run("key ctrl+z\n");
  EXPECT_EQ(editor_->keyframes().timing_at(2), timing[2]);
}

// The curve panel at 512 x 512: its plot spans x 342 .. 502 and y 10 .. 250, a 0 .. 1 left to right, e 2 .. -1 top
// to bottom. A linear segment's first handle (1/3, 1/3) is at (395.3, 143.3); dragged to (374, 58) it is
// (0.2, 1.4): the segment's ease becomes [0.2, 1.4, 2/3, 2/3], which `w` writes. The press neither picks nor turns
// anything; the drag is one undo step; a handle is refused while playing and a held segment has none.
TEST_F(EditorScriptTest, DraggingACurveHandleSetsTheEaseThePixelsSay) {
  write_animation("animation.json", tagged_frames(6), 40);
  run("key i\nkey >\nkey g\n");  // keyframe 2 (list index 1) starts segment 0
  const Frame before = editor_->scene_frame();
  const std::string said = run("drag left 395 143 374 58\n");
  EXPECT_NE(said.find("the segment after keyframe 2: 40 steps (S), ease [0.2, 1.4, 0.6667, 0.6667]"), std::string::npos)
      << said;
  const KeyTiming got = editor_->keyframes().timing_at(1);
  EXPECT_EQ(got.ease, Ease::bezier);
  EXPECT_NEAR(got.curve.x1, 0.2, 1e-12);
  EXPECT_NEAR(got.curve.y1, 1.4, 1e-12);
  EXPECT_EQ(got.curve.x2, 2.0 / 3.0);  // the other handle kept
  EXPECT_EQ(got.curve.y2, 2.0 / 3.0);
  expect_same_frame(editor_->scene_frame(), before);  // nothing turned
  EXPECT_EQ(editor_->picked(), nullptr);              // nothing picked
  run("key w\n");
  const Animation written =
      read_animation_file((out_dir_ / "animation.json").string(), make_robot_scene().node_names());
  ASSERT_GT(written.timing.size(), 1u);
  EXPECT_EQ(written.timing[1], got);
  // Clamped: dragged far off the plot, the handle stops at x = 0 and e = -1.
  run("drag left 374 58 100 900\n");
  EXPECT_EQ(editor_->keyframes().timing_at(1).curve.x1, 0.0);
  EXPECT_EQ(editor_->keyframes().timing_at(1).curve.y1, -1.0);
  // Each drag is one undo step.
  run("key ctrl+z\n");
  EXPECT_EQ(editor_->keyframes().timing_at(1), got);
  run("key ctrl+z\n");
  EXPECT_EQ(editor_->keyframes().timing_at(1), KeyTiming{});
  // Refused while playing, in one line, and nothing moves.
  const std::string playing = run("key y\ndrag left 395 143 374 58\nkey y\n");
  EXPECT_NE(playing.find("curve handle: refused while playback is running"), std::string::npos) << playing;
  EXPECT_EQ(editor_->keyframes().timing_at(1), KeyTiming{});
  // A held segment: no handles; a press in the plot says so.
  run("key <\nkey <\nkey <\nkey <\nkey <\nkey >\nkey e\nkey e\nkey e\nkey e\n");
  ASSERT_EQ(editor_->keyframes().timing_at(1).ease, Ease::hold);
  const std::string held = run("click left 420 120\n");
  EXPECT_NE(held.find("curve panel: the segment after keyframe 2 holds; it has no handles"), std::string::npos) << held;
  // With the panel hidden, the same press is an ordinary drag again (it turns the sky camera).
  run("key g\ndrag left 395 143 374 58\n");
  EXPECT_EQ(editor_->keyframes().timing_at(1).ease, Ease::hold);
  EXPECT_FALSE(editor_->scene_frame() == before);
}

// The grab radius is 8 pixels (section 12), measured from the handle's centre: the linear segment's first handle
// sits at (395.33, 143.33); a press 7.9 pixels away (x 403, y 145: 7.85) grabs it, a press 9 pixels away (x 404,
// y 147: 9.41) and one at 8.6 (x 403, y 147: 8.5) do not (those drags turn the sky camera instead, the ease stays).
TEST_F(EditorScriptTest, ACurveHandleIsGrabbedWithinEightPixelsAndNoFarther) {
  write_animation("animation.json", tagged_frames(6), 40);
  run("key i\nkey >\nkey g\n");
  for (const char* far : {"drag left 404 147 374 58\n", "drag left 403 147 374 58\n", "drag left 395 152 374 58\n"}) {
    run(far);
    EXPECT_EQ(editor_->keyframes().timing_at(1), KeyTiming{}) << far;
  }
  run("drag left 403 145 374 58\n");
  EXPECT_EQ(editor_->keyframes().timing_at(1).ease, Ease::bezier);
}

TEST_F(EditorScriptTest, StoppingInARetimedSegmentMakesItsFirstKeyframeCurrent) {
  write_animation("animation.json", tagged_frames(7), 100, Interpolation::linear, retimed());
  const std::string said = run("key i\nkey y\ntick 135\nkey y\n");  // in the held segment 2
  EXPECT_EQ(editor_->keyframes().current_index(), 3u);              // keyframe 2
  EXPECT_NE(said.find("playback stopped at t = 2;"), std::string::npos) << said;
}

TEST_F(EditorScriptTest, BracesAndERetimeTheCurrentSegmentUndoably) {
  write_animation("animation.json", tagged_frames(6), 120);
  const std::string refused = run("key i\nkey }\n");  // keyframe -1 starts no shown segment
  EXPECT_NE(refused.find("}: keyframe 1 of 6 starts no shown segment"), std::string::npos) << refused;
  const std::string said = run("key >\nkey }\nkey }\nkey e\nkey e\n");
  EXPECT_NE(said.find("the segment after keyframe 2: 130 steps, ease linear"), std::string::npos) << said;
  EXPECT_NE(said.find("the segment after keyframe 2: 140 steps, ease out"), std::string::npos) << said;
  EXPECT_EQ(editor_->keyframes().timing_at(1), (KeyTiming{140, Ease::out}));
  EXPECT_EQ(editor_->timing().last_step(), 2 * 120 + 140);  // n = 4: three segments
  run("key {\nkey ctrl+z\nkey ctrl+z\n");
  EXPECT_EQ(editor_->keyframes().timing_at(1), (KeyTiming{140, Ease::in}));
  run("key ctrl+y\n");
  EXPECT_EQ(editor_->keyframes().timing_at(1), (KeyTiming{140, Ease::out}));
  for (int i = 0; i < 20; ++i) run("key {\n");
  EXPECT_EQ(editor_->keyframes().timing_at(1).steps, 1);  // never below 1
  EXPECT_NE(run("key {\n").find("already at the minimum of 1"), std::string::npos);
  // The last two keyframes start no shown segment either.
  EXPECT_NE(run("key >\nkey >\nkey >\nkey e\n").find("e: keyframe 5 of 6 starts no shown segment"), std::string::npos);
  EXPECT_TRUE(editor_->unsaved_changes());
}

TEST_F(EditorScriptTest, PlusAndMinusChangeEverySegmentOwnCountsIncluded) {
  write_animation("animation.json", tagged_frames(7), 100, Interpolation::linear, retimed());
  run("key i\nkey +\nkey +\n");
  EXPECT_EQ(editor_->clock().steps_per_segment(), 98);
  EXPECT_EQ(editor_->keyframes().timing_at(1).steps, 28);
  EXPECT_EQ(editor_->keyframes().timing_at(3).steps, 8);
  EXPECT_EQ(editor_->keyframes().timing_at(2).steps, std::nullopt);  // it follows S
  run("key -\nkey ctrl+z\nkey ctrl+z\n");
  EXPECT_EQ(editor_->clock().steps_per_segment(), 99);
  EXPECT_EQ(editor_->keyframes().timing_at(1).steps, 29);
}

TEST_F(EditorScriptTest, DraggingAKeyframeInTimeKeepsTheTotal) {
  write_animation("animation.json", tagged_frames(6), 120);
  run("key i\n");
  const std::int64_t total = editor_->timing().last_step();
  EXPECT_FALSE(editor_->drag_keyframe_to_step(1, 50));  // keyframe 0 has no segment before it
  ASSERT_TRUE(editor_->drag_keyframe_to_step(2, 150));  // keyframe 1, from step 120
  ASSERT_TRUE(editor_->drag_keyframe_to_step(2, 100));
  editor_->end_keyframe_drag();
  EXPECT_EQ(editor_->timing().keyframe_step(1), 100);
  EXPECT_EQ(editor_->keyframes().timing_at(1).steps, 100);
  EXPECT_EQ(editor_->keyframes().timing_at(2).steps, 140);
  EXPECT_EQ(editor_->timing().last_step(), total);
  EXPECT_TRUE(editor_->drag_keyframe_to_step(2, 100000));  // clamped: one step before keyframe 2's
  EXPECT_EQ(editor_->timing().keyframe_step(1), 239);
  editor_->end_keyframe_drag();
  run("key ctrl+z\n");  // the second drag, in one step
  EXPECT_EQ(editor_->timing().keyframe_step(1), 100);
  run("key ctrl+z\n");  // the first drag, both of its moves
  EXPECT_EQ(editor_->timing().keyframe_step(1), 120);
  EXPECT_EQ(editor_->keyframes().timing_at(1), KeyTiming{});
}

TEST_F(EditorScriptTest, TimingIsSavedInJsonAndTheClassicFormatSaysItIsNot) {
  write_animation("animation.json", tagged_frames(7), 100, Interpolation::linear, retimed());
  run("key i\nkey w\n");
  EXPECT_EQ(read_animation_file("animation.json", make_robot_scene().node_names()).timing, retimed());
  make_editor("anim.txt");
  write_animation("anim.txt", tagged_frames(6));
  const std::string said = run("key i\nkey >\nkey }\nkey w\n");
  EXPECT_NE(said.find("wrote 6 keyframes to anim.txt (the classic format keeps no keyframe's own steps or ease: the "
                      "timing of 1 keyframes is not saved in it)"),
            std::string::npos)
      << said;
}

}  // namespace
}  // namespace kf::test
