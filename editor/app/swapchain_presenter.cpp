// The Vulkan swapchain presenter, and the choice between the presenters.
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <utility>

#include "editor/app/presenter.h"
#include "editor/app/swapchain.h"
#include "engine/render/commands.h"
#include "engine/render/vk_check.h"

namespace kf {

std::optional<PresentMode> present_mode_from_name(std::string_view name) {
  if (name == "auto") return PresentMode::automatic;
  if (name == "swapchain") return PresentMode::swapchain;
  if (name == "x11-shm") return PresentMode::x11_shm;
  return std::nullopt;
}

const char* present_mode_name(PresentMode mode) {
  switch (mode) {
    case PresentMode::swapchain: return "swapchain";
    case PresentMode::x11_shm: return "x11-shm";
    case PresentMode::automatic: break;
  }
  return "auto";
}

namespace {

// The window's surface, through the fault hook, owned like every other handle.
OwnedSurface create_surface(VulkanContext& ctx, GLFWwindow* window) {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  checked_creation("the window surface",
                   [&] { return glfwCreateWindowSurface(ctx.instance(), window, nullptr, &surface); });
  return OwnedSurface(ctx.instance(), surface);
}

class SwapchainPresenter final : public WindowPresenter {
 public:
  SwapchainPresenter(VulkanContext& ctx, GLFWwindow* window)
      : ctx_(ctx), surface_(create_surface(ctx, window)), swapchain_(ctx, surface_.get()) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    swapchain_.recreate({static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)});
  }

  PresentMode mode() const override { return PresentMode::swapchain; }
  VkFormat frame_format() const override {
    // Render in the swapchain's own format where the renderer can, so a frame is copied into the swapchain image
    // rather than blitted (on lavapipe a blit is drawn through the rasterizer: about 2 ms a 512 x 512 frame).
    const VkFormat format = swapchain_.format();
    const bool same = format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_R8G8B8A8_SRGB;
    return same ? format : Renderer::kDefaultColourFormat;
  }
  VkExtent2D extent() const override { return swapchain_.extent(); }
  bool resize(VkExtent2D wanted) override { return swapchain_.recreate(wanted); }
  std::uint32_t image_count() const override { return swapchain_.image_count(); }
  std::uint32_t min_image_count() const override { return swapchain_.min_image_count(); }
  bool paced_by_display() const override { return true; }  // FIFO

  bool present(Submitter& submitter, const RenderTarget& target, const RecordFrame& record) override {
    submitter.wait();  // the frame's semaphore and command buffer are free again
    std::uint32_t index = 0;
    VkResult r = vkAcquireNextImageKHR(ctx_.device(), swapchain_.handle(), UINT64_MAX, submitter.image_available(),
                                       VK_NULL_HANDLE, &index);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) return false;
    bool fresh = true;
    if (r == VK_SUBOPTIMAL_KHR) fresh = false;  // still presentable: draw, then recreate
    else VK_CHECK(r);

    // A target of another size (a script's `size`) shows its top-left part.
    const VkExtent2D e{std::min(target.extent().width, swapchain_.extent().width),
                       std::min(target.extent().height, swapchain_.extent().height)};
    VkCommandBuffer cmd = submitter.begin();
    record(cmd, target);
    {
      const DebugLabel label(ctx_, cmd, "to the swapchain");
      VkImage image = swapchain_.image(index);
      transition_image(cmd, image,
                       {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                        0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT});
      if (target.colour().format() == swapchain_.format()) {
        copy_image(cmd, target.colour().handle(), image, e);
      } else {
        blit_image(cmd, target.colour().handle(), image, e);
      }
      transition_image(
          cmd, image,
          {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_TRANSFER_BIT,
           VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0});
    }
    const VkSemaphore finished = swapchain_.render_finished(index);
    submitter.submit({submitter.image_available(), VK_PIPELINE_STAGE_TRANSFER_BIT, finished});

    r = submitter.present(swapchain_.handle(), index, finished);
    if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) return false;
    VK_CHECK(r);
    return fresh;
  }

 private:
  VulkanContext& ctx_;
  OwnedSurface surface_;
  Swapchain swapchain_;  // after the surface: it goes first
};

}  // namespace

std::unique_ptr<WindowPresenter> make_swapchain_presenter(VulkanContext& ctx, GLFWwindow* window) {
  return std::make_unique<SwapchainPresenter>(ctx, window);
}

std::unique_ptr<WindowPresenter> make_presenter(PresentMode mode, VulkanContext& ctx, GLFWwindow* window,
                                                bool capture_tool) {
  if (mode == PresentMode::swapchain) return make_swapchain_presenter(ctx, window);
  if (mode == PresentMode::x11_shm) return make_x11_shm_presenter(ctx, window);
  // auto: shared memory only where the frame is on the host anyway (a CPU device), no capture tool waits for
  // presents, and the server takes it.
  if (ctx.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU && !capture_tool) {
    try {
      return make_x11_shm_presenter(ctx, window);
    } catch (const PresenterUnavailable&) {
      // not X11, or no MIT-SHM here: the swapchain works everywhere
    }
  }
  return make_swapchain_presenter(ctx, window);
}

}  // namespace kf
