// The dope sheet through the editor (docs/manual.md, "The dope sheet"): 'r' and its panel rule, a click on a row's
// name picking its node, the wheel, and a key dragged in time: into a new keyframe, into an existing one, onto the
// node's own other key (refused), back to its own step (nothing), the keyframe it leaves removed when empty; one
// undo step a drag, refused while playing. The pixels are worked out here from the manual's numbers: row i spans y
// from 10 + 12 i, the axis runs from x = 120 to W - 10 over steps 0 .. C_{n-1}.
#include <cstring>

#include "editor_harness.h"
#include "tagged_frames.h"

namespace kf::test {
namespace {

constexpr int kW = 512;

int row_middle(std::size_t row, std::size_t scroll = 0) { return 10 + 12 * static_cast<int>(row - scroll) + 6; }
int x_of_step(double step, double last) { return static_cast<int>(std::lround(120 + (kW - 10 - 120) * step / last)); }

class DopeSheetTest : public EditorScriptTest {
 protected:
  // Six tagged keyframes at S = 10: shown 0 .. 3 at steps 0, 10, 20, 30; the sheet open.
  void open() {
    write_animation("animation.json", tagged_frames(6), 10);
    run("key i\nkey r\n");
  }
  std::vector<std::int64_t> steps() const {
    std::vector<std::int64_t> out;
    const SegmentTiming& t = editor_->timing();
    for (int j = 0; j < t.n(); ++j) out.push_back(t.keyframe_step(j));
    return out;
  }
  std::string drag(std::size_t row, double from, double to) {
    return run("drag left " + std::to_string(x_of_step(from, 30)) + " " + std::to_string(row_middle(row)) + " " +
               std::to_string(x_of_step(to, 30)) + " " + std::to_string(row_middle(row)) + " 5\n");
  }
};

TEST_F(DopeSheetTest, RTogglesItAndOnlyOnePanelShowsAtATime) {
  open();
  EXPECT_TRUE(editor_->dope_sheet_visible());
  run("key g\n");
  EXPECT_FALSE(editor_->dope_sheet_visible());
  EXPECT_TRUE(editor_->curve_panel_visible());
  run("key r\n");
  EXPECT_TRUE(editor_->dope_sheet_visible());
  EXPECT_FALSE(editor_->curve_panel_visible());
  EXPECT_EQ(run("key y\nkey r\n").find("refused"), std::string::npos);  // allowed while playing
  EXPECT_FALSE(editor_->dope_sheet_visible());
}

TEST_F(DopeSheetTest, AClickOnARowsNamePicksItsNodeAndTheWheelScrolls) {
  open();
  const Scene& scene = editor_->scene();
  EXPECT_NE(
      run("click left 30 " + std::to_string(row_middle(kRobot1)) + "\n").find("picked " + scene.node_names()[kRobot1]),
      std::string::npos);
  EXPECT_EQ(editor_->picked(), scene.rbt_nodes[kRobot1].get());
  run("wheel 200 40 -3\n");  // three notches down: row 3 at the top
  EXPECT_EQ(editor_->dope_sheet_layout().scroll(), 3u);
  run("click left 30 16\n");
  EXPECT_EQ(editor_->picked(), scene.rbt_nodes[3].get());
  run("wheel 200 40 10\n");  // up past the first row: clamped
  EXPECT_EQ(editor_->dope_sheet_layout().scroll(), 0u);
  run("wheel 200 500 -2\n");  // below the rows: the sheet does not scroll
  EXPECT_EQ(editor_->dope_sheet_layout().scroll(), 0u);
}

// Robot1's key at step 10 dragged to step 15: a new keyframe there holds it alone; the keyframe it left keeps
// every other key; every other key keeps its step. One undo step takes it all back; redo puts it back.
TEST_F(DopeSheetTest, AKeyDraggedBetweenKeyframesGoesIntoANewOne) {
  open();
  const std::size_t depth = editor_->undo_depth();
  const RigTForm key = editor_->keyframes().at(2)[kRobot1];
  const std::string said = drag(kRobot1, 10, 15);
  EXPECT_NE(said.find("moved robot1's key from step 10 to 15"), std::string::npos) << said;
  ASSERT_EQ(editor_->keyframes().size(), 7u);
  EXPECT_EQ(steps(), (std::vector<std::int64_t>{0, 10, 15, 20, 30}));
  EXPECT_FALSE(is_key(editor_->keyframes().at(2)[kRobot1]));
  EXPECT_EQ(key_count(editor_->keyframes().at(2)), kRbtNodeCount - 1);
  EXPECT_EQ(key_count(editor_->keyframes().at(3)), 1u);
  EXPECT_EQ(editor_->keyframes().at(3)[kRobot1], key);
  EXPECT_EQ(editor_->undo_depth(), depth + 1);
  run("key ctrl+z\n");
  EXPECT_EQ(editor_->keyframes().size(), 6u);
  EXPECT_EQ(steps(), (std::vector<std::int64_t>{0, 10, 20, 30}));
  EXPECT_EQ(editor_->keyframes().at(2)[kRobot1], key);
  run("key ctrl+shift+z\n");
  EXPECT_EQ(editor_->keyframes().size(), 7u);
  EXPECT_EQ(editor_->keyframes().at(3)[kRobot1], key);
  // Dragged on from there to step 25: the keyframe it leaves at 15, now without keys, is removed.
  drag(kRobot1, 15, 25);
  EXPECT_EQ(steps(), (std::vector<std::int64_t>{0, 10, 20, 25, 30}));
  EXPECT_EQ(key_count(editor_->keyframes().at(4)), 1u);
  EXPECT_EQ(editor_->keyframes().size(), 7u);
}

// A key moved far in time, past many keyframes, is one undo step of the two places it changes: undo gives every
// keyframe and every step count back bit for bit, redo the moved list, both ways and when the keyframe it leaves
// goes with it.
TEST_F(DopeSheetTest, AKeyMovedFarIsUndoneAndRedoneExactly) {
  write_animation("animation.json", tagged_frames(12), 10);  // shown 0 .. 9 at steps 0 .. 90
  run("key i\nkey r\n");
  struct State {
    std::vector<Frame> frames;
    std::vector<KeyTiming> timing;
  };
  const auto now = [&] { return State{editor_->keyframes().snapshot(), editor_->keyframes().timing()}; };
  const auto expect_state = [](const State& a, const State& b, const char* what) {
    ASSERT_EQ(a.frames.size(), b.frames.size()) << what;
    for (std::size_t i = 0; i < a.frames.size(); ++i) {
      EXPECT_EQ(std::memcmp(a.frames[i].data(), b.frames[i].data(), a.frames[i].size() * sizeof(RigTForm)), 0)
          << what << " keyframe " << i;
    }
    EXPECT_EQ(a.timing, b.timing) << what;
  };
  const auto far_drag = [&](double from, double to) {
    return run("drag left " + std::to_string(x_of_step(from, 90)) + " " + std::to_string(row_middle(kRobot1)) + " " +
               std::to_string(x_of_step(to, 90)) + " " + std::to_string(row_middle(kRobot1)) + " 5\n");
  };
  for (const auto& [from, to] : {std::pair{10.0, 75.0}, std::pair{75.0, 5.0}}) {
    const State before = now();
    const std::size_t depth = editor_->undo_depth();
    const std::string said = far_drag(from, to);
    ASSERT_NE(said.find("moved robot1's key"), std::string::npos) << said;
    EXPECT_EQ(editor_->undo_depth(), depth + 1);
    const State after = now();
    run("key ctrl+z\n");
    expect_state(now(), before, "undone");
    run("key ctrl+shift+z\n");
    expect_state(now(), after, "redone");
  }
  EXPECT_EQ(steps(), (std::vector<std::int64_t>{0, 5, 10, 20, 30, 40, 50, 60, 70, 80, 90}));
}

// K, D and a dope-sheet move, each undone and redone, follow the list in the timing table playback reads without
// building it again (a split or merge changes a few of its segments; issue 35's cost in proportion to the change),
// and the table they leave answers as one built from the list does: every keyframe's step and every step's t.
TEST_F(DopeSheetTest, KeyEditsKeepTheTimingTableWithoutBuildingItAgain) {
  write_animation("animation.json", tagged_frames(12), 10);  // shown 0 .. 9 at steps 0 .. 90
  run("key i\nkey r\n");
  fake_.next_pick = pick_id_of("robot1_lower_right_arm");
  run("key p\nclick left 300 250\n");
  (void)editor_->timing();
  const int builds = editor_->keyframes().timing_builds();
  const auto expect_as_built = [&](const char* what) {
    const SegmentTiming& kept = editor_->timing();
    const SegmentTiming built(editor_->keyframes().size(), editor_->keyframes().timing(), 10);
    ASSERT_EQ(kept.n(), built.n()) << what;
    ASSERT_EQ(kept.last_step(), built.last_step()) << what;
    for (int j = 0; j < built.n(); ++j) EXPECT_EQ(kept.keyframe_step(j), built.keyframe_step(j)) << what;
    for (std::int64_t k = 0; k <= built.last_step(); ++k) {
      ASSERT_EQ(kept.t_at(k), built.t_at(k)) << what << ", step " << k;
      ASSERT_EQ(kept.segment_at(k), built.segment_at(k)) << what << ", step " << k;
    }
  };
  for (int i = 0; i < 14; ++i) run("key .\n");  // step 14, inside segment 1
  ASSERT_NE(run("key K\n").find("in a new keyframe"), std::string::npos);
  expect_as_built("K");
  ASSERT_NE(run("key D\n").find("the keyframe is removed"), std::string::npos);
  expect_as_built("D");
  run("key ctrl+z\n");
  expect_as_built("D undone");
  run("key ctrl+shift+z\n");
  expect_as_built("D redone");
  ASSERT_NE(run("drag left " + std::to_string(x_of_step(20, 90)) + " " + std::to_string(row_middle(kRobot1)) + " " +
                std::to_string(x_of_step(47, 90)) + " " + std::to_string(row_middle(kRobot1)) + " 5\n")
                .find("moved robot1's key"),
            std::string::npos);
  expect_as_built("dope-sheet move");
  run("key ctrl+z\n");
  expect_as_built("move undone");
  run("key ctrl+shift+z\n");
  expect_as_built("move redone");
  EXPECT_EQ(editor_->keyframes().timing_builds(), builds);
}

// How the HUD draws a row's keys: keys a pixel or more apart one diamond each, centred on the key (as every list
// keyed by hand, and every golden); keys within half a pixel of the one before merged into one run from the first
// centre to the last (10,000 keyframes over a 382-pixel axis: one shape, not 10,000); the current keyframe's key a run
// of its own that ends the one before it; a key drawn elsewhere (the dragged one) ends the run it would have joined.
TEST(DiamondRuns, SparseKeysAreDiamondsAndDenseOnesOneRun) {
  std::vector<DiamondRun> runs;
  {
    DiamondRuns row(runs);
    for (const double x : {120.0, 121.0, 150.5, 502.0}) row.add(x, false);
  }
  ASSERT_EQ(runs.size(), 4u);
  for (const DiamondRun& r : runs) EXPECT_EQ(r.first, r.last);
  EXPECT_EQ(runs[2].first, 150.5);
  {
    DiamondRuns row(runs);
    for (int j = 0; j < 10000; ++j) row.add(120.0 + 382.0 * j / 9999.0, false);
  }
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].first, 120.0);
  EXPECT_EQ(runs[0].last, 502.0);
  {
    DiamondRuns row(runs);
    row.add(200.0, false);
    row.add(200.4, false);
    row.add(200.8, true);   // the current keyframe's
    row.add(201.2, false);  // after it: a new run
    row.add(201.7, false);  // 0.5 on: the same run
    row.add(202.3, false);  // 0.6 on: a new one
    row.end_run();
    row.add(202.5, false);  // after a key drawn elsewhere: a new one
  }
  ASSERT_EQ(runs.size(), 5u);
  EXPECT_EQ(runs[0].first, 200.0);
  EXPECT_EQ(runs[0].last, 200.4);
  EXPECT_TRUE(runs[1].current);
  EXPECT_EQ(runs[1].first, 200.8);
  EXPECT_EQ(runs[1].last, 200.8);
  EXPECT_EQ(runs[2].first, 201.2);
  EXPECT_EQ(runs[2].last, 201.7);
  EXPECT_EQ(runs[3].first, 202.3);
  EXPECT_EQ(runs[3].last, 202.3);
  EXPECT_EQ(runs[4].first, 202.5);
}

