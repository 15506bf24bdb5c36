#pragma once
// A translucent rectangle drawn over the frame, in the HUD's coordinates: the status panel's fill. Dear ImGui would
// draw it as two textured triangles (its shader samples the font atlas's white texel for every pixel); this draws
// the same triangles with one colour and Dear ImGui's blending, so the pixels are the same and each costs less
// (the panel is a seventh of a 512 x 512 frame, and was most of what the HUD cost to draw).
#include <vulkan/vulkan.h>

#include <cstdint>

#include "engine/render/vk_handle.h"

namespace kf {

class VulkanContext;

struct PanelRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // in display pixels, top left to bottom right
  std::uint8_t rgba[4] = {0, 0, 0, 0};   // Dear ImGui's colour (its ImU32, byte by byte), alpha not premultiplied
};

class PanelFill {
 public:
  // For the colour pass the HUD draws in (Renderer::colour_pass()).
  PanelFill(const VulkanContext& ctx, VkRenderPass colour_pass);
  // The rectangle into the pass being recorded, for a display of `display_*` pixels shown in a framebuffer of
  // `framebuffer_*` (as Dear ImGui's draw data says them).
  void record(VkCommandBuffer cmd, const PanelRect& rect, float display_width, float display_height,
              std::uint32_t framebuffer_width, std::uint32_t framebuffer_height) const;

 private:
  OwnedPipelineLayout layout_;
  OwnedPipeline pipeline_;
};

}  // namespace kf
