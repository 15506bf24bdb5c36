#include "engine/render/pipeline_builder.h"

#include <cstddef>
#include <cstdint>

#include "engine/render/geometry.h"
#include "engine/render/instances.h"
#include "engine/render/vk_check.h"
#include "engine/scene/mesh_set.h"
#include "shaders/diffuse_frag.spv.h"
#include "shaders/mesh_diffuse_frag.spv.h"
#include "shaders/mesh_pick_frag.spv.h"
#include "shaders/mesh_solid_frag.spv.h"
#include "shaders/mesh_vert.spv.h"
#include "shaders/pick_frag.spv.h"
#include "shaders/skinned_vert.spv.h"
#include "shaders/solid_frag.spv.h"

namespace kf {

namespace {

template <std::size_t N>
OwnedShaderModule make_module(const VulkanContext& ctx, const std::uint32_t (&code)[N], const char* name) {
  return make_shader_module(ctx, code, sizeof code, name);
}

OwnedShaderModule make_fragment_module(const VulkanContext& ctx, ShaderProgram program) {
  switch (program) {
    case ShaderProgram::diffuse: return make_module(ctx, kSpirv_diffuse_frag, "diffuse.frag");
    case ShaderProgram::solid: return make_module(ctx, kSpirv_solid_frag, "solid.frag");
    case ShaderProgram::pick: return make_module(ctx, kSpirv_pick_frag, "pick.frag");
    case ShaderProgram::mesh_diffuse: return make_module(ctx, kSpirv_mesh_diffuse_frag, "mesh_diffuse.frag");
    case ShaderProgram::mesh_solid: return make_module(ctx, kSpirv_mesh_solid_frag, "mesh_solid.frag");
    case ShaderProgram::mesh_pick: return make_module(ctx, kSpirv_mesh_pick_frag, "mesh_pick.frag");
  }
  throw VulkanError("unknown shader program", VK_ERROR_INITIALIZATION_FAILED);
}

VkResult create_graphics_pipeline(VkDevice device, const VkGraphicsPipelineCreateInfo* info,
                                  const VkAllocationCallbacks* allocator, VkPipeline* pipeline) {
  return vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, info, allocator, pipeline);
}

}  // namespace

OwnedShaderModule make_shader_module(const VulkanContext& ctx, const std::uint32_t* code, std::size_t bytes,
                                     const char* name) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = bytes;
  info.pCode = code;
  return create_owned<OwnedShaderModule>(ctx, vkCreateShaderModule, info, name);
}

