#include "editor/app/hud_overlay.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "editor/app/hud.h"
#include "engine/render/pipeline_builder.h"
#include "engine/render/vk_check.h"

namespace kf {

namespace {

void check_imgui_result(VkResult r) {
  if (r != VK_SUCCESS) throw_vk_error("ImGui Vulkan backend", r, __FILE__, __LINE__);
}

// Loads what the colour pass drew and draws the HUD over it; the image stays ready to be copied out.
VkRenderPass make_overlay_pass(VkDevice device, VkFormat format) {
  const VkAttachmentDescription a = attachment_description(format, VK_ATTACHMENT_LOAD_OP_LOAD,
                                                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  VkSubpassDependency deps[2]{};
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[0].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[1] = colour_writes_before_copy();
  return make_one_subpass_pass(device, &a, 1, deps, 2);
}

}  // namespace

HudOverlay::HudOverlay(VulkanContext& ctx, Renderer& renderer, GLFWwindow* window, std::uint32_t image_count)
    : ctx_(ctx), renderer_(renderer), window_(window) {
  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16};
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pool.maxSets = 16;
  pool.poolSizeCount = 1;
  pool.pPoolSizes = &size;
  VK_CHECK(vkCreateDescriptorPool(ctx.device(), &pool, nullptr, &pool_));
  pass_ = make_overlay_pass(ctx.device(), renderer.colour_format());

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  if (window_) ImGui_ImplGlfw_InitForVulkan(window_, true);  // chains to the callbacks installed before it
  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = ctx.instance();
  info.PhysicalDevice = ctx.physical_device();
  info.Device = ctx.device();
  info.QueueFamily = ctx.queue_family();
  info.Queue = ctx.queue();
  info.DescriptorPool = pool_;
  info.MinImageCount = std::max(2u, image_count);
  info.ImageCount = std::max(2u, image_count);
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = check_imgui_result;
  ImGui_ImplVulkan_Init(&info, pass_);
  ctx.submit_and_wait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

HudOverlay::~HudOverlay() {
  vkDeviceWaitIdle(ctx_.device());
  ImGui_ImplVulkan_Shutdown();
  if (window_) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  if (framebuffer_) vkDestroyFramebuffer(ctx_.device(), framebuffer_, nullptr);
  vkDestroyRenderPass(ctx_.device(), pass_, nullptr);
  vkDestroyDescriptorPool(ctx_.device(), pool_, nullptr);
}

void HudOverlay::set_min_image_count(std::uint32_t count) { ImGui_ImplVulkan_SetMinImageCount(std::max(2u, count)); }

void HudOverlay::build(Editor& editor) {
  const VkExtent2D e = renderer_.extent();
  ImGui_ImplVulkan_NewFrame();
  if (window_) {
    ImGui_ImplGlfw_NewFrame();
  } else {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(e.width), static_cast<float>(e.height));
    io.DeltaTime = 1.0f / 60.0f;
  }
  ImGui::NewFrame();
  draw_hud(editor, static_cast<int>(e.width), static_cast<int>(e.height));
  ImGui::Render();
}

void HudOverlay::ensure_framebuffer() {
  const VkExtent2D e = renderer_.extent();
  if (framebuffer_ && framebuffer_view_ == renderer_.colour_view() && framebuffer_extent_.width == e.width &&
      framebuffer_extent_.height == e.height) {
    return;
  }
  if (framebuffer_) vkDestroyFramebuffer(ctx_.device(), framebuffer_, nullptr);
  VkImageView view = renderer_.colour_view();
  VkFramebufferCreateInfo f{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  f.renderPass = pass_;
  f.attachmentCount = 1;
  f.pAttachments = &view;
  f.width = e.width;
  f.height = e.height;
  f.layers = 1;
  VK_CHECK(vkCreateFramebuffer(ctx_.device(), &f, nullptr, &framebuffer_));
  framebuffer_view_ = view;
  framebuffer_extent_ = e;
}

void HudOverlay::record(VkCommandBuffer cmd) {
  ensure_framebuffer();
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = pass_;
  begin.framebuffer = framebuffer_;
  begin.renderArea = {{0, 0}, renderer_.extent()};
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
  vkCmdEndRenderPass(cmd);
}

}  // namespace kf
