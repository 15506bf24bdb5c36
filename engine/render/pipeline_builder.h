#pragma once
// Graphics pipelines from the embedded SPIR-V: one vertex layout, dynamic viewport, depth on, back faces culled.
#include <vulkan/vulkan.h>

#include <cstdint>

namespace kf {

// An attachment with one aspect: no multisampling, stencil unused, stored at the end of the pass.
VkAttachmentDescription attachment_description(VkFormat format, VkAttachmentLoadOp load, VkImageLayout initial,
                                               VkImageLayout final_layout);
// The dependency that lets a copy out of the colour target (a read-back or a blit) wait for the pass's writes.
VkSubpassDependency colour_writes_before_copy();
// A render pass of one subpass: attachment 0 is the colour target and attachment 1, when given, the depth one.
VkRenderPass make_one_subpass_pass(VkDevice device, const VkAttachmentDescription* attachments,
                                   std::uint32_t attachment_count, const VkSubpassDependency* dependencies,
                                   std::uint32_t dependency_count);

enum class ShaderProgram { diffuse, solid, pick };

class PipelineBuilder {
 public:
  PipelineBuilder(VkDevice device, VkPipelineLayout layout) : device_(device), layout_(layout) {}
  VkPipeline build(VkRenderPass pass, ShaderProgram program, VkPolygonMode mode) const;

 private:
  VkDevice device_;
  VkPipelineLayout layout_;
};

}  // namespace kf
