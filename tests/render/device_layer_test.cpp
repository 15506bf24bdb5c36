// The device layer: constructors that fail part way leak nothing, objects carry debug names that validation
// messages quote, and the HUD's framebuffer follows the target it draws into.
#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "editor/app/hud_overlay.h"
#include "editor/app/swapchain.h"
#include "editor/editor.h"
#include "engine/render/context.h"
#include "engine/render/offscreen.h"
#include "engine/render/resources.h"
#include "engine/render/submitter.h"
#include "engine/render/vk_check.h"

namespace kf {
namespace {

struct Messages {
  std::vector<std::string> errors;
  std::vector<std::string> all;
};

ContextOptions validated(Messages& seen) {
  ContextOptions options;
  options.validate = true;
  options.on_message = [&seen](int severity, const char* text) {
    seen.all.emplace_back(text);
    if (severity == static_cast<int>(Severity::error)) seen.errors.emplace_back(text);
  };
  return options;
}

// Everything a headless capture with the HUD makes (`keyframer --headless --hud`), in the order it makes it.
struct HudCaptures {
  HudCaptures(VulkanContext& ctx, VkExtent2D extent)
      : rendering(ctx, extent),
        hud(rendering.submitter, nullptr, 2, rendering.renderer.colour_pass()),
        editor({}, quiet, &rendering.offscreen) {
    rendering.offscreen.set_capture_overlay([this](VkCommandBuffer cmd, const RenderTarget& target) {
      hud.build(editor, target.extent());
      hud.record(cmd);
    });
  }
  RgbaImage capture() { return rendering.offscreen.render(editor.frame_desc()); }

