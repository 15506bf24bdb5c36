// Autosave and recovery through the editor (docs/manual.md, "Autosave"): when one is due, what removes it, the
// line at start, and --recover. The window's timer and a real SIGKILL are tests/window/autosave_test.sh.
#include <sys/resource.h>

#include <filesystem>

#include "editor_harness.h"

namespace kf::test {
namespace {

using AutosaveTest = EditorRulesTest;

TEST_F(AutosaveTest, DueOnlyWithUnsavedChangesTheLastAutosaveLacks) {
  make_editor("anim.json");
  EXPECT_FALSE(editor_->autosave_due());  // nothing changed
  run("key n\n");
  EXPECT_TRUE(editor_->autosave_due());
  ASSERT_TRUE(editor_->autosave());
  EXPECT_TRUE(fs::exists("anim.autosave.json"));
  EXPECT_FALSE(editor_->autosave_due());  // it holds everything
  run("key >\n");                         // the cursor moved: no keyframe changed
  EXPECT_FALSE(editor_->autosave_due());
  run("key c\n");  // the mode is kept in the file
  EXPECT_TRUE(editor_->autosave_due());
  ASSERT_TRUE(editor_->autosave());
  const Animation a = read_animation_file("anim.autosave.json", make_robot_scene().node_names());
  EXPECT_EQ(a.keyframes, editor_->keyframes().frames());
  EXPECT_EQ(a.interpolation, Interpolation::catmull_rom);
}

TEST_F(AutosaveTest, WritingTheFileOrQuittingCleanlyRemovesIt) {
  make_editor("anim.json");
  run("key n\n");
  ASSERT_TRUE(editor_->autosave());
  run("key w\n");
  EXPECT_TRUE(fs::exists("anim.json"));
  EXPECT_FALSE(fs::exists("anim.autosave.json"));
  run("key n\n");
  ASSERT_TRUE(editor_->autosave());
  run("key esc\nkey esc\n");  // warned, then quit without writing
  EXPECT_TRUE(editor_->quit_requested());
  EXPECT_FALSE(fs::exists("anim.autosave.json"));
}

TEST_F(AutosaveTest, ANewerAutosaveIsReportedAtStartAndLoadedOnlyByRecover) {
  make_editor("anim.json");
  run("key n\ndrag right 100 100 140 120\nkey n\nkey w\ndrag left 200 200 260 180\nkey n\n");
  ASSERT_TRUE(editor_->autosave());
  const auto saved = editor_->keyframes().snapshot();
  ASSERT_EQ(saved.size(), 3u);
  // The autosave must be newer than the file for the report: file times are coarse on some filesystems.
  fs::last_write_time("anim.json", fs::last_write_time("anim.autosave.json") - std::chrono::seconds(5));

  make_editor("anim.json");  // the next start
  editor_->start(true, false);
  std::string said = log_.str();
  EXPECT_NE(said.find("autosave: anim.autosave.json holds changes newer than anim.json; start with --recover"),
            std::string::npos)
      << said;
  EXPECT_EQ(editor_->keyframes().size(), 2u);  // --load read the file, not the autosave

  make_editor("anim.json");
  editor_->start(false, true);  // --recover
  EXPECT_EQ(editor_->keyframes().snapshot(), saved);
  EXPECT_TRUE(editor_->unsaved_changes());
  run("key w\n");
  EXPECT_EQ(read_animation_file("anim.json", make_robot_scene().node_names()).keyframes, keyframes_of(saved));
  EXPECT_FALSE(fs::exists("anim.autosave.json"));

  make_editor("anim.json");  // nothing newer now: nothing said
  editor_->start(false, false);
  EXPECT_EQ(log_.str().find("autosave:"), std::string::npos) << log_.str();
}

TEST_F(AutosaveTest, ARecoverWithoutAnAutosaveSaysSoAndChangesNothing) {
  make_editor("anim.json");
  editor_->start(false, true);
  EXPECT_NE(log_.str().find("recover: anim.autosave.json: cannot open"), std::string::npos) << log_.str();
  EXPECT_TRUE(editor_->keyframes().empty());
  EXPECT_FALSE(editor_->unsaved_changes());
}

// Under a write limit (as `ulimit -f` sets): the autosave says why in one line, the old autosave stays as it was,
// no temporary is left, and the editor goes on.
TEST_F(AutosaveTest, AWriteLimitFailsTheAutosaveInOneLineAndKeepsTheOldOne) {
  make_editor("anim.json");
  run("key n\n");
  ASSERT_TRUE(editor_->autosave());
  const auto before = fs::file_size("anim.autosave.json");
  for (int i = 0; i < 20; ++i) run("drag right 100 100 " + std::to_string(110 + i) + " 120\nkey n\n");
  ignore_write_signals();
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  rlimit tight = old;
  tight.rlim_cur = before + 100;  // room for the old autosave's size, not for the new one
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &tight), 0);
  const auto start = log_.str().size();
  const bool wrote = editor_->autosave();
  ::setrlimit(RLIMIT_FSIZE, &old);
  EXPECT_FALSE(wrote);
  const std::string said = log_.str().substr(start);
  EXPECT_NE(said.find("autosave: anim.autosave.json: cannot write: File too large; the old file is unchanged\n"),
            std::string::npos)
      << said;
  EXPECT_EQ(fs::file_size("anim.autosave.json"), before);
  for (const auto& e : fs::directory_iterator(".")) EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos);
  EXPECT_TRUE(editor_->autosave_due());  // it is tried again next time
  run("key n\n");                        // and the editor goes on
  EXPECT_EQ(editor_->keyframes().size(), 22u);
}

}  // namespace
}  // namespace kf::test
