#pragma once
// The FrameRenderer on Vulkan: one render target, its read-back buffers, and the Renderer and Submitter it
// records and submits with. Captures, screenshots, picking and batch renders go through it; the window
// records its frames into the same target (`target()`) and its presenter shows it.
#include <functional>

#include "engine/render/frame_renderer.h"
#include "engine/render/renderer.h"
#include "engine/render/submitter.h"

namespace kf {

class OffscreenRenderer final : public FrameRenderer {
 public:
  OffscreenRenderer(Renderer& renderer, Submitter& submitter, VkExtent2D extent);
  ~OffscreenRenderer() override;
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  RgbaImage render(const FrameDesc& frame) override;
  std::uint32_t pick(const FrameDesc& frame, int x, int y) override;
  void resize(int width, int height) override;
  ImageSize size() const override;
  ImageSize max_size() const override;

  void resize(VkExtent2D extent);
  VkExtent2D extent() const { return target_.extent(); }
  const RenderTarget& target() const { return target_; }
  // Recorded inside the colour pass of every render(), after the scene (captures and screenshots): the HUD with
  // --hud.
  void set_capture_overlay(std::function<void(VkCommandBuffer, const RenderTarget&)> overlay) {
    overlay_ = std::move(overlay);
  }

 private:
  Renderer& renderer_;
  Submitter& submitter_;
  RenderTarget target_;
  Buffer readback_;
  Buffer pick_readback_;
  std::function<void(VkCommandBuffer, const RenderTarget&)> overlay_;
};

// What a run without a window renders with, over one context: the submitter, the scene renderer and the
// offscreen target, made and destroyed in that order.
struct HeadlessRendering {
  HeadlessRendering(VulkanContext& ctx, VkExtent2D extent)
      : submitter(ctx), renderer(submitter), offscreen(renderer, submitter, extent) {}
  Submitter submitter;
  Renderer renderer;
  OffscreenRenderer offscreen;
};

}  // namespace kf