OwnedPipeline make_graphics_pipeline(const VulkanContext& ctx, const PipelineStates& states, VkPipelineLayout layout,
                                     VkRenderPass pass, const char* name) {
  VkPipelineShaderStageCreateInfo stages[2]{};
  stages[0].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = states.vertex;
  stages[0].pName = "main";
  stages[1] = stages[0];
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = states.fragment;

  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = states.topology;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = 1;
  blend.pAttachments = &states.blend;
  const VkDynamicState dynamic_states[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = dynamic_states;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &states.vertex_input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &states.raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &states.depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = layout;
  info.renderPass = pass;
  info.subpass = 0;
  return create_owned<OwnedPipeline>(ctx, create_graphics_pipeline, info, name);
}

bool skinned_program(ShaderProgram program) {
  return program == ShaderProgram::mesh_diffuse || program == ShaderProgram::mesh_solid ||
         program == ShaderProgram::mesh_pick;
}

bool pick_program(ShaderProgram program) {
  return program == ShaderProgram::pick || program == ShaderProgram::mesh_pick;
}

ShaderProgram shading_program(bool skinned, bool solid) {
  if (skinned) return solid ? ShaderProgram::mesh_solid : ShaderProgram::mesh_diffuse;
  return solid ? ShaderProgram::solid : ShaderProgram::diffuse;
}

std::string pipeline_name(const PipelineKey& key) {
  static const char* const programs[] = {"diffuse", "solid", "pick", "mesh_diffuse", "mesh_solid", "mesh_pick"};
  std::string name = programs[static_cast<std::size_t>(key.program)];
  if (key.topology == VK_PRIMITIVE_TOPOLOGY_LINE_LIST) name += " lines";
  if (key.topology == VK_PRIMITIVE_TOPOLOGY_LINE_STRIP) name += " strips";
  if (key.blend) name += " blend";
  if (!key.depth_test) name += " no-depth-test";
  if (!key.depth_write) name += " no-depth-write";
  return name;
}

VkPipeline PipelineCache::get(const PipelineKey& key, VkRenderPass pass, VkPipelineLayout layout) {
  for (const auto& [k, pipeline] : pipelines_) {
    if (k == key) return pipeline.get();
  }
  OwnedPipeline made = build(key, pass, layout);
  pipelines_.emplace_back(key, std::move(made));
  return pipelines_.back().second.get();
}

VkShaderModule PipelineCache::vertex_module(bool skinned) {
  OwnedShaderModule& m = vertex_modules_[skinned ? 1 : 0];
  if (!m) {
    m = skinned ? make_module(ctx_, kSpirv_skinned_vert, "skinned.vert")
                : make_module(ctx_, kSpirv_mesh_vert, "mesh.vert");
  }
  return m.get();
}

VkShaderModule PipelineCache::fragment_module(ShaderProgram program) {
  OwnedShaderModule& m = fragment_modules_[static_cast<std::size_t>(program)];
  if (!m) m = make_fragment_module(ctx_, program);
  return m.get();
}

VkAttachmentDescription attachment_description(VkFormat format, VkAttachmentLoadOp load, VkImageLayout initial,
                                               VkImageLayout final_layout) {
  VkAttachmentDescription a{};
  a.format = format;
  a.samples = VK_SAMPLE_COUNT_1_BIT;
  a.loadOp = load;
  a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  a.initialLayout = initial;
  a.finalLayout = final_layout;
  return a;
}

VkSubpassDependency colour_writes_before_copy() {
  VkSubpassDependency d{};
  d.srcSubpass = 0;
  d.dstSubpass = VK_SUBPASS_EXTERNAL;
  d.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  d.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  d.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  d.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  return d;
}

OwnedRenderPass make_one_subpass_pass(const VulkanContext& ctx, const VkAttachmentDescription* attachments,
                                      std::uint32_t attachment_count, const VkSubpassDependency* dependencies,
                                      std::uint32_t dependency_count, const char* name) {
  const VkAttachmentReference colour_ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  const VkAttachmentReference depth_ref{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &colour_ref;
  subpass.pDepthStencilAttachment = attachment_count > 1 ? &depth_ref : nullptr;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = attachment_count;
  info.pAttachments = attachments;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = dependency_count;
  info.pDependencies = dependencies;
  return create_owned<OwnedRenderPass>(ctx, vkCreateRenderPass, info, name);
}

OwnedPipeline PipelineCache::build(const PipelineKey& options, VkRenderPass pass, VkPipelineLayout layout) {
  const ShaderProgram program = options.program;
  const bool skinned = skinned_program(program);
  PipelineStates st;
  st.vertex = vertex_module(skinned);
  st.fragment = fragment_module(program);

  // Binding 0: the shape's vertices; binding 1: each instance's matrices and colour (engine/render/instances.h).
  const VkVertexInputBindingDescription bindings[2] = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX},
                                                       {1, sizeof(ShapeInstance), VK_VERTEX_INPUT_RATE_INSTANCE}};
  const VkVertexInputAttributeDescription attributes[10] = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
      {2, 1, VK_FORMAT_R32G32B32A32_SFLOAT, 0},
      {3, 1, VK_FORMAT_R32G32B32A32_SFLOAT, 16},
      {4, 1, VK_FORMAT_R32G32B32A32_SFLOAT, 32},
      {5, 1, VK_FORMAT_R32G32B32A32_SFLOAT, 48},
      {6, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(ShapeInstance, normal_columns)},
      {7, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(ShapeInstance, normal_columns) + 16},
      {8, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(ShapeInstance, normal_columns) + 32},
      {9, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(ShapeInstance, colour)},
  };
  const VkVertexInputBindingDescription skinned_bindings[2] = {
      {0, sizeof(MeshVertex), VK_VERTEX_INPUT_RATE_VERTEX},
      {1, sizeof(MeshDrawInstance), VK_VERTEX_INPUT_RATE_INSTANCE}};
  const VkVertexInputAttributeDescription skinned_attributes[8] = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(MeshVertex, position)},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(MeshVertex, normal)},
      {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(MeshVertex, uv)},
      {3, 0, VK_FORMAT_R32G32B32A32_UINT, offsetof(MeshVertex, joints)},
      {4, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(MeshVertex, weights)},
      {5, 0, VK_FORMAT_R32_UINT, offsetof(MeshVertex, pick_joint)},
      {6, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(MeshDrawInstance, colour)},
      {7, 1, VK_FORMAT_R32G32B32A32_UINT, offsetof(MeshDrawInstance, bases)},
  };
  VkPipelineVertexInputStateCreateInfo& vertex_input = st.vertex_input;
  vertex_input.vertexBindingDescriptionCount = 2;
  vertex_input.pVertexBindingDescriptions = skinned ? skinned_bindings : bindings;
  vertex_input.vertexAttributeDescriptionCount = skinned ? 8 : 10;
  vertex_input.pVertexAttributeDescriptions = skinned ? skinned_attributes : attributes;

  st.topology = options.topology;

  VkPipelineRasterizationStateCreateInfo& raster = st.raster;
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_BACK_BIT;
  // Meshes are counter-clockwise seen from outside. Vulkan decides facing in framebuffer coordinates (y down),
  // and the projection's y flip mirrors the picture into them, so the two flips cancel: CCW stays front.
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;

  VkPipelineDepthStencilStateCreateInfo& depth = st.depth;
  depth.depthTestEnable = options.depth_test ? VK_TRUE : VK_FALSE;
  depth.depthWriteEnable = options.depth_write ? VK_TRUE : VK_FALSE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;

  VkPipelineColorBlendAttachmentState& blend_attachment = st.blend;
  blend_attachment.colorWriteMask = pick_program(program) ? VK_COLOR_COMPONENT_R_BIT
                                                          : VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                                                VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  if (options.blend) {  // colour over what is there by the source's alpha; the target's alpha stays
    blend_attachment.blendEnable = VK_TRUE;
    blend_attachment.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    blend_attachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend_attachment.colorBlendOp = VK_BLEND_OP_ADD;
    blend_attachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
    blend_attachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    blend_attachment.alphaBlendOp = VK_BLEND_OP_ADD;
  }
  return make_graphics_pipeline(ctx_, st, layout, pass, pipeline_name(options).c_str());
}

}  // namespace kf
