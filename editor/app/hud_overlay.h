#pragma once
// The HUD drawn with Dear ImGui over the renderer's offscreen colour image: the window blits scene and HUD
// together, and a capture includes the same HUD when --hud asks for it. Works without a window too.
#include <vulkan/vulkan.h>

#include <cstdint>

#include "editor/editor.h"

struct GLFWwindow;

namespace kf {

class HudOverlay {
 public:
  // `window` may be null (headless): the HUD then takes the renderer's size and a fixed 1/60 s time step.
  HudOverlay(VulkanContext& ctx, Renderer& renderer, GLFWwindow* window, std::uint32_t image_count);
  ~HudOverlay();
  HudOverlay(const HudOverlay&) = delete;
  HudOverlay& operator=(const HudOverlay&) = delete;

  // This frame's HUD from the editor's state (status line, timeline, help).
  void build(Editor& editor);
  // Record it over the colour image, which is in TRANSFER_SRC_OPTIMAL before and after.
  void record(VkCommandBuffer cmd);
  void set_min_image_count(std::uint32_t count);

 private:
  void ensure_framebuffer();

  VulkanContext& ctx_;
  Renderer& renderer_;
  GLFWwindow* window_;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkRenderPass pass_ = VK_NULL_HANDLE;
  VkFramebuffer framebuffer_ = VK_NULL_HANDLE;
  VkImageView framebuffer_view_ = VK_NULL_HANDLE;  // the colour image view it was made for
  VkExtent2D framebuffer_extent_{0, 0};
};

}  // namespace kf
