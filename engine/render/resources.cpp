#include "engine/render/resources.h"

#include <string>

#include "engine/render/context.h"
#include "engine/render/vk_check.h"

namespace kf {

Buffer::Buffer(const VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage, const char* name) : size_(size) {
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  buffer_ = create_owned<OwnedBuffer>(ctx, vkCreateBuffer, info, name);
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(ctx.device(), buffer_.get(), &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  // A buffer the device writes for the host to read (a read-back) wants cached memory: on a discrete GPU the
  // first host-visible type is usually write-combined, and reading it back is many times slower.
  const bool read_back = (usage & VK_BUFFER_USAGE_TRANSFER_DST_BIT) != 0;
  alloc.memoryTypeIndex = ctx.find_memory_type(
      req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
      read_back ? VK_MEMORY_PROPERTY_HOST_CACHED_BIT : 0);
  memory_ = create_owned<OwnedMemory>(ctx, vkAllocateMemory, alloc, (std::string(name) + ".memory").c_str());
  VK_CHECK(vkBindBufferMemory(ctx.device(), buffer_.get(), memory_.get(), 0));
  VK_CHECK(vkMapMemory(ctx.device(), memory_.get(), 0, VK_WHOLE_SIZE, 0, &mapped_));
}

Image::Image(const VulkanContext& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
             VkImageAspectFlags aspect, const char* name)
    : format_(format), extent_(extent) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {extent.width, extent.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  image_ = create_owned<OwnedImage>(ctx, vkCreateImage, info, name);
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(ctx.device(), image_.get(), &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = ctx.find_memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  memory_ = create_owned<OwnedMemory>(ctx, vkAllocateMemory, alloc, (std::string(name) + ".memory").c_str());
  VK_CHECK(vkBindImageMemory(ctx.device(), image_.get(), memory_.get(), 0));
  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = image_.get();
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = format;
  view.subresourceRange = {aspect, 0, 1, 0, 1};
  view_ = create_owned<OwnedImageView>(ctx, vkCreateImageView, view, (std::string(name) + ".view").c_str());
}

}  // namespace kf
