#include "engine/render/renderer.h"

#include <atomic>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>
#include <string>

#include "engine/render/geometry.h"
#include "engine/render/pipeline_builder.h"
#include "engine/render/vk_check.h"

namespace kf {

namespace {

constexpr VkFormat kPickFormat = VK_FORMAT_R32_UINT;

struct FrameUniforms {
  glm::mat4 projection;
  glm::vec4 light1;
  glm::vec4 light2;
};

struct DrawConstants {
  glm::mat4 model_view;
  glm::vec4 normal_columns[3];
  glm::vec4 colour;
};
static_assert(sizeof(DrawConstants) == 128, "push constants must fit the guaranteed 128 bytes");

DrawConstants draw_constants(const glm::dmat4& view, const glm::dmat4& model, const glm::dvec3& colour,
                             double alpha = 1.0) {
  const glm::dmat4 mv = view * model;
  const glm::dmat3 normal = glm::inverseTranspose(glm::dmat3(mv));
  DrawConstants c{};
  c.model_view = glm::mat4(mv);
  for (int i = 0; i < 3; ++i) c.normal_columns[i] = glm::vec4(glm::vec3(normal[i]), 0.0f);
  c.colour = glm::vec4(glm::vec3(colour), static_cast<float>(alpha));
  return c;
}

OwnedRenderPass make_render_pass(const VulkanContext& ctx, VkFormat colour, VkFormat depth, const char* name) {
  VkAttachmentDescription attachments[2] = {
      attachment_description(colour, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_IMAGE_LAYOUT_UNDEFINED,
                             VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL),
      attachment_description(depth, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_IMAGE_LAYOUT_UNDEFINED,
                             VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL),
  };
  attachments[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;

  VkSubpassDependency deps[2]{};
  // The previous frame's copy out of the colour image and its depth writes finish before this frame writes.
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  deps[0].srcAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                         VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                          VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  deps[1] = colour_writes_before_copy();
  return make_one_subpass_pass(ctx, attachments, 2, deps, 2, name);
}

std::uint64_t next_target_serial() {
  static std::atomic<std::uint64_t> serial{0};
  return ++serial;
}

}  // namespace

Renderer::Renderer(VulkanContext& ctx, VkFormat colour_format) : ctx_(ctx), colour_format_(colour_format) {
  if (colour_format != VK_FORMAT_R8G8B8A8_SRGB && colour_format != VK_FORMAT_B8G8R8A8_SRGB) {
    throw VulkanError("the renderer draws into R8G8B8A8_SRGB or B8G8R8A8_SRGB only", VK_ERROR_FORMAT_NOT_SUPPORTED);
  }
  init_meshes();
  init_descriptors();
  init_render_passes();
  init_pipelines();
}

Renderer::~Renderer() { (void)ctx_.wait_idle(); }

void Renderer::init_meshes() {
  auto upload = [&](const MeshData& data, const std::string& name) {
    GpuMesh m;
    const VkDeviceSize vbytes = data.vertices.size() * sizeof(Vertex);
    const VkDeviceSize ibytes = data.indices.size() * sizeof(std::uint32_t);
    m.vertices = Buffer(ctx_, vbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, (name + ".vertices").c_str());
    m.indices = Buffer(ctx_, ibytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, (name + ".indices").c_str());
    std::memcpy(m.vertices.mapped(), data.vertices.data(), vbytes);
    std::memcpy(m.indices.mapped(), data.indices.data(), ibytes);
    m.index_count = static_cast<std::uint32_t>(data.indices.size());
    return m;
  };
  mesh(ShapeKind::cube) = upload(make_cube(), "cube");
  mesh(ShapeKind::sphere) = upload(make_sphere(kSphereSlices, kSphereStacks), "sphere");
  mesh(ShapeKind::ground) = upload(make_ground_plane(), "ground");
}

void Renderer::init_descriptors() {
  VkDescriptorSetLayoutBinding binding{};
  binding.binding = 0;
  binding.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  binding.descriptorCount = 1;
  binding.stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  VkDescriptorSetLayoutCreateInfo layout{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  layout.bindingCount = 1;
  layout.pBindings = &binding;
  set_layout_ = create_owned<OwnedDescriptorSetLayout>(ctx_, vkCreateDescriptorSetLayout, layout, "frame_set_layout");

  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1};
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool.maxSets = 1;
  pool.poolSizeCount = 1;
  pool.pPoolSizes = &size;
  descriptor_pool_ = create_owned<OwnedDescriptorPool>(ctx_, vkCreateDescriptorPool, pool, "frame_descriptors");

  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = descriptor_pool_.get();
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = set_layout_.address();
  checked_creation("frame_set", [&] { return vkAllocateDescriptorSets(ctx_.device(), &alloc, &descriptor_set_); });
  set_debug_name(ctx_, descriptor_set_, "frame_set");

  uniforms_ = Buffer(ctx_, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "frame_uniforms");
  VkDescriptorBufferInfo info{uniforms_.handle(), 0, sizeof(FrameUniforms)};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = descriptor_set_;
  write.dstBinding = 0;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  write.pBufferInfo = &info;
  vkUpdateDescriptorSets(ctx_.device(), 1, &write, 0, nullptr);
}

void Renderer::init_render_passes() {
  colour_pass_ = make_render_pass(ctx_, colour_format_, ctx_.depth_format(), "colour_pass");
  pick_pass_ = make_render_pass(ctx_, kPickFormat, ctx_.depth_format(), "pick_pass");
}

void Renderer::init_pipelines() {
  VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(DrawConstants)};
  VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout.setLayoutCount = 1;
  layout.pSetLayouts = set_layout_.address();
  layout.pushConstantRangeCount = 1;
  layout.pPushConstantRanges = &range;
  pipeline_layout_ = create_owned<OwnedPipelineLayout>(ctx_, vkCreatePipelineLayout, layout, "mesh_layout");

