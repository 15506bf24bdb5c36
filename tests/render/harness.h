#pragma once
// Shared by the Vulkan-touching tests: one validated context per test program, an editor and script runner per
// test, and a check that the test caused no validation error.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include "editor/editor.h"
#include "editor/script_runner.h"
#include "engine/anim/animation_file.h"
#include "engine/render/context.h"
#include "engine/render/offscreen.h"

namespace kf::test {

namespace fs = std::filesystem;

inline fs::path source_dir() { return KEYFRAMER_SOURCE_DIR; }
inline fs::path output_root() { return KEYFRAMER_TEST_OUTPUT_DIR; }

class VulkanTest : public ::testing::Test {
 public:
  static void SetUpTestSuite() {
    ContextOptions options;
    options.validate = true;  // always, in every test that touches Vulkan
    options.device = "auto";
    context_ = std::make_unique<VulkanContext>(options);
  }
  static void TearDownTestSuite() { context_.reset(); }

 protected:
  void SetUp() override {
    errors_before_ = context_->message_count(Severity::error);
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    out_dir_ = output_root() / (std::string(info->test_suite_name()) + "." + info->name());
    fs::remove_all(out_dir_);
    fs::create_directories(out_dir_);
    old_cwd_ = fs::current_path();
    fs::current_path(out_dir_);  // scripts write captures and poses relative to here
    rendering_ = std::make_unique<HeadlessRendering>(*context_, VkExtent2D{512, 512});
    renderer_ = &rendering_->offscreen;
  }
  void TearDown() override {
    editor_.reset();
    renderer_ = nullptr;
    rendering_.reset();
    fs::current_path(old_cwd_);
    EXPECT_EQ(context_->message_count(Severity::error), errors_before_) << "Vulkan validation errors in this test";
  }

  // A fresh editor over `animation` (a path relative to the test's output folder).
  Editor& make_editor(const std::string& animation = "animation.json", int width = 512, int height = 512) {
    EditorOptions o;
    o.animation_path = animation;
    o.width = width;
    o.height = height;
    renderer_->resize(width, height);
    log_.str("");
    editor_ = std::make_unique<Editor>(o, log_, renderer_);
    return *editor_;
  }

  // Runs script text through the current editor (made on first use); returns what the editor printed.
  std::string run(const std::string& script) {
    if (!editor_) make_editor();
    const auto start = log_.str().size();
    ScriptRunner runner(*editor_, *renderer_);
    runner.run_text(script, "test.kfs");
    return log_.str().substr(start);
  }

  Frame read_pose(const std::string& file) {
    const Animation a = read_animation_file((out_dir_ / file).string(), make_robot_scene().node_names());
    EXPECT_EQ(a.keyframes.size(), 1u);
    return a.keyframes.empty() ? Frame{} : a.keyframes[0];
  }

  void write_animation(const std::string& file, const std::vector<Frame>& frames, std::optional<int> s = {},
                       Interpolation mode = Interpolation::linear) {
    Animation a;
    a.keyframes = frames;
    a.steps_per_segment = s;
    a.interpolation = mode;
    write_animation_file((out_dir_ / file).string(), a, make_robot_scene().node_names());
  }

  static inline std::unique_ptr<VulkanContext> context_;
  std::unique_ptr<HeadlessRendering> rendering_;
  OffscreenRenderer* renderer_ = nullptr;
  std::unique_ptr<Editor> editor_;
  std::ostringstream log_;
  fs::path out_dir_;
  fs::path old_cwd_;
  std::uint64_t errors_before_ = 0;
};

}  // namespace kf::test
