#pragma once
// The transfer helpers every path records: a layout transition, a blit between two colour images, a copy of an
// image region into a buffer that the host then reads.
#include <vulkan/vulkan.h>

namespace kf {

struct Transition {
  VkImageLayout from;
  VkImageLayout to;
  VkPipelineStageFlags src_stage;
  VkAccessFlags src_access;
  VkPipelineStageFlags dst_stage;
  VkAccessFlags dst_access;
};
void transition_image(VkCommandBuffer cmd, VkImage image, const Transition& t);

// The whole of `src` (TRANSFER_SRC_OPTIMAL) into `dst` (TRANSFER_DST_OPTIMAL), of the same extent.
void blit_image(VkCommandBuffer cmd, VkImage src, VkImage dst, VkExtent2D extent);

// The whole of `src` (TRANSFER_SRC_OPTIMAL) into `dst` (TRANSFER_DST_OPTIMAL), of the same extent and format: a
// plain copy, far cheaper than a blit on a software driver (lavapipe draws a blit through its rasterizer).
void copy_image(VkCommandBuffer cmd, VkImage src, VkImage dst, VkExtent2D extent);

// A region of a colour image (TRANSFER_SRC_OPTIMAL) into `buffer`, tightly packed, then made visible to the host.
void copy_image_to_host_buffer(VkCommandBuffer cmd, VkImage image, VkBuffer buffer, VkOffset2D offset,
                               VkExtent2D extent);

}  // namespace kf
