#include "editor/app/window_app.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "editor/app/exit_status.h"
#include "editor/app/hud_overlay.h"
#include "editor/app/renderdoc_hook.h"
#include "editor/app/swapchain.h"
#include "editor/editor.h"
#include "editor/script_runner.h"
#include "engine/anim/playback_clock.h"
#include "engine/render/vk_check.h"

namespace kf {

namespace {

class WindowApp;
WindowApp* app_of(GLFWwindow* w) { return static_cast<WindowApp*>(glfwGetWindowUserPointer(w)); }

// Everything the window owns, set up as a list of named steps and torn down in reverse.
class WindowApp {
 public:
  explicit WindowApp(const WindowOptions& options) : options_(options) {}
  ~WindowApp() {
    shutdown();
    ctx_.reset();
  }
  int run();

  // GLFW callbacks land here.
  void on_char(unsigned int codepoint);
  void on_key(int key, int action, int mods);
  void on_mouse_button(int button, int action, int mods);
  void on_cursor(double x, double y);
  void on_close();

 private:
  struct FrameData {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkFence in_flight = VK_NULL_HANDLE;
    VkSemaphore image_available = VK_NULL_HANDLE;
  };

  void init_window();
  void init_vulkan();
  void init_editor();
  void init_hud();
  void init_frame_data();
  void install_callbacks();
  void shutdown();

  bool sync_size();          // false while minimised
  void advance_clock();
  void draw_frame();
  void wait_for_frame();
  void recreate_swapchain();

  int to_pixels_x(double x) const;
  int to_pixels_y(double y) const;

  WindowOptions options_;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<VulkanContext> ctx_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  std::unique_ptr<Swapchain> swapchain_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<Editor> editor_;
  std::unique_ptr<HudOverlay> hud_;
  FrameData frame_;
  std::vector<VkSemaphore> render_finished_;  // one per swapchain image
  RenderDocHook renderdoc_;
  bool swapchain_stale_ = false;
  std::chrono::steady_clock::time_point last_time_;
  long long fake_device_lost_after_ = -1;  // test hook, as the Renderer's
  long long frames_submitted_ = 0;
  double accumulator_ = 0.0;
};

void WindowApp::init_window() {
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  const std::string title = "Keyframer - " + options_.animation_path;
  window_ = glfwCreateWindow(options_.width, options_.height, title.c_str(), nullptr, nullptr);
  if (!window_) throw NoVulkanDevice("cannot create a window");
  glfwSetWindowUserPointer(window_, this);
}

void WindowApp::init_vulkan() {
  std::uint32_t n = 0;
  const char** required = glfwGetRequiredInstanceExtensions(&n);
  if (!required) {
    throw NoVulkanDevice(
        "GLFW finds no Vulkan window-system support; for software rendering install Debian's mesa-vulkan-drivers");
  }
  ContextOptions o;
  o.validate = options_.validate;
  o.device = options_.device;
  o.instance_extensions.assign(required, required + n);
  o.want_swapchain = true;
  ctx_ = std::make_unique<VulkanContext>(o);
  VK_CHECK(glfwCreateWindowSurface(ctx_->instance(), window_, nullptr, &surface_));
  swapchain_ = std::make_unique<Swapchain>(*ctx_, surface_);
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  swapchain_->recreate({static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)});
  const VkExtent2D e = swapchain_->extent();
  renderer_ = std::make_unique<Renderer>(*ctx_, e);
}

void WindowApp::init_editor() {
  EditorOptions o;
  o.animation_path = options_.animation_path;
  o.width = static_cast<int>(renderer_->extent().width);
  o.height = static_cast<int>(renderer_->extent().height);
  editor_ = std::make_unique<Editor>(o, std::cout, renderer_.get());
  if (options_.load) editor_->load_animation();
}

void WindowApp::init_hud() {
  hud_ = std::make_unique<HudOverlay>(*ctx_, *renderer_, window_, swapchain_->image_count());
  // --hud: captures and screenshots show the HUD too (built from the editor's state at that moment).
  if (options_.capture_hud) {
    renderer_->set_capture_overlay([this](VkCommandBuffer cmd) {
      hud_->build(*editor_);
      hud_->record(cmd);
    });
  }
}

void WindowApp::init_frame_data() {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = ctx_->command_pool();
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VK_CHECK(vkAllocateCommandBuffers(ctx_->device(), &alloc, &frame_.cmd));
  VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  fence.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VK_CHECK(vkCreateFence(ctx_->device(), &fence, nullptr, &frame_.in_flight));
  VkSemaphoreCreateInfo sem{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VK_CHECK(vkCreateSemaphore(ctx_->device(), &sem, nullptr, &frame_.image_available));
  render_finished_.resize(swapchain_->image_count());
  for (auto& s : render_finished_) VK_CHECK(vkCreateSemaphore(ctx_->device(), &sem, nullptr, &s));
}

void WindowApp::install_callbacks() {
  glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned int c) { app_of(w)->on_char(c); });
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
    app_of(w)->on_key(key, action, mods);
  });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
    app_of(w)->on_mouse_button(button, action, mods);
  });
  glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) { app_of(w)->on_cursor(x, y); });
  glfwSetWindowCloseCallback(window_, [](GLFWwindow* w) { app_of(w)->on_close(); });
}

