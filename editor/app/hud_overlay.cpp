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
OwnedRenderPass make_overlay_pass(const VulkanContext& ctx, VkFormat format) {
  const VkAttachmentDescription a = attachment_description(
      format, VK_ATTACHMENT_LOAD_OP_LOAD, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  VkSubpassDependency deps[2]{};
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[0].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[1] = colour_writes_before_copy();
  return make_one_subpass_pass(ctx, &a, 1, deps, 2, "hud_pass");
}

OwnedDescriptorPool make_imgui_pool(const VulkanContext& ctx) {
  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16};
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pool.maxSets = 16;
  pool.poolSizeCount = 1;
  pool.pPoolSizes = &size;
  return create_owned<OwnedDescriptorPool>(ctx, vkCreateDescriptorPool, pool, "hud_descriptors");
}

}  // namespace

HudOverlay::ImGuiSession::ImGuiSession(const VulkanContext& ctx, GLFWwindow* w, VkDescriptorPool pool,
                                       VkRenderPass pass, std::uint32_t image_count)
    : window(w) {
  try {
    start(ctx, pool, pass, image_count);
  } catch (...) {
    shut_down();  // a constructor that throws gets no destructor call
    throw;
  }
}

void HudOverlay::ImGuiSession::start(const VulkanContext& ctx, VkDescriptorPool pool, VkRenderPass pass,
                                     std::uint32_t image_count) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  stage = 1;
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  if (window) ImGui_ImplGlfw_InitForVulkan(window, true);  // chains to the callbacks installed before it
  stage = 2;
  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = ctx.instance();
  info.PhysicalDevice = ctx.physical_device();
  info.Device = ctx.device();
  info.QueueFamily = ctx.queue_family();
  info.Queue = ctx.queue();
  info.DescriptorPool = pool;
  info.MinImageCount = std::max(2u, image_count);
  info.ImageCount = std::max(2u, image_count);
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = check_imgui_result;
  if (creation_should_fail() || !ImGui_ImplVulkan_Init(&info, pass)) {
    throw_vk_error("ImGui_ImplVulkan_Init", VK_ERROR_INITIALIZATION_FAILED, __FILE__, __LINE__);
  }
  stage = 3;
}

HudOverlay::ImGuiSession::~ImGuiSession() { shut_down(); }

void HudOverlay::ImGuiSession::shut_down() {
  if (stage >= 3) ImGui_ImplVulkan_Shutdown();
  if (stage >= 2 && window) ImGui_ImplGlfw_Shutdown();
  if (stage >= 1) ImGui::DestroyContext();
  stage = 0;
}

HudOverlay::HudOverlay(Submitter& submitter, GLFWwindow* window, std::uint32_t image_count, VkFormat colour_format)
    : ctx_(submitter.context()),
      window_(window),
      pool_(make_imgui_pool(ctx_)),
      pass_(make_overlay_pass(ctx_, colour_format)) {
  imgui_ = std::make_unique<ImGuiSession>(ctx_, window, pool_.get(), pass_.get(), image_count);
  submitter.run([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); }, Submitter::Counts::upload);
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

HudOverlay::~HudOverlay() {
  vkDeviceWaitIdle(ctx_.device());
  imgui_.reset();  // before the pool and pass it uses
}

void HudOverlay::set_min_image_count(std::uint32_t count) { ImGui_ImplVulkan_SetMinImageCount(std::max(2u, count)); }

void HudOverlay::build(Editor& editor, VkExtent2D e) {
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

void HudOverlay::ensure_framebuffer(const RenderTarget& target) {
  // Keyed on the target's serial, never on handle values: a new target may reuse an old one's handles.
  if (framebuffer_ && framebuffer_target_ == target.serial()) return;
  framebuffer_.reset();
  VkImageView view = target.colour().view();
  VkFramebufferCreateInfo f{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  f.renderPass = pass_.get();
  f.attachmentCount = 1;
  f.pAttachments = &view;
  f.width = target.extent().width;
  f.height = target.extent().height;
  f.layers = 1;
  framebuffer_ = create_owned<OwnedFramebuffer>(ctx_, vkCreateFramebuffer, f, "hud_framebuffer");
  framebuffer_target_ = target.serial();
}

void HudOverlay::record(VkCommandBuffer cmd, const RenderTarget& target) {
  ensure_framebuffer(target);
  const DebugLabel label(ctx_, cmd, "hud pass");
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = pass_.get();
  begin.framebuffer = framebuffer_.get();
  begin.renderArea = {{0, 0}, target.extent()};
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
  vkCmdEndRenderPass(cmd);
}

}  // namespace kf
