#pragma once
// Shared by the Vulkan-touching tests: one validated context per test program, the editor harness over the real
// OffscreenRenderer, and a check that the test caused no validation error.
#include <gtest/gtest.h>

#include <memory>

#include "../unit/editor_harness.h"
#include "engine/render/context.h"
#include "engine/render/offscreen.h"

namespace kf::test {

class VulkanTest : public EditorHarness {
 public:
  static void SetUpTestSuite() {
    ContextOptions options;
    options.validate = true;  // always, in every test that touches Vulkan
    context_ = std::make_unique<VulkanContext>(options);
  }
  static void TearDownTestSuite() { context_.reset(); }

 protected:
  FrameRenderer& frame_renderer() override { return *renderer_; }

  void SetUp() override {
    EditorHarness::SetUp();
    errors_before_ = context_->message_count(Severity::error);
    rendering_ = std::make_unique<HeadlessRendering>(*context_, VkExtent2D{512, 512});
    renderer_ = &rendering_->offscreen;
  }
  void TearDown() override {
    EditorHarness::TearDown();
    renderer_ = nullptr;
    rendering_.reset();
    EXPECT_EQ(context_->message_count(Severity::error), errors_before_) << "Vulkan validation errors in this test";
  }

  static inline std::unique_ptr<VulkanContext> context_;
  std::unique_ptr<HeadlessRendering> rendering_;
  OffscreenRenderer* renderer_ = nullptr;
  std::uint64_t errors_before_ = 0;
};

}  // namespace kf::test
