// The editor driven end to end through script lines: keyframe rules, playback, undo, quitting, script errors.
// Each check reads the scene back through `pose` files, as another program would. The renderer is a fake: the
// rules need no device (tests/render/picking_test.cpp picks through the real id pass).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <set>

#include "editor_harness.h"
#include "engine/anim/scene_frame.h"
#include "engine/runtime/animation_snapshot.h"
#include "tagged_frames.h"

namespace kf::test {
namespace {

TEST_F(EditorScriptTest, ReadMakesTheFirstFrameCurrentAndShowsIt) {
  write_animation("animation.json", tagged_frames(3));
  run("key i\npose p.json\n");
  EXPECT_EQ(tag_of(read_pose("p.json")), 1.0);
  EXPECT_EQ(editor_->keyframes().current_index(), 0u);
}

TEST_F(EditorScriptTest, AdvanceAndRetreatCopyToTheSceneAndStopAtTheEnds) {
  write_animation("animation.json", tagged_frames(3));
  const std::string out =
      run("key i\nkey >\npose a.json\nkey >\nkey >\npose b.json\nkey <\nkey <\nkey <\npose c.json\n");
  EXPECT_EQ(tag_of(read_pose("a.json")), 2.0);
  EXPECT_EQ(tag_of(read_pose("b.json")), 3.0);
  EXPECT_EQ(tag_of(read_pose("c.json")), 1.0);
  EXPECT_NE(out.find(">: already at the last keyframe"), std::string::npos) << out;
  EXPECT_NE(out.find("<: already at the first keyframe"), std::string::npos) << out;
}

TEST_F(EditorScriptTest, RefusedKeysChangeNothingTheSceneIncluded) {
  write_animation("animation.json", tagged_frames(2));
  // Move the scene away from the keyframe, then press '>' on the last frame: the scene must stay moved.
  run("key i\nkey >\ndrag right 100 100 140 100\npose before.json\nkey >\npose after.json\n");
  expect_same_frame(read_pose("before.json"), read_pose("after.json"));
  EXPECT_NE(read_pose("after.json")[0], tagged(2)[0]);  // the drag moved the sky camera away from the keyframe
}

TEST_F(EditorScriptTest, SpaceCopiesTheCurrentFrameToTheScene) {
  write_animation("animation.json", tagged_frames(2));
  run("key i\ndrag right 100 100 150 120\nkey space\npose p.json\n");
  expect_same_frame(read_pose("p.json"), tagged(1));
  const std::string out = run("key d\nkey d\nkey space\n");
  EXPECT_NE(out.find("space: no keyframes"), std::string::npos) << out;
}

TEST_F(EditorScriptTest, NewInsertsTheSceneAfterTheCurrentFrame) {
  write_animation("animation.json", tagged_frames(3));
  run("key i\ndrag right 100 100 150 100\npose moved.json\nkey n\nkey w\n");
  const Animation a = read_animation_file((out_dir_ / "animation.json").string(), make_robot_scene().node_names());
  ASSERT_EQ(a.keyframes.size(), 4u);
  EXPECT_EQ(tag_of(a.keyframes[0]), 1.0);
  expect_same_frame(a.keyframes[1], read_pose("moved.json"));
  EXPECT_EQ(tag_of(a.keyframes[2]), 2.0);
  EXPECT_EQ(editor_->keyframes().current_index(), 1u);
}

TEST_F(EditorScriptTest, UpdateOverwritesTheCurrentFrameAndOnAnEmptyListActsAsNew) {
  run("key u\n");
  EXPECT_EQ(editor_->keyframes().size(), 1u);
  expect_same_frame(*editor_->keyframes().current(), frame_from_scene(make_robot_scene().rbt_nodes));
  run("drag right 100 100 130 100\npose moved.json\nkey u\n");
  EXPECT_EQ(editor_->keyframes().size(), 1u);
  expect_same_frame(*editor_->keyframes().current(), read_pose("moved.json"));
}

TEST_F(EditorScriptTest, DeleteRules) {
  write_animation("animation.json", tagged_frames(4));
  // A middle frame: the one before becomes current and is shown.
  run("key i\nkey >\nkey >\nkey d\npose mid.json\n");
  EXPECT_EQ(tag_of(read_pose("mid.json")), 2.0);
  // The first frame: the one after becomes current.
  run("key <\nkey d\npose first.json\n");
  EXPECT_EQ(tag_of(read_pose("first.json")), 2.0);
  EXPECT_EQ(editor_->keyframes().current_index(), 0u);
  // Down to the only frame, then none: the current frame is undefined and the scene keeps its pose.
  run("key d\nkey d\npose last.json\n");
  EXPECT_TRUE(editor_->keyframes().empty());
  EXPECT_EQ(tag_of(read_pose("last.json")), 4.0);
  const std::string out = run("key d\n");
  EXPECT_NE(out.find("d: no keyframes to delete"), std::string::npos) << out;
}

TEST_F(EditorScriptTest, ABadFileForReadChangesNothing) {
  write_animation("good.json", tagged_frames(3));
  make_editor("good.json");
  run("key i\nkey >\npose before.json\n");
  // Same editor, now pointed at a broken file through a second editor sharing nothing: simulate by corrupting.
  { std::ofstream(out_dir_ / "good.json") << "{\"format\": \"keyframer-animation\", \"version\": 1, \"nodes\": ["; }
  const std::string out = run("key i\npose after.json\n");
  EXPECT_NE(out.find("good.json:1:"), std::string::npos) << out;
  EXPECT_NE(out.find("nothing changed"), std::string::npos) << out;
  expect_same_frame(read_pose("before.json"), read_pose("after.json"));
  EXPECT_EQ(editor_->keyframes().size(), 3u);
  EXPECT_EQ(editor_->keyframes().current_index(), 1u);
}

TEST_F(EditorScriptTest, WriteNeverPutsAnEmptyListOverAFile) {
  write_animation("animation.json", tagged_frames(2));
  const std::string out = run("key w\n");
  EXPECT_NE(out.find("not writing an empty keyframe list"), std::string::npos) << out;
  EXPECT_EQ(
      read_animation_file((out_dir_ / "animation.json").string(), make_robot_scene().node_names()).keyframes.size(),
      2u);
}

TEST_F(EditorScriptTest, ZeroFrameFileLoadsAsEmpty) {
  write_animation("animation.json", {});
  run("key u\nkey i\n");
  EXPECT_TRUE(editor_->keyframes().empty());
}

TEST_F(EditorScriptTest, ClassicAndJsonFilesBehaveTheSame) {
  const auto frames = tagged_frames(5);
  write_animation("a.json", frames);
  write_animation("a.txt", frames);
  const std::string script = "key i\nkey >\nkey >\nkey d\nkey y\ntick 150\npose p.json\n";
  make_editor("a.json");
  run(script);
  const Frame from_json = read_pose("p.json");
  make_editor("a.txt");
  run(script);
  expect_same_frame(from_json, read_pose("p.json"));
}

// ---- playback ----

TEST_F(EditorScriptTest, PlaybackAtStepKIsTheInterpolationAtKOverS) {
  const auto frames = tagged_frames(6);  // n = 4: t from 0 to 3
  write_animation("animation.json", frames, 10);
  run("key i\nkey y\npose k0.json\ntick 7\npose k7.json\ntick 16\npose k23.json\n");
  const AnimationSnapshot snap(frames);
  expect_same_frame(read_pose("k0.json"), snap.frame_at(0.0));
  expect_same_frame(read_pose("k7.json"), snap.frame_at(7.0 / 10.0));
  expect_same_frame(read_pose("k23.json"), snap.frame_at(23.0 / 10.0));
  EXPECT_NEAR(tag_of(read_pose("k23.json")), 2.0 + 2.3, 1e-12);  // keyframe j carries tag j + 2
}

TEST_F(EditorScriptTest, PlusAndMinusChangeTheStepsPerSegment) {
  const auto frames = tagged_frames(5);
  write_animation("animation.json", frames, 10);
  std::string out = run("key i\nkey +\nkey +\nkey -\nkey y\ntick 4\npose p.json\n");
  EXPECT_EQ(editor_->clock().steps_per_segment(), 9);
  EXPECT_NE(out.find("steps per segment: 9"), std::string::npos) << out;
  expect_same_frame(read_pose("p.json"), AnimationSnapshot(frames).frame_at(4.0 / 9.0));
  // Never below 1.
  make_editor();
  for (int i = 0; i < 130; ++i) run("key +\n");
  EXPECT_EQ(editor_->clock().steps_per_segment(), 1);
  out = run("key +\n");
  EXPECT_NE(out.find("minimum of 1"), std::string::npos) << out;
}

TEST_F(EditorScriptTest, FewerThanFourKeyframesRefuseToPlay) {
  write_animation("animation.json", tagged_frames(3));
  const std::string out = run("key i\npose before.json\nkey y\ntick 30\npose after.json\n");
  EXPECT_NE(out.find("at least 4 keyframes (there are 3)"), std::string::npos) << out;
  EXPECT_FALSE(editor_->playing());
  expect_same_frame(read_pose("before.json"), read_pose("after.json"));
}

TEST_F(EditorScriptTest, TheEndOfPlaybackLeavesKeyframeNMinus1CurrentAndShown) {
  const auto frames = tagged_frames(5);  // keyframes -1..3; the end is keyframe 2, the list's fourth
  write_animation("animation.json", frames, 3);
  const std::string out = run("key i\nkey y\ntick 5\npose mid.json\ntick 1\npose end.json\ntick 10\n");
  EXPECT_TRUE(editor_->playing() == false);
  EXPECT_NE(out.find("playback finished"), std::string::npos) << out;
  expect_same_frame(read_pose("end.json"), frames[3]);
  EXPECT_EQ(editor_->keyframes().current_index(), 3u);
  EXPECT_NE(tag_of(read_pose("mid.json")), tag_of(frames[3]));
  run("key space\npose again.json\n");
  expect_same_frame(read_pose("again.json"), frames[3]);
}

TEST_F(EditorScriptTest, StoppingEarlyKeepsThePoseAndMakesTheSegmentsFirstKeyframeCurrent) {
  const auto frames = tagged_frames(6);
  write_animation("animation.json", frames, 10);
  run("key i\nkey y\ntick 14\nkey y\npose p.json\n");
  EXPECT_FALSE(editor_->playing());
  expect_same_frame(read_pose("p.json"), AnimationSnapshot(frames).frame_at(1.4));
  EXPECT_EQ(editor_->keyframes().current_index(), 2u);  // keyframe 1 is the list's third element
}

TEST_F(EditorScriptTest, EditingIsRefusedWhilePlaying) {
  write_animation("animation.json", tagged_frames(5), 10);
  const std::string out = run("key i\nkey y\ntick 3\nkey n\nkey d\ndrag left 100 100 200 200\nkey v\n");
  EXPECT_EQ(editor_->keyframes().size(), 5u);
  EXPECT_NE(out.find("key n: refused while playback is running"), std::string::npos) << out;
  EXPECT_NE(out.find("drag: refused while playback is running"), std::string::npos) << out;
  EXPECT_EQ(editor_->eye(), View{1});  // 'v' still works
}

TEST_F(EditorScriptTest, CatmullRomPlaybackIsTheInterpolationAtKOverS) {
  const auto frames = tagged_frames(7);
  write_animation("animation.json", frames, 10, Interpolation::catmull_rom);
  run("key i\nkey y\ntick 13\npose k13.json\ntick 25\npose k38.json\n");
  const AnimationSnapshot snap(frames, Interpolation::catmull_rom);
  expect_same_frame(read_pose("k13.json"), snap.frame_at(1.3));
  expect_same_frame(read_pose("k38.json"), snap.frame_at(3.8));
  EXPECT_EQ(editor_->interpolation(), Interpolation::catmull_rom);
}

TEST_F(EditorScriptTest, CSwitchesTheModeUndoablyAndTheJsonFileKeepsIt) {
  write_animation("animation.json", tagged_frames(5), 10);
  std::string out = run("key i\nkey c\n");
  EXPECT_NE(out.find("interpolation: Catmull-Rom"), std::string::npos) << out;
  EXPECT_EQ(editor_->interpolation(), Interpolation::catmull_rom);
  EXPECT_NE(editor_->status_line().find("Catmull-Rom"), std::string::npos);
  run("key ctrl+z\n");
  EXPECT_EQ(editor_->interpolation(), Interpolation::linear);
  run("key c\nkey w\n");
  const auto names = make_robot_scene().node_names();
  EXPECT_EQ(read_animation_file((out_dir_ / "animation.json").string(), names).interpolation,
            Interpolation::catmull_rom);
  // Refused while playing.
  out = run("key y\nkey c\n");
  EXPECT_NE(out.find("key c: refused while playback is running"), std::string::npos) << out;
  EXPECT_EQ(editor_->interpolation(), Interpolation::catmull_rom);
}

TEST_F(EditorScriptTest, TheClassicFormatSaysItIsLinearOnly) {
  write_animation("a.txt", tagged_frames(4));
  make_editor("a.txt");
  const std::string out = run("key i\nkey c\nkey w\n");
  EXPECT_NE(out.find("the classic format is linear-only"), std::string::npos) << out;
}

// ---- the HUD's timeline (the window's clicks and drags on the strip end up in these two calls) ----

TEST_F(EditorScriptTest, ClickingATimelineMarkMakesThatKeyframeCurrentAndShowsIt) {
  write_animation("animation.json", tagged_frames(5));
  run("key i\n");
  editor_->select_keyframe(3);
  EXPECT_EQ(editor_->keyframes().current_index(), 3u);
  run("pose p.json\n");
  EXPECT_EQ(tag_of(read_pose("p.json")), 4.0);
  run("key ctrl+z\npose back.json\n");  // undoable, as '>' is
  EXPECT_EQ(editor_->keyframes().current_index(), 0u);
  EXPECT_EQ(tag_of(read_pose("back.json")), 1.0);
}

TEST_F(EditorScriptTest, ScrubbingShowsTheInterpolatedPoseAndChangesNoKeyframe) {
  const auto frames = tagged_frames(6);
  write_animation("animation.json", frames);
  run("key i\n");
  const auto before = editor_->keyframes().snapshot();
  ASSERT_TRUE(editor_->scrub(1.25));
  run("pose p.json\n");
  expect_same_frame(read_pose("p.json"), AnimationSnapshot(frames).frame_at(1.25));
  EXPECT_EQ(editor_->keyframes().snapshot().size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i) expect_same_frame(editor_->keyframes().snapshot()[i], before[i]);
  EXPECT_EQ(editor_->keyframes().current_index(), 0u);
  // After an edit the scrub samples the edited list, not a stale copy: move the sky camera and store it in
  // keyframe 0 (the list's second element, the one t = 0 shows).
  run("key >\ndrag right 100 100 140 100\nkey u\n");
  ASSERT_TRUE(editor_->scrub(0.0));
  run("pose edited.json\n");
  expect_same_frame(read_pose("edited.json"), AnimationSnapshot(editor_->keyframes().snapshot()).frame_at(0.0));
  EXPECT_NE(read_pose("edited.json")[0], frames[1][0]);
  // Not with fewer than 4 keyframes, and not while playing.
  run("key d\nkey d\nkey d\n");
  EXPECT_FALSE(editor_->scrub(0.5));
  write_animation("animation.json", frames);
  run("key i\nkey y\n");
  EXPECT_FALSE(editor_->scrub(0.5));
}

// A list whose keyframes hold every node is scrubbed from the four keyframes around t: the pose is the whole list's
// snapshot's, bit for bit, at every t (the ends, outside them, on keyframes and between), linear and Catmull-Rom,
// on a list edited before.
TEST_F(EditorScriptTest, ScrubbingAListWithoutGapsGivesTheWholeListsPose) {
  std::mt19937_64 rng(41);
  const std::size_t nodes = make_robot_scene().rbt_nodes.size();
  std::vector<Frame> frames(9, Frame(nodes));
  for (Frame& f : frames)
    for (RigTForm& r : f) r = RigTForm(test::random_vec(rng), test::random_unit_quat(rng));
  write_animation("animation.json", frames);
  run("key i\nkey >\nkey >\ndrag right 100 100 140 100\nkey u\n");
  for (const Interpolation mode : {Interpolation::linear, Interpolation::catmull_rom}) {
    if (mode == Interpolation::catmull_rom) run("key c\n");
    ASSERT_EQ(editor_->interpolation(), mode);
    const AnimationSnapshot whole(editor_->keyframes().frames(), mode);
    for (const double t : {-1.0, 0.0, 0.3, 1.0, 2.5, 4.999, 5.0, 5.5, 6.0, 7.0, std::nan("")}) {
      ASSERT_TRUE(editor_->scrub(t));
      const Frame shown = editor_->scene_frame(), want = whole.frame_at(t);
      ASSERT_EQ(shown.size(), want.size());
      EXPECT_EQ(std::memcmp(shown.data(), want.data(), shown.size() * sizeof(RigTForm)), 0) << t;
    }
  }
}

// ---- other keys ----

TEST_F(EditorScriptTest, UndoAndRedoCoverFrameListChangesAndDrags) {
  run("key n\nkey n\ndrag right 100 100 160 100\npose moved.json\nkey ctrl+z\npose undone.json\n");
  EXPECT_EQ(editor_->keyframes().size(), 2u);
  expect_same_frame(read_pose("undone.json"), frame_from_scene(make_robot_scene().rbt_nodes));
  run("key ctrl+z\n");
  EXPECT_EQ(editor_->keyframes().size(), 1u);
  run("key ctrl+shift+z\nkey ctrl+y\npose redone.json\n");
  EXPECT_EQ(editor_->keyframes().size(), 2u);
  expect_same_frame(read_pose("redone.json"), read_pose("moved.json"));
}

TEST_F(EditorScriptTest, APressThatMovesNothingLeavesNoUndoStep) {
  // A right click and a drag that ends where it began change nothing, so ctrl+z goes straight back to the step
  // before them: the second keyframe disappears.
  run("key n\nkey n\nclick right 100 100\ndrag left 120 120 120 120\nclick middle 50 50\n");
  EXPECT_EQ(editor_->keyframes().size(), 2u);
  run("key ctrl+z\n");
  EXPECT_EQ(editor_->keyframes().size(), 1u);
  // A drag that does move something is still one step.
  run("drag right 100 100 160 100\npose moved.json\nkey ctrl+z\npose undone.json\n");
  EXPECT_EQ(editor_->keyframes().size(), 1u);
  expect_same_frame(read_pose("undone.json"), frame_from_scene(make_robot_scene().rbt_nodes));
  EXPECT_NE(read_pose("moved.json")[0], read_pose("undone.json")[0]);
}

TEST_F(EditorScriptTest, EscWithUnsavedChangesWarnsOnceThenQuits) {
  std::string out = run("key n\nkey esc\n");
  EXPECT_FALSE(editor_->quit_requested());
  EXPECT_NE(out.find("unsaved changes"), std::string::npos) << out;
  out = run("key esc\nkey n\n");
  EXPECT_TRUE(editor_->quit_requested());
  EXPECT_EQ(editor_->keyframes().size(), 1u);  // lines after the quit do not run
  make_editor();
  run("key esc\n");
  EXPECT_TRUE(editor_->quit_requested());
}

TEST_F(EditorScriptTest, ViewShadingArcballAndSkyFrameKeys) {
  const std::string out = run("key v\nkey f\nkey a\nkey m\nkey h\n");
  EXPECT_EQ(editor_->eye(), View{1});
  EXPECT_TRUE(editor_->solid());
  EXPECT_FALSE(editor_->arcball_visible());
  EXPECT_FALSE(editor_->world_sky());
  EXPECT_NE(out.find("view: robot1"), std::string::npos);
  EXPECT_NE(out.find("shading: solid"), std::string::npos);
  EXPECT_NE(out.find("keys:"), std::string::npos);
  run("key v\nkey v\n");
  EXPECT_EQ(editor_->eye(), kSkyView);
}

TEST_F(EditorScriptTest, ScreenshotsNeverOverwrite) {
  run("key s\nkey s\n");
  EXPECT_TRUE(fs::exists(out_dir_ / "screenshot_0001.png"));
  EXPECT_TRUE(fs::exists(out_dir_ / "screenshot_0002.png"));
  EXPECT_EQ(fake_.renders, 2);
}

// ---- script errors ----

TEST_F(EditorScriptTest, BadLinesStopTheRunNamingScriptAndLine) {
  struct Case {
    std::string script, expect;
  };
  const Case cases[] = {
      {"key n\njump 3\n", "test.kfs:2: unknown command 'jump'"},
      {"key\n", "test.kfs:1: usage: key K"},
      {"key enter\n", "test.kfs:1: unknown key 'enter'"},
      {"click left 10\n", "test.kfs:1: usage: click BUTTON X Y"},
      {"click up 10 10\n", "test.kfs:1: unknown mouse button 'up'"},
      {"drag left 1 2 3 four\n", "test.kfs:1: Y1 must be an integer, not 'four'"},
      {"drag left 1 2 3 4 0\n", "test.kfs:1: STEPS 0 is outside 1..100000"},
      {"tick -1\n", "test.kfs:1: N -1 is outside"},
      {"size 0 100\n", "test.kfs:1: W 0 is outside 1.."},
      {"size 100 99999\n", "test.kfs:1: H 99999 is outside 1.."},
      {"size -5 10\n", "test.kfs:1: W -5 is outside"},
      {"capture no/such/dir/x.png\n", "test.kfs:1: no/such/dir/x.png: cannot write PNG"},
      {"pose no/such/dir/x.json\n", "test.kfs:1: no/such/dir/x.json: cannot create a temporary file"},
  };
  for (const Case& c : cases) {
    make_editor();
    try {
      run(c.script);
      ADD_FAILURE() << "no error for: " << c.script;
    } catch (const ScriptError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
    }
  }
  // Comments and blank lines are skipped; a refused key is not a script error.
  make_editor();
  EXPECT_NO_THROW(run("# a comment\n\n   \nkey >   # trailing comment\nkey #\n"));
}

// The script fuzzer's seeds and saved regressions: every line parses or gives one ScriptError line.
TEST(FuzzCorpus, ScriptParserHoldsOnEverySavedInput) {
  int lines = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    for (const auto& e : fs::directory_iterator(source_dir() / "tests/fuzz" / kind / "script")) {
      std::ifstream in(e.path());
      for (std::string line; std::getline(in, line); ++lines) {
        try {
          parse_script_line(line);
        } catch (const ScriptError& err) {
          EXPECT_EQ(std::string(err.what()).find('\n'), std::string::npos);
        }
      }
    }
  }
  EXPECT_GT(lines, 50);
}

// ---- the key table ----

// docs/manual.md's key table against the editor's: every row's keys (each `...` of its first cell) are keys of the
// table, each key of the table is listed exactly once, and the "while playing" column says what the table allows.
TEST(KeyTable, TheManualKeyTableListsEveryBindingOnceWithItsWhilePlaying) {
  std::ifstream in(source_dir() / "docs" / "manual.md");
  ASSERT_TRUE(in) << "docs/manual.md not found";
  std::map<std::string, int> times_listed;
  std::map<std::string, std::string> while_playing;
  bool in_table = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| key | what it does | while playing |", 0) == 0) {
      in_table = true;
      continue;
    }
    if (in_table && line.rfind("|", 0) != 0) break;
    if (!in_table || line.rfind("|---", 0) == 0) continue;
    const std::string cell = line.substr(1, line.find('|', 1) - 1);
    const std::size_t last_bar = line.rfind('|', line.size() - 2);
    std::string playing = line.substr(last_bar + 1, line.size() - last_bar - 2);
    playing.erase(0, playing.find_first_not_of(' '));
    playing.erase(playing.find_last_not_of(' ') + 1);
    for (std::size_t a = cell.find('`'); a != std::string::npos; a = cell.find('`', a + 1)) {
      const std::size_t b = cell.find('`', a + 1);
      if (b == std::string::npos) break;
      const std::string key = cell.substr(a + 1, b - a - 1);
      ++times_listed[key];
      while_playing[key] = playing;
      a = b;
    }
  }
  ASSERT_FALSE(times_listed.empty()) << "no '| key | what it does | while playing |' table in docs/manual.md";
  std::set<std::string> bound;
  for (const KeyBinding& b : Editor::key_table()) {
    bound.insert(b.key);
    EXPECT_EQ(times_listed[b.key], 1) << "docs/manual.md lists key " << b.key << " " << times_listed[b.key] << " times";
    EXPECT_EQ(while_playing[b.key], b.while_playing ? "yes" : "no") << "while playing, for key " << b.key;
  }
  for (const auto& [key, n] : times_listed) EXPECT_TRUE(bound.count(key)) << "docs/manual.md lists unbound key " << key;
}

