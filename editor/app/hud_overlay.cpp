#include "editor/app/hud_overlay.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <stdexcept>

#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "editor/app/hud.h"
#include "engine/render/descriptors.h"
#include "engine/render/vk_check.h"

namespace kf {

namespace {

void check_imgui_result(VkResult r) {
  if (r != VK_SUCCESS) throw_vk_error("ImGui Vulkan backend", r, __FILE__, __LINE__);
}

OwnedDescriptorPool make_imgui_pool(const VulkanContext& ctx) {
  return make_descriptor_pool(ctx, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16, true, "hud_descriptors");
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

HudOverlay::HudOverlay(Submitter& submitter, GLFWwindow* window, std::uint32_t image_count, VkRenderPass scene_pass,
                       const WindowSizes* sizes)
    : ctx_(submitter.context()), submitter_(submitter), window_(window), sizes_(sizes), pool_(make_imgui_pool(ctx_)) {
  if (window_ && !sizes_) throw std::logic_error("HudOverlay: a window's HUD needs its sizes");
  imgui_ = std::make_unique<ImGuiSession>(ctx_, window, pool_.get(), scene_pass, image_count);
  panel_fill_ = std::make_unique<PanelFill>(ctx_, scene_pass);
  submitter.run([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); }, Submitter::Counts::upload);
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

HudOverlay::~HudOverlay() {
  submitter_.settle();  // the last frame that drew the HUD
  imgui_.reset();       // before the pool and pass it uses
}

void HudOverlay::set_min_image_count(std::uint32_t count) { ImGui_ImplVulkan_SetMinImageCount(std::max(2u, count)); }

void HudOverlay::pointer_moved(double x, double y) {
  pointer_x_ = x;
  pointer_y_ = y;
}

void HudOverlay::pointer_inside(bool inside) { pointer_inside_ = inside; }

void HudOverlay::pointer_pressed(int button) {
  if (button >= 0 && button < 5) pressed_[button] = true;
}

void HudOverlay::window_input() {
  // What ImGui_ImplGlfw_NewFrame does, from what the events said (the backend's callbacks still bring keys,
  // characters and the wheel): its display and framebuffer sizes, time, pointer and buttons (GLFW keeps their
  // state from its events: no question to the server). The pointer's shape is left alone.
  ImGuiIO& io = ImGui::GetIO();
  io.ConfigFlags |= ImGuiConfigFlags_NoMouseCursorChange;
  const WindowSizes& s = *sizes_;
  io.DisplaySize = ImVec2(static_cast<float>(s.width), static_cast<float>(s.height));
  if (s.width > 0 && s.height > 0) {
    io.DisplayFramebufferScale = ImVec2(static_cast<float>(s.framebuffer_width) / static_cast<float>(s.width),
                                        static_cast<float>(s.framebuffer_height) / static_cast<float>(s.height));
  }
  const double now = glfwGetTime();
  io.DeltaTime = time_ > 0.0 ? static_cast<float>(std::max(now - time_, 1e-6)) : 1.0f / 60.0f;
  time_ = now;
  io.MousePos = pointer_inside_ ? ImVec2(static_cast<float>(pointer_x_), static_cast<float>(pointer_y_))
                                : ImVec2(-FLT_MAX, -FLT_MAX);
  for (int i = 0; i < 5; ++i) {
    io.MouseDown[i] = pressed_[i] || glfwGetMouseButton(window_, i) == GLFW_PRESS;
    pressed_[i] = false;
  }
}

void HudOverlay::build(Editor& editor, VkExtent2D e) {
  ImGui_ImplVulkan_NewFrame();
  if (window_) {
    window_input();
  } else {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(e.width), static_cast<float>(e.height));
    io.DeltaTime = 1.0f / 60.0f;
  }
  if (!window_ && editor.help_visible()) {
    // The help panel sizes itself to its table, which Dear ImGui measures in a frame it does not show: a window
    // shows it a frame later, and a headless capture (one frame) builds that measuring frame first. Headless,
    // Dear ImGui has no mouse, so building a frame twice changes nothing else.
    ImGui::NewFrame();
    (void)draw_hud(editor, static_cast<int>(e.width), static_cast<int>(e.height));
    ImGui::EndFrame();
    ImGui_ImplVulkan_NewFrame();
  }
  ImGui::NewFrame();
  panel_ = draw_hud(editor, static_cast<int>(e.width), static_cast<int>(e.height));
  ImGui::Render();
}

void HudOverlay::record(VkCommandBuffer cmd) {
  const DebugLabel label(ctx_, cmd, "hud");
  // The status panel's fill first, where Dear ImGui would have drawn the window's background (before its text).
  ImDrawData* data = ImGui::GetDrawData();
  const auto fb_width = static_cast<int>(data->DisplaySize.x * data->FramebufferScale.x);
  const auto fb_height = static_cast<int>(data->DisplaySize.y * data->FramebufferScale.y);
  if (fb_width > 0 && fb_height > 0) {
    panel_fill_->record(cmd, panel_, data->DisplaySize.x, data->DisplaySize.y, static_cast<std::uint32_t>(fb_width),
                        static_cast<std::uint32_t>(fb_height));
  }
  ImGui_ImplVulkan_RenderDrawData(data, cmd);
}

}  // namespace kf
