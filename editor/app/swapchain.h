#pragma once
// The window's swapchain: FIFO (vsync); its images are blit targets for the offscreen frame (HUD included).
#include <vulkan/vulkan.h>

#include <vector>

#include "engine/render/context.h"

namespace kf {

class Swapchain {
 public:
  Swapchain(VulkanContext& ctx, VkSurfaceKHR surface);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // (Re)create for a framebuffer of this size; false when the surface is 0 x 0 (minimised).
  bool recreate(VkExtent2D wanted);

  VkSwapchainKHR handle() const { return swapchain_; }
  VkExtent2D extent() const { return extent_; }
  VkFormat format() const { return format_; }
  std::uint32_t image_count() const { return static_cast<std::uint32_t>(images_.size()); }
  std::uint32_t min_image_count() const { return min_image_count_; }
  VkImage image(std::uint32_t i) const { return images_[i]; }

 private:
  void destroy_images();

  VulkanContext& ctx_;
  VkSurfaceKHR surface_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{0, 0};
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  std::uint32_t min_image_count_ = 2;
  std::vector<VkImage> images_;
};

}  // namespace kf