  PipelineBuilder builder(ctx_, pipeline_layout_.get());
  diffuse_pipeline_ = builder.build(colour_pass_.get(), ShaderProgram::diffuse, VK_POLYGON_MODE_FILL, "diffuse");
  solid_pipeline_ = builder.build(colour_pass_.get(), ShaderProgram::solid, VK_POLYGON_MODE_FILL, "solid");
  // The arcball's wireframe is drawn with the current shader, as the course draws it: lit edges, or plain under 'f'.
  wire_pipeline_ = builder.build(colour_pass_.get(), ShaderProgram::diffuse, VK_POLYGON_MODE_LINE, "arcball_wire");
  solid_wire_pipeline_ =
      builder.build(colour_pass_.get(), ShaderProgram::solid, VK_POLYGON_MODE_LINE, "arcball_wire_solid");
  pick_pipeline_ = builder.build(pick_pass_.get(), ShaderProgram::pick, VK_POLYGON_MODE_FILL, "pick");
  // Onion skins: blended over the scene, depth-tested, writing no depth; lit or plain as the scene is.
  PipelineOptions ghost;
  ghost.blend = true;
  ghost.depth_write = false;
  ghost_pipeline_ = builder.build(colour_pass_.get(), ShaderProgram::diffuse, ghost, "onion_ghost");
  solid_ghost_pipeline_ = builder.build(colour_pass_.get(), ShaderProgram::solid, ghost, "onion_ghost_solid");
  PipelineOptions strip;
  strip.topology = VK_PRIMITIVE_TOPOLOGY_LINE_STRIP;
  line_pipeline_ = builder.build(colour_pass_.get(), ShaderProgram::solid, strip, "trail_lines");
  // Lines over the scene (an IK drag's chain and target): no depth test, no depth written.
  PipelineOptions over = strip;
  over.depth_test = false;
  over.depth_write = false;
  over_line_pipeline_ = builder.build(colour_pass_.get(), ShaderProgram::solid, over, "over_lines");
}

RenderTarget Renderer::make_target(VkExtent2D extent) const {
  RenderTarget t;
  t.serial_ = next_target_serial();
  t.colour_ = Image(ctx_, extent, colour_format_, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                    VK_IMAGE_ASPECT_COLOR_BIT, "colour");
  t.pick_ids_ = Image(ctx_, extent, kPickFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                      VK_IMAGE_ASPECT_COLOR_BIT, "pick_ids");
  t.depth_ = Image(ctx_, extent, ctx_.depth_format(), VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                   VK_IMAGE_ASPECT_DEPTH_BIT, "depth");
  auto framebuffer = [&](const OwnedRenderPass& pass, VkImageView colour, const char* name) {
    VkImageView views[2] = {colour, t.depth_.view()};
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = pass.get();
    info.attachmentCount = 2;
    info.pAttachments = views;
    info.width = extent.width;
    info.height = extent.height;
    info.layers = 1;
    return create_owned<OwnedFramebuffer>(ctx_, vkCreateFramebuffer, info, name);
  };
  t.colour_framebuffer_ = framebuffer(colour_pass_, t.colour_.view(), "colour_framebuffer");
  t.pick_framebuffer_ = framebuffer(pick_pass_, t.pick_ids_.view(), "pick_framebuffer");
  return t;
}

void Renderer::update_uniforms(const FrameDesc& frame, VkExtent2D extent) {
  FrameUniforms u{};
  u.projection = glm::mat4(projection_matrix(static_cast<int>(extent.width), static_cast<int>(extent.height)));
  u.light1 = glm::vec4(glm::vec3(frame.view * glm::dvec4(kLight1, 1.0)), 1.0f);
  u.light2 = glm::vec4(glm::vec3(frame.view * glm::dvec4(kLight2, 1.0)), 1.0f);
  std::memcpy(uniforms_.mapped(), &u, sizeof u);
}

void Renderer::record_draws(VkCommandBuffer cmd, VkExtent2D extent, const FrameDesc& frame, bool pick_pass) {
  VkViewport viewport{0, 0, static_cast<float>(extent.width), static_cast<float>(extent.height), 0, 1};
  VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout_.get(), 0, 1, &descriptor_set_, 0,
                          nullptr);
  const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

