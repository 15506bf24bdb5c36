#pragma once
// The window's swapchain: FIFO (vsync); the swapchain presenter copies (or blits) the offscreen frame, HUD
// included, into its images. It owns one "render finished" semaphore per image, which the present waits on.
#include <vulkan/vulkan.h>

#include <vector>

#include "engine/render/context.h"
#include "engine/render/vk_handle.h"

namespace kf {

class Swapchain {
 public:
  Swapchain(VulkanContext& ctx, VkSurfaceKHR surface);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // (Re)create for a framebuffer of this size; false when the surface is 0 x 0 (minimised).
  bool recreate(VkExtent2D wanted);

  VkSwapchainKHR handle() const { return swapchain_.get(); }
  VkExtent2D extent() const { return extent_; }
  std::uint32_t image_count() const { return static_cast<std::uint32_t>(images_.size()); }
  std::uint32_t min_image_count() const { return min_image_count_; }
  VkImage image(std::uint32_t i) const { return images_[i]; }
  VkSemaphore render_finished(std::uint32_t i) const { return render_finished_[i].get(); }
  VkFormat format() const { return surface_format_.format; }

 private:
  VulkanContext& ctx_;
  VkSurfaceKHR surface_;
  VkSurfaceFormatKHR surface_format_{};
  OwnedSwapchain swapchain_;
  VkExtent2D extent_{0, 0};
  std::uint32_t min_image_count_ = 2;
  std::vector<VkImage> images_;                  // the swapchain's own
  std::vector<OwnedSemaphore> render_finished_;  // one per image, kept across recreations
};

// The surface format to use: sRGB encoding where the surface offers it (so the blit from the sRGB offscreen image
// keeps the encoded values), otherwise the first one, always with the colour space that came with it.
VkSurfaceFormatKHR choose_surface_format(const std::vector<VkSurfaceFormatKHR>& offered);

}  // namespace kf
