#pragma once
// How the window shows a frame. The frame (the scene, then the HUD) is recorded into the offscreen target; a
// presenter puts that target's colour on the screen. Two of them:
// - the Vulkan swapchain, for every device: the target is copied into the acquired image, which is presented;
// - X11 shared memory (MIT-SHM), for a CPU device (lavapipe) in an X11 window: the frame is rendered straight into
//   a shared segment imported as the colour image's memory (VK_EXT_external_memory_host), or, where the device
//   cannot import it, read back and copied into the segment; the X server reads it without a socket copy. Mesa 22.3's
//   software swapchain instead waits for each frame inside vkQueuePresentKHR and then sends the whole image through the
//   X socket (BENCHMARKS.md).
#include <vulkan/vulkan.h>

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "engine/render/context.h"
#include "engine/render/renderer.h"
#include "engine/render/submitter.h"

struct GLFWwindow;

namespace kf {

// --present: auto picks x11-shm for a CPU device in an X11 window whose server offers MIT-SHM, else swapchain.
enum class PresentMode { automatic, swapchain, x11_shm };
std::optional<PresentMode> present_mode_from_name(std::string_view name);
const char* present_mode_name(PresentMode mode);

// A presenter that cannot work here (no MIT-SHM, a remote display, a visual it cannot fill): the reason.
class PresenterUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class WindowPresenter {
 public:
  virtual ~WindowPresenter() = default;

  virtual PresentMode mode() const = 0;
  // The colour format a frame should be rendered in, so that presenting it converts nothing.
  virtual VkFormat frame_format() const = 0;
  virtual VkExtent2D extent() const = 0;
  // Follow the window's framebuffer size; false when there is nothing to show into yet (a 0 x 0 surface).
  virtual bool resize(VkExtent2D wanted) = 0;
  // For Dear ImGui's Vulkan backend.
  virtual std::uint32_t image_count() const = 0;
  virtual std::uint32_t min_image_count() const = 0;
  // Whether frames come out no faster than the display shows them (FIFO); if not, the window paces itself.
  virtual bool paced_by_display() const = 0;

  // Records a frame through the submitter and shows it: `record` draws into the target it is handed, `target` or
  // one of the presenter's own of the same size (x11-shm's, whose colour is memory the X server reads). Returns
  // false when the window must be resized before the next frame (an out-of-date or suboptimal swapchain).
  using RecordFrame = std::function<void(VkCommandBuffer, const RenderTarget&)>;
  virtual bool present(Submitter& submitter, const RenderTarget& target, const RecordFrame& record) = 0;
  // The renderer frames are drawn with, once it exists (it is made in the presenter's frame format).
  virtual void use_renderer(const Renderer&) {}
  // A presenter may show a frame while the next one renders (x11-shm does): this shows the last frame now.
  virtual void finish(Submitter& submitter) { submitter.wait(); }
};

// The presenter for this mode, window and device. automatic takes x11-shm for a CPU device unless a frame-capture
// tool is attached (`capture_tool`: RenderDoc and GFXReconstruct see frames only at vkQueuePresentKHR), and the
// swapchain where x11-shm cannot work. Throws PresenterUnavailable when the mode asked for by name cannot work.
std::unique_ptr<WindowPresenter> make_presenter(PresentMode mode, VulkanContext& ctx, GLFWwindow* window,
                                                bool capture_tool);

std::unique_ptr<WindowPresenter> make_swapchain_presenter(VulkanContext& ctx, GLFWwindow* window);
// Throws PresenterUnavailable with the reason when the window is not X11 or its server cannot share memory.
std::unique_ptr<WindowPresenter> make_x11_shm_presenter(VulkanContext& ctx, GLFWwindow* window);

}  // namespace kf