// Onto a keyframe that lacks the node's key: the key goes into it. Onto the node's own other key: refused in one
// line, nothing changes, no undo step. Released at its own step: nothing, no undo step. Refused while playing.
TEST_F(DopeSheetTest, IntoAKeyframeOntoItsOwnKeyBackHomeAndWhilePlaying) {
  open();
  drag(kRobot1, 10, 15);  // robot1 alone at 15; keyframe at 10 lacks robot1
  drag(kRobot1, 15, 10);  // back into the keyframe at 10, which lacked it; the one at 15 goes
  EXPECT_EQ(steps(), (std::vector<std::int64_t>{0, 10, 20, 30}));
  EXPECT_TRUE(holds_every_node(editor_->keyframes().at(2)));
  const std::size_t depth = editor_->undo_depth();
  const std::vector<Frame> before = editor_->keyframes().snapshot();
  EXPECT_EQ(drag(kRobot1, 10, 20), "dope sheet: robot1 already has a key at step 20 (nothing changes)\n");
  EXPECT_EQ(drag(kRobot1, 10, 10), "");
  EXPECT_EQ(editor_->undo_depth(), depth);
  EXPECT_EQ(editor_->keyframes().size(), before.size());
  run("key y\n");
  EXPECT_EQ(drag(kRobot1, 10, 15), "dope sheet drag: refused while playback is running (press y to stop)\n");
}

