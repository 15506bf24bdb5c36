#pragma once
// Graphics pipelines from the embedded SPIR-V: one vertex layout, dynamic viewport, depth on, back faces culled.
#include <vulkan/vulkan.h>

#include <cstdint>

#include "engine/render/vk_handle.h"

namespace kf {

class VulkanContext;

// An attachment with one aspect: no multisampling, stencil unused, stored at the end of the pass.
VkAttachmentDescription attachment_description(VkFormat format, VkAttachmentLoadOp load, VkImageLayout initial,
                                               VkImageLayout final_layout);
// The dependency that lets a copy out of the colour target (a read-back or a blit) wait for the pass's writes.
VkSubpassDependency colour_writes_before_copy();
// A render pass of one subpass: attachment 0 is the colour target and attachment 1, when given, the depth one.
OwnedRenderPass make_one_subpass_pass(const VulkanContext& ctx, const VkAttachmentDescription* attachments,
                                      std::uint32_t attachment_count, const VkSubpassDependency* dependencies,
                                      std::uint32_t dependency_count, const char* name);

// The robots' shapes (mesh.vert, engine/render/geometry.h's Vertex) or a scene of your own's meshes (skinned.vert,
// engine/scene/mesh_set.h's MeshVertex).
enum class ShaderProgram { diffuse, solid, pick, mesh_diffuse, mesh_solid, mesh_pick };
bool skinned_program(ShaderProgram program);

// What differs between the pipelines: triangles (filled or as lines) or a line strip; blending by the source's
// alpha, and whether depth is written (translucent ghosts test depth and write none).
struct PipelineOptions {
  VkPolygonMode polygon_mode = VK_POLYGON_MODE_FILL;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  bool blend = false;
  bool depth_write = true;
  bool depth_test = true;  // false: drawn over everything drawn before it
};

class PipelineBuilder {
 public:
  PipelineBuilder(const VulkanContext& ctx, VkPipelineLayout layout) : ctx_(ctx), layout_(layout) {}
  OwnedPipeline build(VkRenderPass pass, ShaderProgram program, VkPolygonMode mode, const char* name) const {
    return build(pass, program, PipelineOptions{mode}, name);
  }
  OwnedPipeline build(VkRenderPass pass, ShaderProgram program, const PipelineOptions& options, const char* name) const;

 private:
  const VulkanContext& ctx_;
  VkPipelineLayout layout_;
};

}  // namespace kf
