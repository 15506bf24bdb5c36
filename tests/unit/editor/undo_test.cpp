// Undo by deltas (docs/architecture.md, "The editor"): random edits, then undo and redo through every state.
#include <random>

#include "editor_harness.h"
#include "tagged_frames.h"

namespace kf::test {
namespace {

// ---- undo by deltas ----

struct EditorState {
  std::vector<Frame> frames;
  std::optional<std::size_t> current;
  Frame scene;
  bool dirty;
  Interpolation interpolation;
  bool operator==(const EditorState&) const = default;
};

EditorState state_of(const Editor& e) {
  return {e.keyframes().snapshot(), e.keyframes().current_index(), e.scene_frame(), e.unsaved_changes(),
          e.interpolation()};
}

// Random edits, each state recorded; then undo all the way back and redo all the way forward: every state is
// met again exactly (the undo steps keep only what changed, and give back what whole copies gave).
TEST_F(EditorScriptTest, UndoAndRedoRetraceEveryStateExactly) {
  write_animation("animation.json", tagged_frames(5));
  const char* actions[] = {"key n",
                           "key u",
                           "key d",
                           "key >",
                           "key <",
                           "key space",
                           "key c",
                           "drag right 100 100 140 120",
                           "drag left 200 200 260 180",
                           "key i"};
  std::mt19937_64 rng(7);
  for (int round = 0; round < 4; ++round) {
    make_editor();
    std::vector<EditorState> states{state_of(*editor_)};
    for (int i = 0; i < 60; ++i) {
      const std::string line = actions[rng() % std::size(actions)];
      const std::size_t steps_before = editor_->undo_depth();
      run(line + "\n");
      if (editor_->undo_depth() != steps_before) states.push_back(state_of(*editor_));
    }
    ASSERT_GT(states.size(), 20u);
    for (std::size_t k = states.size() - 1; k > 0; --k) {
      run("key ctrl+z\n");
      ASSERT_TRUE(state_of(*editor_) == states[k - 1]) << "round " << round << ", undo back to state " << k - 1;
    }
    EXPECT_NE(run("key ctrl+z\n").find("nothing to undo"), std::string::npos);
    for (std::size_t k = 1; k < states.size(); ++k) {
      run("key ctrl+y\n");
      ASSERT_TRUE(state_of(*editor_) == states[k]) << "round " << round << ", redo to state " << k;
    }
  }
}

}  // namespace
}  // namespace kf::test