// The help panel's lines come from the table: every row once, in its group, groups in their order, rows in table
// order within a group, a row without words joined to the one before it; and `h`'s line says the same.
TEST(KeyTable, TheHelpPanelComesFromTheTable) {
  const std::vector<HelpEntry> entries = Editor::help_entries();
  std::size_t keys = 0;
  for (const HelpEntry& e : entries) {
    ++keys;
    for (std::size_t a = e.keys.find(" / "); a != std::string::npos; a = e.keys.find(" / ", a + 3)) ++keys;
  }
  EXPECT_EQ(keys, Editor::key_table().size());
  for (std::size_t i = 1; i < entries.size(); ++i) {
    EXPECT_LE(static_cast<int>(entries[i - 1].group), static_cast<int>(entries[i].group)) << entries[i].keys;
  }
  for (const KeyBinding& b : Editor::key_table()) {
    const auto it = std::find_if(entries.begin(), entries.end(), [&](const HelpEntry& e) {
      const std::string all = " / " + e.keys + " / ";
      return all.find(" / " + std::string(b.key) + " / ") != std::string::npos;
    });
    ASSERT_NE(it, entries.end()) << b.key;
    EXPECT_EQ(it->group, b.group) << b.key;
    if (*b.help) {
      EXPECT_EQ(it->words, b.help) << b.key;
    }
  }
  const auto redo = std::find_if(entries.begin(), entries.end(), [](const HelpEntry& e) { return e.words == "redo"; });
  ASSERT_NE(redo, entries.end());
  EXPECT_EQ(redo->keys, "ctrl+shift+z / ctrl+y");
  EXPECT_EQ(
      Editor::help_text(),
      "keys: view: v view (whose eye), f shading, b bones, o onion skins, t motion trail, h help; posing: p pick,"
      " m world-sky/sky-sky, a arcball, x mirror pose, k IK posing, ctrl+c copy pose, ctrl+v paste pose; keyframes:"
      " space copy keyframe to scene, u update, n new, d delete, K key picked node, D unkey picked node, r dope sheet, "
      "> next, < "
      "previous, ctrl+z undo,"
      " ctrl+shift+z / ctrl+y redo; playback: y play/stop, l once/loop/ping-pong, [ range start,"
      " ] range end, , step back, . step forward; timing: + faster, - slower, } segment +10 steps,"
      " { segment -10 steps, e segment ease, c linear/Catmull-Rom, g curve panel; files: i read, w write, s screenshot,"
      " f12 RenderDoc capture, esc quit; mouse: left rotate, right move x/y, middle or shift+left move z");
}