void WindowApp::shutdown() {
  if (ctx_) vkDeviceWaitIdle(ctx_->device());
  if (renderer_) renderer_->set_capture_overlay({});
  hud_.reset();
  if (ctx_) {
    VkDevice d = ctx_->device();
    for (VkSemaphore s : render_finished_) vkDestroySemaphore(d, s, nullptr);
    render_finished_.clear();
    if (frame_.image_available) vkDestroySemaphore(d, frame_.image_available, nullptr);
    if (frame_.in_flight) vkDestroyFence(d, frame_.in_flight, nullptr);
    if (frame_.cmd) vkFreeCommandBuffers(d, ctx_->command_pool(), 1, &frame_.cmd);
    frame_ = {};
  }
  editor_.reset();
  renderer_.reset();
  swapchain_.reset();
  if (surface_) vkDestroySurfaceKHR(ctx_->instance(), surface_, nullptr);
  surface_ = VK_NULL_HANDLE;
  // The context stays until the destructor, so run() can still read its validation counts.
  if (window_) glfwDestroyWindow(window_);
  window_ = nullptr;
}

int WindowApp::to_pixels_x(double x) const {
  int ww = 1, wh = 1, fw = 1, fh = 1;
  glfwGetWindowSize(window_, &ww, &wh);
  glfwGetFramebufferSize(window_, &fw, &fh);
  return static_cast<int>(x * fw / std::max(ww, 1));
}

int WindowApp::to_pixels_y(double y) const {
  int ww = 1, wh = 1, fw = 1, fh = 1;
  glfwGetWindowSize(window_, &ww, &wh);
  glfwGetFramebufferSize(window_, &fw, &fh);
  return static_cast<int>(y * fh / std::max(wh, 1));
}

void WindowApp::on_char(unsigned int c) {
  // Printable keys come through here, so '>', '<' and '+' work on any keyboard layout. Space comes as a key.
  if (c > 32 && c < 127) editor_->key({std::string(1, static_cast<char>(c)), false, false});
}

void WindowApp::on_key(int key, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  const bool ctrl = mods & GLFW_MOD_CONTROL, shift = mods & GLFW_MOD_SHIFT;
  if (key == GLFW_KEY_SPACE && !ctrl) return editor_->key({"space", false, shift});
  if (key == GLFW_KEY_ESCAPE) return editor_->key({"esc", false, false});
  if (ctrl && key == GLFW_KEY_Z) return editor_->key({"z", true, shift});
  if (ctrl && key == GLFW_KEY_Y) return editor_->key({"y", true, false});
  if (key == GLFW_KEY_F12 && action == GLFW_PRESS) return editor_->print(renderdoc_.trigger());
}

