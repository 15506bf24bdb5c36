#include "engine/render/resources.h"

#include <algorithm>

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

namespace {

// A 2D image of one level and layer, its layout undefined.
VkImageCreateInfo image_info(VkExtent2D extent, VkFormat format, VkImageUsageFlags usage, VkImageTiling tiling) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {extent.width, extent.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = tiling;
  info.usage = usage;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  return info;
}

OwnedImageView image_view(const VulkanContext& ctx, VkImage image, VkFormat format, VkImageAspectFlags aspect,
                          const std::string& name) {
  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = image;
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = format;
  view.subresourceRange = {aspect, 0, 1, 0, 1};
  return create_owned<OwnedImageView>(ctx, vkCreateImageView, view, (name + ".view").c_str());
}

}  // namespace

Image::Image(const VulkanContext& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
             VkImageAspectFlags aspect, const char* name)
    : format_(format), extent_(extent) {
  image_ =
      create_owned<OwnedImage>(ctx, vkCreateImage, image_info(extent, format, usage, VK_IMAGE_TILING_OPTIMAL), name);
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(ctx.device(), image_.get(), &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = ctx.find_memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  memory_ = create_owned<OwnedMemory>(ctx, vkAllocateMemory, alloc, (std::string(name) + ".memory").c_str());
  VK_CHECK(vkBindImageMemory(ctx.device(), image_.get(), memory_.get(), 0));
  view_ = image_view(ctx, image_.get(), format, aspect, name);
}

HostImage::HostImage(const VulkanContext& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                     const char* name)
    : ctx_(ctx), name_(name) {
  if (!ctx.imports_host_memory()) {
    throw VulkanError("the device cannot import host memory (VK_EXT_external_memory_host)",
                      VK_ERROR_EXTENSION_NOT_PRESENT);
  }
  VkExternalMemoryImageCreateInfo external{VK_STRUCTURE_TYPE_EXTERNAL_MEMORY_IMAGE_CREATE_INFO};
  external.handleTypes = VK_EXTERNAL_MEMORY_HANDLE_TYPE_HOST_ALLOCATION_BIT_EXT;
  VkImageCreateInfo info = image_info(extent, format, usage, VK_IMAGE_TILING_LINEAR);
  info.pNext = &external;
  image_.format_ = format;
  image_.extent_ = extent;
  image_.image_ = create_owned<OwnedImage>(ctx, vkCreateImage, info, name);
  vkGetImageMemoryRequirements(ctx.device(), image_.image_.get(), &requirements_);
  VkImageSubresource colour{VK_IMAGE_ASPECT_COLOR_BIT, 0, 0};
  VkSubresourceLayout layout{};
  vkGetImageSubresourceLayout(ctx.device(), image_.image_.get(), &colour, &layout);
  if (layout.offset != 0)
    throw VulkanError("a linear image that does not start its memory", VK_ERROR_FORMAT_NOT_SUPPORTED);
  row_pitch_ = layout.rowPitch;
  const VkDeviceSize align = std::max<VkDeviceSize>(ctx.host_pointer_alignment(), requirements_.alignment);
  bytes_ = (std::max(requirements_.size, row_pitch_ * extent.height) + align - 1) / align * align;
}

Image HostImage::bind(void* pointer) && {
  const std::uint32_t types = requirements_.memoryTypeBits & ctx_.host_pointer_memory_types(pointer);
  if (types == 0) throw VulkanError("no memory type can hold the host memory", VK_ERROR_INVALID_EXTERNAL_HANDLE);
  VkImportMemoryHostPointerInfoEXT import{VK_STRUCTURE_TYPE_IMPORT_MEMORY_HOST_POINTER_INFO_EXT};
  import.handleType = VK_EXTERNAL_MEMORY_HANDLE_TYPE_HOST_ALLOCATION_BIT_EXT;
  import.pHostPointer = pointer;
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.pNext = &import;
  alloc.allocationSize = bytes_;
  alloc.memoryTypeIndex = ctx_.find_memory_type(types, 0);
  image_.memory_ = create_owned<OwnedMemory>(ctx_, vkAllocateMemory, alloc, (name_ + ".memory").c_str());
  VK_CHECK(vkBindImageMemory(ctx_.device(), image_.image_.get(), image_.memory_.get(), 0));
  image_.view_ = image_view(ctx_, image_.image_.get(), image_.format_, VK_IMAGE_ASPECT_COLOR_BIT, name_);
  return std::move(image_);
}

}  // namespace kf