// A press on a diamond grabs the nearest key within 6 pixels in x and y, neither picking nor turning anything; a
// press off every diamond is the scene's.
TEST_F(DopeSheetTest, APressGrabsTheNearestKeyWithinSixPixels) {
  open();
  const Frame scene_before = editor_->scene_frame();
  const int y = row_middle(kRobot1) + 5, x = x_of_step(10, 30) - 5;
  run("drag left " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(x_of_step(16, 30) - 5) + " " +
      std::to_string(y) + " 4\n");
  EXPECT_EQ(steps(), (std::vector<std::int64_t>{0, 10, 16, 20, 30}));
  EXPECT_EQ(editor_->picked(), nullptr);
  EXPECT_EQ(editor_->scene_frame(), scene_before);
}

// A drag that holds on to the list ends when a key changes the list or starts playback while the button is down
// (it used to outlive them: a curve handle's segment gone after `d` twice threw at the next move and the session
// ended): a curve handle, and a dope sheet key.
TEST_F(DopeSheetTest, ADragEndsWhenAKeyChangesTheListUnderIt) {
  write_animation("animation.json", tagged_frames(6), 10);
  run("key i\nkey >\nkey >\nkey >\nkey g\n");  // keyframe 4 of 6 starts the last shown segment
  editor_->mouse_move(395, 143);
  editor_->mouse_down(MouseButton::left, 395, 143, false);  // the first handle, at linear's (1/3, 1/3)
  EXPECT_NE(run("key d\nkey d\n").find("drag ended: key d changed what it was dragging"), std::string::npos);
  EXPECT_NO_THROW(editor_->mouse_move(374, 58));
  EXPECT_NO_THROW(editor_->mouse_up(MouseButton::left, 374, 58));
  EXPECT_EQ(editor_->keyframes().size(), 4u);

  write_animation("animation.json", tagged_frames(6), 10);
  run("key i\nkey r\n");
  const int x = x_of_step(10, 30), y = row_middle(kRobot1);
  editor_->mouse_move(x, y);
  editor_->mouse_down(MouseButton::left, x, y, false);
  ASSERT_TRUE(editor_->dragged_key());
  EXPECT_NE(run("key y\n").find("drag ended: key y changed what it was dragging"), std::string::npos);
  EXPECT_FALSE(editor_->dragged_key());
  editor_->mouse_move(x + 40, y);
  editor_->mouse_up(MouseButton::left, x + 40, y);
  run("key y\n");
  EXPECT_EQ(steps(), (std::vector<std::int64_t>{0, 10, 20, 30}));  // nothing moved
}

}  // namespace
}  // namespace kf::test