  HeadlessRendering rendering;
  HudOverlay hud;
  std::ostringstream quiet;
  Editor editor;
};

void build_everything(VulkanContext& ctx) {
  HudCaptures captures(ctx, {64, 48});
  EXPECT_EQ(captures.capture().width, 64);
}

// Fails the 1st, 2nd, ... creation in turn until everything is made; each failure must throw a VulkanError and
// leave nothing behind. The validation layer names every object still alive when the device goes ("has not been
// destroyed"), and under ASan LeakSanitizer sees host memory left behind.
TEST(DeviceLayer, AConstructorThatFailsAtAnyStepLeaksNothing) {
  Messages seen;
  int failures = 0;
  {
    VulkanContext ctx(validated(seen));
    for (long long n = 1;; ++n) {
      test_hooks::fail_creation_at(n);
      try {
        build_everything(ctx);
        break;  // the n-th creation is past the last: everything was made
      } catch (const VulkanError& e) {
        ++failures;
        // The hook fails creations as out of memory; the ImGui backend reports its own failure as a failed init.
        EXPECT_TRUE(e.result() == VK_ERROR_OUT_OF_DEVICE_MEMORY || e.result() == VK_ERROR_INITIALIZATION_FAILED)
            << e.what();
      }
      ASSERT_LT(n, 500) << "the hook never let construction finish";
    }
    test_hooks::fail_creation_at(0);
  }  // the device is destroyed here: a leaked child object is reported now
  EXPECT_GT(failures, 40) << "fewer creation steps than the renderer, target and HUD have";
  EXPECT_TRUE(seen.errors.empty()) << seen.errors.size() << " validation errors; the first: " << seen.errors.front();
}

// The same from the very first creation: the instance, the debug messenger and the device fail in turn too, and then
// everything after them. Each failure is one VulkanError naming what failed; whatever was made before it goes
// with its owner, so the validation layer (whose messages reach `seen` from the instance's own chain even before
// the messenger exists) names nothing left behind, and under ASan no host memory leaks.
TEST(DeviceLayer, AContextThatFailsAtAnyCreationLeaksNothing) {
  Messages seen;
  std::vector<std::string> failed;
  for (long long n = 1;; ++n) {
    test_hooks::fail_creation_at(n);
    try {
      VulkanContext ctx(validated(seen));
      build_everything(ctx);
      break;
    } catch (const VulkanError& e) {
      failed.emplace_back(e.what());
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
    ASSERT_LT(n, 500) << "the hook never let construction finish";
  }
  test_hooks::fail_creation_at(0);
  ASSERT_GT(failed.size(), 3u);
  EXPECT_NE(failed[0].find("creating the Vulkan instance failed"), std::string::npos) << failed[0];
  EXPECT_NE(failed[1].find("creating the debug messenger failed"), std::string::npos) << failed[1];
  EXPECT_NE(failed[2].find("creating the Vulkan device failed"), std::string::npos) << failed[2];
  EXPECT_TRUE(seen.errors.empty()) << seen.errors.size() << " validation errors; the first: " << seen.errors.front();
}

TEST(DeviceLayer, AValidationMessageNamesTheObject) {
  Messages seen;
  VulkanContext ctx(validated(seen));
  ASSERT_TRUE(ctx.debug_names());
  {
    HeadlessRendering rendering(ctx, {32, 32});
    const RenderTarget& target = rendering.offscreen.target();
    Buffer out(ctx, 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "test_readback");
    testing::internal::CaptureStderr();
    // Provoked: a copy out of the pick id image before anything put it in TRANSFER_SRC_OPTIMAL (it is still
    // UNDEFINED). Harmless to the driver, which keeps no layouts; the layer sees it at the submission.
    rendering.submitter.run([&](VkCommandBuffer cmd) {
      VkBufferImageCopy region{};
      region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      region.imageOffset = {0, 0, 0};
      region.imageExtent = {1, 1, 1};
      vkCmdCopyImageToBuffer(cmd, target.pick_ids().handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, out.handle(), 1,
                             &region);
    });
    testing::internal::GetCapturedStderr();
  }
  ASSERT_FALSE(seen.errors.empty());
  bool named = false;
  for (const auto& e : seen.errors) named = named || e.find("pick_ids") != std::string::npos;
  EXPECT_TRUE(named) << "no message names pick_ids; the first: " << seen.errors.front();
}

TEST(DeviceLayer, DebugNamesAreOffWithoutValidationOrACaptureTool) {
  if (debug_names_requested_by_environment()) GTEST_SKIP() << "a capture tool or KEYFRAMER_DEBUG_NAMES is set";
  ContextOptions options;
  VulkanContext ctx(options);
  EXPECT_FALSE(ctx.debug_names());
}

// A new target never reuses an old one's framebuffer, even where the driver hands out the same handle values
// again (resize A -> B -> A): the HUD keys its framebuffer on the target's serial.
TEST(DeviceLayer, TheHudFollowsTheTargetThroughResizes) {
  Messages seen;
  VulkanContext ctx(validated(seen));
  {
    HudCaptures captures(ctx, {64, 64});
    std::vector<std::uint64_t> serials;
    for (const VkExtent2D e : {VkExtent2D{64, 64}, VkExtent2D{96, 80}, VkExtent2D{64, 64}, VkExtent2D{96, 80}}) {
      captures.rendering.offscreen.resize(e);
      serials.push_back(captures.rendering.offscreen.target().serial());
      EXPECT_EQ(captures.capture().width, static_cast<int>(e.width));
    }
    EXPECT_NE(serials[1], serials[2]);
    EXPECT_NE(serials[0], serials[2]);
  }
  EXPECT_TRUE(seen.errors.empty()) << seen.errors.front();
}

// Resources retired through the submitter (engine/render/submitter.h) live until the submission that may use
// them has finished, then go: a buffer the frame being recorded writes is retired before the submit, kept while the
// frame runs, freed when its fence is waited for (the validation layer reports a buffer destroyed while a pending
// command buffer uses it); one retired between frames waits for the next submission; and the values written by
// the retired buffer's frame are there.
TEST(Submitter, ARetiredResourceLivesUntilItsSubmissionHasFinished) {
  Messages seen;
  {
    VulkanContext ctx(validated(seen));
    Submitter submitter(ctx);
    Buffer idle(ctx, 256, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "retired_between_frames");
    submitter.retire(std::move(idle));
    EXPECT_EQ(submitter.retired(), 1u);

    Buffer written(ctx, 256, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "retired_while_recording");
    Buffer kept(ctx, 256, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "kept");
    const VkCommandBuffer cmd = submitter.begin();
    EXPECT_EQ(submitter.retired(), 1u) << "begin() with nothing submitted freed what waits for a submission";
    vkCmdFillBuffer(cmd, written.handle(), 0, VK_WHOLE_SIZE, 0x01020304u);
    vkCmdFillBuffer(cmd, kept.handle(), 0, VK_WHOLE_SIZE, 0x05060708u);
    submitter.retire(std::move(written));
    submitter.submit();
    EXPECT_EQ(submitter.retired(), 2u) << "freed before the frame that uses it has finished";
    submitter.wait();
    EXPECT_EQ(submitter.retired(), 0u);
    EXPECT_EQ(*static_cast<const std::uint32_t*>(kept.mapped()), 0x05060708u);

    // Retired while recording the second frame: kept through that frame's submit, freed by the begin() that waits.
    Buffer second(ctx, 256, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "retired_in_second_frame");
    const VkCommandBuffer cmd2 = submitter.begin();
    vkCmdFillBuffer(cmd2, second.handle(), 0, VK_WHOLE_SIZE, 0u);
    submitter.retire(std::move(second));
    submitter.submit();
    EXPECT_EQ(submitter.retired(), 1u);
    (void)submitter.begin();
    EXPECT_EQ(submitter.retired(), 0u);
    submitter.submit();
    submitter.wait();
  }
  EXPECT_TRUE(seen.errors.empty()) << seen.errors.size() << " validation errors; the first: " << seen.errors.front();
}

TEST(Swapchain, AFallbackFormatKeepsItsOwnColourSpace) {
  const VkSurfaceFormatKHR hdr{VK_FORMAT_A2B10G10R10_UNORM_PACK32, VK_COLOR_SPACE_HDR10_ST2084_EXT};
  const VkSurfaceFormatKHR chosen = choose_surface_format({hdr});
  EXPECT_EQ(chosen.format, hdr.format);
  EXPECT_EQ(chosen.colorSpace, hdr.colorSpace);
  const VkSurfaceFormatKHR srgb{VK_FORMAT_B8G8R8A8_SRGB, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR};
  EXPECT_EQ(choose_surface_format({hdr, srgb}).format, VK_FORMAT_B8G8R8A8_SRGB);
}

}  // namespace
}  // namespace kf