// The keys refused while playing and those allowed, as the specification lists them (sections 5, 7, 9-13), not as
// the key table says: each refused one says so in one line and changes nothing; each allowed one is not refused;
// and the table agrees row by row (its flag is what the window's handler checks).
TEST_F(EditorScriptTest, EveryKeyNotAllowedWhilePlayingIsRefusedWithOneLine) {
  const std::vector<std::string> refused = {
      "p",     "m", "a", "space", "u", "n", "d", "K", "D", ">", "<",      "i",      "w",
      "}",     "{", "e", "c",     "x", "k", "[", "]", ",", ".", "ctrl+v", "ctrl+z", "ctrl+shift+z",
      "ctrl+y"};
  const std::vector<std::string> allowed = {"v", "f", "r", "+", "-", "g", "b", "o", "t", "l", "ctrl+c", "s", "h"};
  write_animation("animation.json", tagged_frames(4));
  for (const std::string& key : refused) {
    make_editor();
    run("key i\nkey y\n");
    ASSERT_TRUE(editor_->playing());
    const std::size_t before = editor_->keyframes().size();
    const std::string out = run("key " + key + "\n");
    EXPECT_NE(out.find("refused while playback is running"), std::string::npos) << key << ": " << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << key << ": " << out;
    EXPECT_EQ(editor_->keyframes().size(), before) << key;
    EXPECT_TRUE(editor_->playing()) << key;
  }
  for (const std::string& key : allowed) {
    make_editor();
    run("key i\nkey y\n");
    const std::string out = run("key " + key + "\n");
    EXPECT_EQ(out.find("refused"), std::string::npos) << key << ": " << out;
  }
  for (const KeyBinding& b : Editor::key_table()) {
    const std::string key = b.key;
    const bool listed_refused = std::find(refused.begin(), refused.end(), key) != refused.end();
    const bool listed_allowed =
        std::find(allowed.begin(), allowed.end(), key) != allowed.end() || key == "y" || key == "f12" || key == "esc";
    EXPECT_TRUE(listed_refused != listed_allowed) << key << ": in neither list, or in both";
    EXPECT_EQ(b.while_playing, listed_allowed) << key;
  }
}