  const GpuMesh* bound = nullptr;
  auto bind_mesh = [&](const GpuMesh& m) {
    if (bound == &m) return;
    const VkDeviceSize offset = 0;
    const VkBuffer vb = m.vertices.handle();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    vkCmdBindIndexBuffer(cmd, m.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
    bound = &m;
  };

  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                    (pick_pass ? pick_pipeline_ : (frame.solid ? solid_pipeline_ : diffuse_pipeline_)).get());
  auto draw_items = [&](const std::vector<DrawItem>& items, double alpha) {
    for (const DrawItem& item : items) {
      const glm::dvec3 colour = pick_pass ? glm::dvec3(item.pick_id, 0, 0) : item.colour;
      const DrawConstants c = draw_constants(frame.view, item.model, colour, alpha);
      const GpuMesh& m = mesh(item.shape);
      bind_mesh(m);
      vkCmdPushConstants(cmd, pipeline_layout_.get(), stages, 0, sizeof c, &c);
      vkCmdDrawIndexed(cmd, m.index_count, 1, 0, 0, 0);
    }
  };
  if (frame.items) draw_items(*frame.items, 1.0);
  if (pick_pass) return;                               // markers, lines and ghosts are never picked
  if (frame.markers) draw_items(*frame.markers, 1.0);  // the solid or diffuse pipeline is still bound
  if (!frame.lines.empty()) record_lines(cmd, frame);
  bound = nullptr;  // record_lines binds its own vertex buffer
  if (frame.arcball) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      (frame.solid ? solid_wire_pipeline_ : wire_pipeline_).get());
    const DrawConstants c = draw_constants(frame.view, *frame.arcball, kArcballColour);
    const GpuMesh& m = mesh(ShapeKind::sphere);
    bind_mesh(m);
    vkCmdPushConstants(cmd, pipeline_layout_.get(), stages, 0, sizeof c, &c);
    vkCmdDrawIndexed(cmd, m.index_count, 1, 0, 0, 0);
  }
  if (frame.ghosts && !frame.ghosts->empty()) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      (frame.solid ? solid_ghost_pipeline_ : ghost_pipeline_).get());
    draw_items(*frame.ghosts, frame.ghost_alpha);
  }
}

