#include "engine/render/panel_fill.h"

#include "engine/render/context.h"
#include "engine/render/pipeline_builder.h"
#include "engine/render/vk_check.h"
#include "shaders/panel_frag.spv.h"
#include "shaders/panel_vert.spv.h"

namespace kf {

namespace {

struct PanelConstants {
  float scale[2], translate[2], rect[4], colour[4];
};

}  // namespace

PanelFill::PanelFill(const VulkanContext& ctx, VkRenderPass colour_pass) {
  const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(PanelConstants)};
  VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout.pushConstantRangeCount = 1;
  layout.pPushConstantRanges = &range;
  layout_ = create_owned<OwnedPipelineLayout>(ctx, vkCreatePipelineLayout, layout, "panel_layout");

  const OwnedShaderModule vert = make_shader_module(ctx, kSpirv_panel_vert, sizeof kSpirv_panel_vert, "panel.vert");
  const OwnedShaderModule frag = make_shader_module(ctx, kSpirv_panel_frag, sizeof kSpirv_panel_frag, "panel.frag");
  PipelineStates st;
  st.vertex = vert.get();
  st.fragment = frag.get();
  // As Dear ImGui's Vulkan backend draws: no vertex input (the corners come from the constants), no culling, no
  // depth, its blending (the colour by its alpha; the target's alpha as "over").
  st.raster.polygonMode = VK_POLYGON_MODE_FILL;
  st.raster.cullMode = VK_CULL_MODE_NONE;
  st.raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  st.raster.lineWidth = 1.0f;
  VkPipelineColorBlendAttachmentState& blend = st.blend;
  blend.blendEnable = VK_TRUE;
  blend.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
  blend.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
  blend.colorBlendOp = VK_BLEND_OP_ADD;
  blend.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
  blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
  blend.alphaBlendOp = VK_BLEND_OP_ADD;
  blend.colorWriteMask =
      VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  pipeline_ = make_graphics_pipeline(ctx, st, layout_.get(), colour_pass, "panel_fill");
}

void PanelFill::record(VkCommandBuffer cmd, const PanelRect& rect, float display_width, float display_height,
                       std::uint32_t framebuffer_width, std::uint32_t framebuffer_height) const {
  if (display_width <= 0.0f || display_height <= 0.0f || rect.rgba[3] == 0) return;
  PanelConstants c{};
  // Dear ImGui's Vulkan backend's scale and translate for a display at (0, 0): 2 / size, and -1 - 0 x scale = -1.
  c.scale[0] = 2.0f / display_width;
  c.scale[1] = 2.0f / display_height;
  c.translate[0] = c.translate[1] = -1.0f;
  c.rect[0] = rect.x0, c.rect[1] = rect.y0, c.rect[2] = rect.x1, c.rect[3] = rect.y1;
  for (int i = 0; i < 4; ++i) c.colour[i] = static_cast<float>(rect.rgba[i]) / 255.0f;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
  const VkViewport viewport{0.0f, 0.0f, static_cast<float>(framebuffer_width), static_cast<float>(framebuffer_height),
                            0.0f, 1.0f};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  const VkRect2D scissor{{0, 0}, {framebuffer_width, framebuffer_height}};
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof c, &c);
  vkCmdDraw(cmd, 6, 1, 0, 0);
}

}  // namespace kf
