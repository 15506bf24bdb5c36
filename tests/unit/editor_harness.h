#pragma once
// An editor and a script runner per test, over any FrameRenderer: the unit tests give it a fake (the editor's
// rules need no device), the Vulkan tests the real OffscreenRenderer. Scripts run in a fresh output folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include "editor/editor.h"
#include "editor/script_runner.h"
#include "engine/anim/animation_file.h"
#include "engine/render/frame_renderer.h"

namespace kf::test {

namespace fs = std::filesystem;

inline fs::path source_dir() { return KEYFRAMER_SOURCE_DIR; }
inline fs::path output_root() { return KEYFRAMER_TEST_OUTPUT_DIR; }

// Renders a flat image of the current size, and picks whatever the test says the next click lands on.
class FakeRenderer final : public FrameRenderer {
 public:
  RgbaImage render(const FrameDesc& frame) override {
    ++renders;
    last_frame = frame;
    RgbaImage image;
    image.width = size_.width;
    image.height = size_.height;
    image.pixels.assign(static_cast<std::size_t>(size_.width) * static_cast<std::size_t>(size_.height) * 4, 128);
    return image;
  }
  std::uint32_t pick(const FrameDesc&, int x, int y) override {
    picks.push_back({x, y});
    return next_pick;
  }
  void resize(int width, int height) override { size_ = {width, height}; }
  ImageSize size() const override { return size_; }
  ImageSize max_size() const override { return {16384, 16384}; }

  std::uint32_t next_pick = 0;
  int renders = 0;
  FrameDesc last_frame;
  std::vector<std::pair<int, int>> picks;

 private:
  ImageSize size_{512, 512};
};

// The pick id the real id pass gives the shape under RBT node `name` (ids follow the draw list's order), for a
// FakeRenderer's next pick.
inline std::uint32_t pick_id_of(const std::string& name) {
  const Scene scene = make_robot_scene();  // alive while its draw list's owners are read
  for (const DrawItem& item : collect_draw_list(scene.root)) {
    if (item.owner && item.owner->name() == name) return item.pick_id;
  }
  return 0;
}

class EditorHarness : public ::testing::Test {
 protected:
  virtual FrameRenderer& frame_renderer() = 0;

  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    out_dir_ = output_root() / (std::string(info->test_suite_name()) + "." + info->name());
    fs::remove_all(out_dir_);
    fs::create_directories(out_dir_);
    old_cwd_ = fs::current_path();
    fs::current_path(out_dir_);  // scripts write captures and poses relative to here
  }
  void TearDown() override {
    editor_.reset();
    fs::current_path(old_cwd_);
  }

  // A fresh editor over `animation` (a path relative to the test's output folder).
  // `scene`: a scene of your own's glTF file ("": the robots).
  Editor& make_editor(const std::string& animation = "animation.json", int width = 512, int height = 512,
                      const std::string& scene = "") {
    EditorOptions o;
    o.animation_path = animation;
    o.scene_path = scene;
    o.width = width;
    o.height = height;
    frame_renderer().resize(width, height);
    log_.str("");
    editor_ = std::make_unique<Editor>(o, log_, &frame_renderer());
    return *editor_;
  }

  // Runs script text through the current editor (made on first use); returns what the editor printed.
  std::string run(const std::string& script) {
    if (!editor_) make_editor();
    const auto start = log_.str().size();
    ScriptRunner runner(*editor_, frame_renderer());
    runner.run_text(script, "test.kfs");
    return log_.str().substr(start);
  }

  Frame read_pose(const std::string& file) {
    const Animation a = read_animation_file((out_dir_ / file).string(), make_robot_scene().node_names());
    EXPECT_EQ(a.keyframes.size(), 1u);
    return a.keyframes.empty() ? Frame{} : a.keyframes[0].frame();
  }

  void write_animation(const std::string& file, const std::vector<Frame>& frames, std::optional<int> s = {},
                       Interpolation mode = Interpolation::linear, std::vector<KeyTiming> timing = {}) {
    Animation a;
    a.keyframes = keyframes_of(frames);
    a.steps_per_segment = s;
    a.interpolation = mode;
    a.timing = std::move(timing);
    write_animation_file((out_dir_ / file).string(), a, make_robot_scene().node_names());
  }

  std::unique_ptr<Editor> editor_;
  std::ostringstream log_;
  fs::path out_dir_;
  fs::path old_cwd_;
};

// The editor over the fake renderer.
class EditorRulesTest : public EditorHarness {
 protected:
  FrameRenderer& frame_renderer() override { return fake_; }
  FakeRenderer fake_;
};

}  // namespace kf::test
