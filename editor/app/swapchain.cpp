#include "editor/app/swapchain.h"

#include <algorithm>
#include <string>

#include "engine/render/vk_check.h"

namespace kf {

VkSurfaceFormatKHR choose_surface_format(const std::vector<VkSurfaceFormatKHR>& offered) {
  for (const auto& f : offered) {
    if ((f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) &&
        f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
      return f;
    }
  }
  return offered.at(0);
}

Swapchain::Swapchain(VulkanContext& ctx, VkSurfaceKHR surface) : ctx_(ctx), surface_(surface) {
  VkBool32 present = VK_FALSE;
  VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physical_device(), ctx.queue_family(), surface, &present));
  if (!present) throw NoVulkanDevice(ctx.device_name() + " cannot present to this window");
  std::uint32_t n = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical_device(), surface, &n, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(n);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical_device(), surface, &n, formats.data()));
  if (formats.empty()) throw NoVulkanDevice(ctx.device_name() + " offers no format for this window");
  surface_format_ = choose_surface_format(formats);
}

// Its owner waits for the device first (WindowApp::shutdown): a presented image may still be in use.
Swapchain::~Swapchain() = default;

bool Swapchain::recreate(VkExtent2D wanted) {
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physical_device(), surface_, &caps));
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == 0xFFFFFFFFu) {
    extent.width = std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (extent.width == 0 || extent.height == 0) return false;
  VK_CHECK(ctx_.wait_idle());

  min_image_count_ = std::max(2u, caps.minImageCount);
  std::uint32_t count = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface_;
  info.minImageCount = count;
  info.imageFormat = surface_format_.format;
  info.imageColorSpace = surface_format_.colorSpace;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // vsync; always supported
  info.clipped = VK_TRUE;
  info.oldSwapchain = swapchain_.get();
  swapchain_ = create_owned<OwnedSwapchain>(ctx_, vkCreateSwapchainKHR, info, "swapchain");  // the old one goes
  extent_ = extent;

  std::uint32_t n = 0;
  VK_CHECK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain_.get(), &n, nullptr));
  images_.resize(n);
  VK_CHECK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain_.get(), &n, images_.data()));
  for (std::uint32_t i = 0; i < n; ++i) {
    set_debug_name(ctx_, images_[i], ("swapchain_image_" + std::to_string(i)).c_str());
  }
  VkSemaphoreCreateInfo sem{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  while (render_finished_.size() < n) {
    const std::string name = "render_finished_" + std::to_string(render_finished_.size());
    render_finished_.push_back(create_owned<OwnedSemaphore>(ctx_, vkCreateSemaphore, sem, name.c_str()));
  }
  return true;
}

}  // namespace kf