void WindowApp::on_mouse_button(int button, int action, int mods) {
  MouseButton b;
  if (button == GLFW_MOUSE_BUTTON_LEFT) b = MouseButton::left;
  else if (button == GLFW_MOUSE_BUTTON_RIGHT) b = MouseButton::right;
  else if (button == GLFW_MOUSE_BUTTON_MIDDLE) b = MouseButton::middle;
  else return;
  double x = 0, y = 0;
  glfwGetCursorPos(window_, &x, &y);
  if (action == GLFW_PRESS) {
    if (ImGui::GetIO().WantCaptureMouse) return;  // a click on the HUD is the HUD's
    editor_->mouse_down(b, to_pixels_x(x), to_pixels_y(y), mods & GLFW_MOD_SHIFT);
  } else {
    editor_->mouse_up(b, to_pixels_x(x), to_pixels_y(y));
  }
}

void WindowApp::on_cursor(double x, double y) { editor_->mouse_move(to_pixels_x(x), to_pixels_y(y)); }

void WindowApp::on_close() {
  // Closing the window is Esc: with unsaved changes the first close only warns.
  editor_->key({"esc", false, false});
  glfwSetWindowShouldClose(window_, editor_->quit_requested() ? GLFW_TRUE : GLFW_FALSE);
}

bool WindowApp::sync_size() {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  if (w == 0 || h == 0) return false;  // minimised: a 0 x 0 surface; render nothing
  const VkExtent2D e = swapchain_->extent();
  if (swapchain_stale_ || e.width != static_cast<std::uint32_t>(w) || e.height != static_cast<std::uint32_t>(h)) {
    recreate_swapchain();
  }
  return true;
}

void WindowApp::recreate_swapchain() {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  if (!swapchain_->recreate({static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)})) return;
  swapchain_stale_ = false;
  const VkExtent2D e = swapchain_->extent();
  editor_->resize(static_cast<int>(e.width), static_cast<int>(e.height));
  hud_->set_min_image_count(swapchain_->min_image_count());
  VkSemaphoreCreateInfo sem{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  while (render_finished_.size() < swapchain_->image_count()) {
    VkSemaphore s;
    VK_CHECK(vkCreateSemaphore(ctx_->device(), &sem, nullptr, &s));
    render_finished_.push_back(s);
  }
}

void WindowApp::advance_clock() {
  // A fixed-step accumulator: whole steps of 1/60 s from wall time; the pose comes from the step count.
  const auto now = std::chrono::steady_clock::now();
  accumulator_ += std::chrono::duration<double>(now - last_time_).count();
  last_time_ = now;
  constexpr double step = 1.0 / PlaybackClock::kStepsPerSecond;
  int steps = 0;
  while (accumulator_ >= step && steps < 10) {
    accumulator_ -= step;
    ++steps;
  }
  if (steps == 10) accumulator_ = 0.0;  // far behind (a stall): drop the backlog rather than race
  if (steps > 0) editor_->tick(steps);
}

void WindowApp::wait_for_frame() {
  VK_CHECK(vkWaitForFences(ctx_->device(), 1, &frame_.in_flight, VK_TRUE, UINT64_MAX));
}