// Key names come from the key table alone: every named key it binds (space, esc, f12) is a script's `key` word,
// f12 included (headless it says where RenderDoc captures work); a word the table lacks is refused naming the
// table's words; ctrl with a letter the table does not bind says it is not a shortcut, playing or not, and never
// that undo or redo was refused; undo and redo while playing still say so with the words their rows carry.
TEST_F(EditorScriptTest, KeyNamesComeFromTheTable) {
  const std::vector<std::string> expected_named = {"space", "f12", "esc"};  // in the table's order
  EXPECT_EQ(named_keys(), expected_named);

  make_editor();
  const std::string f12 = run("key f12\n");
  EXPECT_NE(f12.find("f12: RenderDoc captures presented frames; run the script in the window"), std::string::npos)
      << f12;

  make_editor();
  try {
    run("key enter\n");
    ADD_FAILURE() << "key enter ran";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'enter' (a printable character, space, f12 or esc, "),
              std::string::npos)
        << e.what();
  }

  write_animation("animation.json", tagged_frames(4));
  for (const bool playing : {false, true}) {
    make_editor();
    if (playing) run("key i\nkey y\n");
    ASSERT_EQ(editor_->playing(), playing);
    const std::string out = run("key ctrl+q\n");
    EXPECT_EQ(out, "ctrl+q: not a shortcut (press h for help)\n") << "playing " << playing;
    const std::string plain = run("key q\n");
    EXPECT_EQ(plain, "key q: not bound (press h for help)\n") << "playing " << playing;
  }
  for (const char* undo_or_redo : {"ctrl+z", "ctrl+shift+z", "ctrl+y", "ctrl+Z"}) {
    const std::string out = run(std::string("key ") + undo_or_redo + "\n");
    EXPECT_EQ(out, "undo/redo: refused while playback is running (press y to stop)\n") << undo_or_redo;
  }
  EXPECT_EQ(run("key ctrl+v\n"), "key ctrl+v: refused while playback is running (press y to stop)\n");
}

// A script line of 10 MB is not echoed whole: the message quotes about 80 characters of it, marked as cut.
TEST_F(EditorScriptTest, AHugeBadLineIsQuotedCut) {
  const std::string huge(10'000'000, 'q');
  for (const std::string& line : {"key " + huge, huge, "click " + huge + " 1 2", "tick " + huge}) {
    make_editor();
    try {
      run(line + "\n");
      ADD_FAILURE() << "no error";
    } catch (const ScriptError& e) {
      const std::string m = e.what();
      EXPECT_LT(m.size(), 300u) << m.substr(0, 300);
      EXPECT_NE(m.find("(cut, "), std::string::npos) << m.substr(0, 300);
    }
  }
}

}  // namespace
}  // namespace kf::test
