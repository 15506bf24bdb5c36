#pragma once
// GPU buffers and images with their memory: each owns what it creates (through Owned), named for debugging.
#include <vulkan/vulkan.h>

#include <string>

#include "engine/render/vk_handle.h"

namespace kf {

class VulkanContext;

class Buffer {
 public:
  Buffer() = default;
  // Host-visible and coherent, mapped for its whole life.
  Buffer(const VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage, const char* name);

  VkBuffer handle() const { return buffer_.get(); }
  void* mapped() const { return mapped_; }
  VkDeviceSize size() const { return size_; }

 private:
  // Declared in this order so the buffer goes before its memory (freeing the memory unmaps it).
  OwnedMemory memory_;
  OwnedBuffer buffer_;
  void* mapped_ = nullptr;
  VkDeviceSize size_ = 0;
};

class Image {
 public:
  Image() = default;
  Image(const VulkanContext& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
        VkImageAspectFlags aspect, const char* name);

  VkImage handle() const { return image_.get(); }
  VkImageView view() const { return view_.get(); }
  VkFormat format() const { return format_; }
  VkExtent2D extent() const { return extent_; }

 private:
  friend class HostImage;
  OwnedMemory memory_;
  OwnedImage image_;
  OwnedImageView view_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{0, 0};
};

// A linear colour image whose memory the caller provides (VK_EXT_external_memory_host: an X server's shared
// segment, say), in two steps: made, so that the caller can size that memory from the image's layout; then bound
// to it. The caller keeps the memory mapped for as long as the image lives.
class HostImage {
 public:
  HostImage(const VulkanContext& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage, const char* name);

  VkDeviceSize row_pitch() const { return row_pitch_; }
  VkDeviceSize bytes() const { return bytes_; }  // what the memory must hold, a multiple of the import alignment
  // Imports `pointer` (aligned, bytes() long) as the image's memory. Throws VulkanError where the device refuses.
  Image bind(void* pointer) &&;

 private:
  const VulkanContext& ctx_;
  std::string name_;
  Image image_;
  VkMemoryRequirements requirements_{};
  VkDeviceSize row_pitch_ = 0;
  VkDeviceSize bytes_ = 0;
};

}  // namespace kf