void WindowApp::draw_frame() {
  wait_for_frame();
  std::uint32_t index = 0;
  VkResult r = vkAcquireNextImageKHR(ctx_->device(), swapchain_->handle(), UINT64_MAX, frame_.image_available,
                                     VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {
    swapchain_stale_ = true;
    return;
  }
  if (r == VK_SUBOPTIMAL_KHR) swapchain_stale_ = true;  // still presentable: draw, then recreate
  else VK_CHECK(r);
  VK_CHECK(vkResetFences(ctx_->device(), 1, &frame_.in_flight));

  const VkExtent2D e = swapchain_->extent();
  if (options_.hud) hud_->build(*editor_);

  VkCommandBuffer cmd = frame_.cmd;
  VK_CHECK(vkResetCommandBuffer(cmd, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  renderer_->record_colour_pass(cmd, editor_->frame_desc());
  if (options_.hud) hud_->record(cmd);  // over the offscreen image, so the blit below carries both

  VkImage target = swapchain_->image(index);
  VkImageMemoryBarrier to_dst{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  to_dst.srcAccessMask = 0;
  to_dst.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  to_dst.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  to_dst.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  to_dst.srcQueueFamilyIndex = to_dst.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  to_dst.image = target;
  to_dst.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0,
                       nullptr, 1, &to_dst);
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.srcOffsets[1] = {static_cast<int>(e.width), static_cast<int>(e.height), 1};
  blit.dstSubresource = blit.srcSubresource;
  blit.dstOffsets[1] = blit.srcOffsets[1];
  vkCmdBlitImage(cmd, renderer_->colour_image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
  VkImageMemoryBarrier to_present = to_dst;
  to_present.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  to_present.dstAccessMask = 0;
  to_present.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  to_present.newLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0, 0, nullptr, 0,
                       nullptr, 1, &to_present);
  VK_CHECK(vkEndCommandBuffer(cmd));

  if (fake_device_lost_after_ >= 0 && frames_submitted_++ >= fake_device_lost_after_) {
    throw_vk_error("vkQueueSubmit (KEYFRAMER_FAKE_DEVICE_LOST_AFTER)", VK_ERROR_DEVICE_LOST, __FILE__, __LINE__);
  }
  const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.waitSemaphoreCount = 1;
  submit.pWaitSemaphores = &frame_.image_available;
  submit.pWaitDstStageMask = &wait_stage;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  submit.signalSemaphoreCount = 1;
  submit.pSignalSemaphores = &render_finished_[index];
  VK_CHECK(vkQueueSubmit(ctx_->queue(), 1, &submit, frame_.in_flight));

  VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &render_finished_[index];
  const VkSwapchainKHR sc = swapchain_->handle();
  present.swapchainCount = 1;
  present.pSwapchains = &sc;
  present.pImageIndices = &index;
  r = vkQueuePresentKHR(ctx_->queue(), &present);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) swapchain_stale_ = true;
  else VK_CHECK(r);
}

int WindowApp::run() {
  init_window();
  init_vulkan();
  init_editor();
  install_callbacks();
  init_hud();
  init_frame_data();
  last_time_ = std::chrono::steady_clock::now();
  if (const char* n = std::getenv("KEYFRAMER_FAKE_DEVICE_LOST_AFTER")) fake_device_lost_after_ = std::atoll(n);

  int status = kExitOk;
  try {
    if (!options_.script.empty()) {
      // Replay the script in the window: a frame presented after each line, then quit.
      ScriptRunner runner(*editor_, *renderer_, [this] {
        glfwPollEvents();
        if (sync_size()) draw_frame();
        wait_for_frame();
      });
      runner.set_renderdoc_capture([this] { return renderdoc_.trigger(); });
      try {
        runner.run_file(options_.script);
      } catch (const ScriptError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        status = kExitScript;
      }
    } else {
      while (!editor_->quit_requested() && !glfwWindowShouldClose(window_)) {
        glfwPollEvents();
        if (!sync_size()) {
          glfwWaitEvents();  // minimised: sleep until something happens
          last_time_ = std::chrono::steady_clock::now();
          continue;
        }
        advance_clock();
        draw_frame();
      }
    }
  } catch (const VulkanError& e) {
    if (e.result() != VK_ERROR_DEVICE_LOST) throw;
    std::fprintf(stderr, "keyframer: the Vulkan device was lost (%s); saving the keyframes and exiting\n", e.what());
    editor_->save_recovery();
    return kExitNoVulkan;
  }
  VK_CHECK(vkDeviceWaitIdle(ctx_->device()));
  shutdown();
  return report_validation(*ctx_, status);
}

}  // namespace

bool window_available() {
  if (!glfwInit()) return false;
  const bool ok = glfwVulkanSupported() == GLFW_TRUE;
  glfwTerminate();
  return ok;
}

int run_window(const WindowOptions& options) {
  if (!glfwInit()) {
    std::fprintf(stderr, "keyframer: cannot open a window (no display?); run headless with --headless --script SCRIPT\n");
    return kExitNoWindow;
  }
  int status;
  {
    WindowApp app(options);
    status = app.run();
  }
  glfwTerminate();
  return status;
}

}  // namespace kf
