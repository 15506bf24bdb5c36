#pragma once
// Graphics pipelines from the embedded SPIR-V: one vertex layout, dynamic viewport, depth on, back faces culled.
#include <vulkan/vulkan.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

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

// A shader module from SPIR-V embedded in the program (`bytes` of it).
OwnedShaderModule make_shader_module(const VulkanContext& ctx, const std::uint32_t* code, std::size_t bytes,
                                     const char* name);

// What a graphics pipeline here is made of beyond what all share (two stages, "main"; one viewport and scissor,
// both dynamic; one sample; one colour attachment, subpass 0).
struct PipelineStates {
  VkShaderModule vertex = VK_NULL_HANDLE, fragment = VK_NULL_HANDLE;
  VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  VkPipelineColorBlendAttachmentState blend{};
};
OwnedPipeline make_graphics_pipeline(const VulkanContext& ctx, const PipelineStates& states, VkPipelineLayout layout,
                                     VkRenderPass pass, const char* name);

// The robots' shapes (mesh.vert, engine/render/geometry.h's Vertex) or a scene of your own's meshes (skinned.vert,
// engine/scene/mesh_set.h's MeshVertex).
enum class ShaderProgram { diffuse, solid, pick, mesh_diffuse, mesh_solid, mesh_pick };
bool skinned_program(ShaderProgram program);

// The lit or the flat program of the robots' shapes or of a scene of your own's meshes (`f`: solid).
ShaderProgram shading_program(bool skinned, bool solid);
bool pick_program(ShaderProgram program);  // drawn into the id pass, writing one channel

// A pipeline as a key: the program (its vertex layout and shaders), triangles, a line list (the arcball) or a line
// strip (trails), blending by the source's alpha, the depth test and write (translucent ghosts test depth and
// write none; lines over the scene do neither).
struct PipelineKey {
  ShaderProgram program = ShaderProgram::diffuse;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  bool blend = false;
  bool depth_write = true;
  bool depth_test = true;  // false: drawn over everything drawn before it
  bool operator==(const PipelineKey&) const = default;
};
// Its debug name: "diffuse", "solid lines", "mesh_diffuse blend no-depth-write", ...
std::string pipeline_name(const PipelineKey& key);

// Pipelines looked up by key and built the first time one is asked for (so a frame that never draws a kind never
// pays for it), each shader module made once; all freed with the cache.
class PipelineCache {
 public:
  explicit PipelineCache(const VulkanContext& ctx) : ctx_(ctx) {}
  // The pipeline of `key`, for `pass` with `layout`: the caller's, which follow from the key's program.
  VkPipeline get(const PipelineKey& key, VkRenderPass pass, VkPipelineLayout layout);

 private:
  VkShaderModule vertex_module(bool skinned);
  VkShaderModule fragment_module(ShaderProgram program);
  OwnedPipeline build(const PipelineKey& key, VkRenderPass pass, VkPipelineLayout layout);

  const VulkanContext& ctx_;
  std::vector<std::pair<PipelineKey, OwnedPipeline>> pipelines_;  // a handful: looked up in order
  std::array<OwnedShaderModule, 2> vertex_modules_;               // mesh.vert, skinned.vert
  std::array<OwnedShaderModule, 6> fragment_modules_;             // by ShaderProgram
};

}  // namespace kf