void Renderer::record_lines(VkCommandBuffer cmd, const FrameDesc& frame) {
  std::size_t count = 0;
  for (const FrameDesc::Polyline& line : frame.lines) count += line.points ? line.points->size() : 0;
  if (count == 0) return;
  const VkDeviceSize bytes = count * sizeof(Vertex);
  if (line_vertices_.size() < bytes) {  // grown, never shrunk; one frame in flight, so the old one is free
    line_vertices_ = Buffer(ctx_, std::max<VkDeviceSize>(bytes, 2 * line_vertices_.size()),
                            VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "trail_vertices");
  }
  auto* out = static_cast<Vertex*>(line_vertices_.mapped());
  for (const FrameDesc::Polyline& line : frame.lines) {
    if (!line.points) continue;
    for (const glm::vec3& p : *line.points) *out++ = Vertex{{p.x, p.y, p.z}, {0.0f, 0.0f, 0.0f}};
  }
  const VkDeviceSize offset = 0;
  const VkBuffer vb = line_vertices_.handle();
  vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
  const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  std::uint32_t first = 0;
  VkPipeline bound = VK_NULL_HANDLE;
  for (const FrameDesc::Polyline& line : frame.lines) {
    const auto n = static_cast<std::uint32_t>(line.points ? line.points->size() : 0);
    if (n == 0) continue;
    const VkPipeline pipeline = (line.over ? over_line_pipeline_ : line_pipeline_).get();
    if (pipeline != bound) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
      bound = pipeline;
    }
    const DrawConstants c = draw_constants(frame.view, glm::dmat4(1.0), line.colour);
    vkCmdPushConstants(cmd, pipeline_layout_.get(), stages, 0, sizeof c, &c);
    vkCmdDraw(cmd, n, 1, first, 0);
    first += n;
  }
}

void Renderer::record_pass(VkCommandBuffer cmd, const RenderTarget& target, const FrameDesc& frame, bool pick_pass,
                           const std::function<void(VkCommandBuffer)>& inside) {
  const DebugLabel label(ctx_, cmd, pick_pass ? "pick pass" : "colour pass");
  VkClearValue clears[2]{};
  if (pick_pass) {
    clears[0].color.uint32[0] = 0;  // no shape
  } else {
    clears[0].color = {{static_cast<float>(kClearColour.r), static_cast<float>(kClearColour.g),
                        static_cast<float>(kClearColour.b), 1.0f}};
  }
  clears[1].depthStencil = {1.0f, 0};
  const VkExtent2D extent = target.extent();
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = (pick_pass ? pick_pass_ : colour_pass_).get();
  begin.framebuffer = (pick_pass ? target.pick_framebuffer_ : target.colour_framebuffer_).get();
  begin.renderArea = {{0, 0}, extent};
  begin.clearValueCount = 2;
  begin.pClearValues = clears;
  update_uniforms(frame, extent);  // one frame in flight: the previous one has finished with the uniforms
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  record_draws(cmd, extent, frame, pick_pass);
  if (inside) inside(cmd);
  vkCmdEndRenderPass(cmd);
}

void Renderer::record_colour_pass(VkCommandBuffer cmd, const RenderTarget& target, const FrameDesc& frame,
                                  const std::function<void(VkCommandBuffer)>& inside) {
  record_pass(cmd, target, frame, false, inside);
}

void Renderer::record_pick_pass(VkCommandBuffer cmd, const RenderTarget& target, const FrameDesc& frame) {
  record_pass(cmd, target, frame, true);
}

}  // namespace kf
