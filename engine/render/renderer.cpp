#include "engine/render/renderer.h"

#include <cstdlib>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "engine/math/arcball.h"
#include "engine/render/geometry.h"
#include "engine/render/pipeline_builder.h"
#include "engine/render/vk_check.h"

namespace kf {

namespace {

constexpr VkFormat kColourFormat = VK_FORMAT_R8G8B8A8_SRGB;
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

DrawConstants draw_constants(const glm::dmat4& view, const glm::dmat4& model, const glm::dvec3& colour) {
  const glm::dmat4 mv = view * model;
  const glm::dmat3 normal = glm::inverseTranspose(glm::dmat3(mv));
  DrawConstants c{};
  c.model_view = glm::mat4(mv);
  for (int i = 0; i < 3; ++i) c.normal_columns[i] = glm::vec4(glm::vec3(normal[i]), 0.0f);
  c.colour = glm::vec4(glm::vec3(colour), 1.0f);
  return c;
}

VkRenderPass make_render_pass(VkDevice device, VkFormat colour, VkFormat depth) {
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
  return make_one_subpass_pass(device, attachments, 2, deps, 2);
}

void host_read_barrier(VkCommandBuffer cmd, VkBuffer buffer) {
  VkBufferMemoryBarrier b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.buffer = buffer;
  b.size = VK_WHOLE_SIZE;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &b, 0,
                       nullptr);
}

}  // namespace

glm::dmat4 projection_matrix(int width, int height) {
  const double fovy = glm::radians(frustum_fovy_degrees(width, height));
  glm::dmat4 p = glm::perspectiveRH_ZO(fovy, static_cast<double>(width) / height, kNearPlane, kFarPlane);
  p[1][1] *= -1.0;  // Vulkan's framebuffer y points down
  return p;
}

Renderer::Renderer(VulkanContext& ctx, VkExtent2D extent) : ctx_(ctx), extent_(extent) {
  if (const char* n = std::getenv("KEYFRAMER_FAKE_DEVICE_LOST_AFTER")) fake_device_lost_after_ = std::atoll(n);
  init_meshes();
  init_descriptors();
  init_render_passes();
  init_pipelines();
  init_targets();
  init_frame_sync();
}

Renderer::~Renderer() {
  VkDevice d = ctx_.device();
  vkDeviceWaitIdle(d);
  destroy_targets();
  vkDestroyFence(d, fence_, nullptr);
  vkFreeCommandBuffers(d, ctx_.command_pool(), 1, &cmd_);
  for (VkPipeline p : {diffuse_pipeline_, solid_pipeline_, wire_pipeline_, pick_pipeline_}) vkDestroyPipeline(d, p, nullptr);
  vkDestroyPipelineLayout(d, pipeline_layout_, nullptr);
  vkDestroyRenderPass(d, colour_pass_, nullptr);
  vkDestroyRenderPass(d, pick_pass_, nullptr);
  vkDestroyDescriptorPool(d, descriptor_pool_, nullptr);
  vkDestroyDescriptorSetLayout(d, set_layout_, nullptr);
}

void Renderer::init_meshes() {
  auto upload = [&](const MeshData& data) {
    GpuMesh m;
    const VkDeviceSize vbytes = data.vertices.size() * sizeof(Vertex);
    const VkDeviceSize ibytes = data.indices.size() * sizeof(std::uint32_t);
    m.vertices = Buffer(ctx_, vbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    m.indices = Buffer(ctx_, ibytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    std::memcpy(m.vertices.mapped(), data.vertices.data(), vbytes);
    std::memcpy(m.indices.mapped(), data.indices.data(), ibytes);
    m.index_count = static_cast<std::uint32_t>(data.indices.size());
    return m;
  };
  mesh(ShapeKind::cube) = upload(make_cube());
  mesh(ShapeKind::sphere) = upload(make_sphere(kSphereSlices, kSphereStacks));
  mesh(ShapeKind::ground) = upload(make_ground_plane());
}

void Renderer::init_descriptors() {
  VkDevice d = ctx_.device();
  VkDescriptorSetLayoutBinding binding{};
  binding.binding = 0;
  binding.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  binding.descriptorCount = 1;
  binding.stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  VkDescriptorSetLayoutCreateInfo layout{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  layout.bindingCount = 1;
  layout.pBindings = &binding;
  VK_CHECK(vkCreateDescriptorSetLayout(d, &layout, nullptr, &set_layout_));

  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1};
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool.maxSets = 1;
  pool.poolSizeCount = 1;
  pool.pPoolSizes = &size;
  VK_CHECK(vkCreateDescriptorPool(d, &pool, nullptr, &descriptor_pool_));

  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = descriptor_pool_;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &set_layout_;
  VK_CHECK(vkAllocateDescriptorSets(d, &alloc, &descriptor_set_));

  uniforms_ = Buffer(ctx_, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  VkDescriptorBufferInfo info{uniforms_.handle(), 0, sizeof(FrameUniforms)};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = descriptor_set_;
  write.dstBinding = 0;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  write.pBufferInfo = &info;
  vkUpdateDescriptorSets(d, 1, &write, 0, nullptr);
}

void Renderer::init_render_passes() {
  colour_pass_ = make_render_pass(ctx_.device(), kColourFormat, ctx_.depth_format());
  pick_pass_ = make_render_pass(ctx_.device(), kPickFormat, ctx_.depth_format());
}

void Renderer::init_pipelines() {
  VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(DrawConstants)};
  VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout.setLayoutCount = 1;
  layout.pSetLayouts = &set_layout_;
  layout.pushConstantRangeCount = 1;
  layout.pPushConstantRanges = &range;
  VK_CHECK(vkCreatePipelineLayout(ctx_.device(), &layout, nullptr, &pipeline_layout_));

  PipelineBuilder builder(ctx_.device(), pipeline_layout_);
  diffuse_pipeline_ = builder.build(colour_pass_, ShaderProgram::diffuse, VK_POLYGON_MODE_FILL);
  solid_pipeline_ = builder.build(colour_pass_, ShaderProgram::solid, VK_POLYGON_MODE_FILL);
  wire_pipeline_ = builder.build(colour_pass_, ShaderProgram::solid, VK_POLYGON_MODE_LINE);
  pick_pipeline_ = builder.build(pick_pass_, ShaderProgram::pick, VK_POLYGON_MODE_FILL);
}

void Renderer::init_targets() {
  VkDevice d = ctx_.device();
  colour_ = Image(ctx_, extent_, kColourFormat,
                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
  pick_ids_ = Image(ctx_, extent_, kPickFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                    VK_IMAGE_ASPECT_COLOR_BIT);
  depth_ = Image(ctx_, extent_, ctx_.depth_format(), VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                 VK_IMAGE_ASPECT_DEPTH_BIT);
  auto framebuffer = [&](VkRenderPass pass, VkImageView colour) {
    VkImageView views[2] = {colour, depth_.view()};
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = pass;
    info.attachmentCount = 2;
    info.pAttachments = views;
    info.width = extent_.width;
    info.height = extent_.height;
    info.layers = 1;
    VkFramebuffer fb;
    VK_CHECK(vkCreateFramebuffer(d, &info, nullptr, &fb));
    return fb;
  };
  colour_framebuffer_ = framebuffer(colour_pass_, colour_.view());
  pick_framebuffer_ = framebuffer(pick_pass_, pick_ids_.view());
  readback_ = Buffer(ctx_, VkDeviceSize{extent_.width} * extent_.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  pick_readback_ = Buffer(ctx_, 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
}

void Renderer::destroy_targets() {
  VkDevice d = ctx_.device();
  if (colour_framebuffer_) vkDestroyFramebuffer(d, colour_framebuffer_, nullptr);
  if (pick_framebuffer_) vkDestroyFramebuffer(d, pick_framebuffer_, nullptr);
  colour_framebuffer_ = pick_framebuffer_ = VK_NULL_HANDLE;
  colour_ = Image();
  pick_ids_ = Image();
  depth_ = Image();
  readback_ = Buffer();
  pick_readback_ = Buffer();
}

void Renderer::init_frame_sync() {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = ctx_.command_pool();
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VK_CHECK(vkAllocateCommandBuffers(ctx_.device(), &alloc, &cmd_));
  VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK_CHECK(vkCreateFence(ctx_.device(), &fence, nullptr, &fence_));
}

void Renderer::resize(VkExtent2D extent) {
  if (extent.width == extent_.width && extent.height == extent_.height) return;
  VK_CHECK(vkDeviceWaitIdle(ctx_.device()));
  destroy_targets();
  extent_ = extent;
  init_targets();
}

void Renderer::update_uniforms(const FrameDesc& frame) {
  FrameUniforms u{};
  u.projection = glm::mat4(projection_matrix(static_cast<int>(extent_.width), static_cast<int>(extent_.height)));
  u.light1 = glm::vec4(glm::vec3(frame.view * glm::dvec4(kLight1, 1.0)), 1.0f);
  u.light2 = glm::vec4(glm::vec3(frame.view * glm::dvec4(kLight2, 1.0)), 1.0f);
  std::memcpy(uniforms_.mapped(), &u, sizeof u);
}

void Renderer::record_draws(VkCommandBuffer cmd, const FrameDesc& frame, bool pick_pass) {
  VkViewport viewport{0, 0, static_cast<float>(extent_.width), static_cast<float>(extent_.height), 0, 1};
  VkRect2D scissor{{0, 0}, extent_};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout_, 0, 1, &descriptor_set_, 0, nullptr);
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
                    pick_pass ? pick_pipeline_ : (frame.solid ? solid_pipeline_ : diffuse_pipeline_));
  if (frame.items) {
    for (const DrawItem& item : *frame.items) {
      const glm::dvec3 colour = pick_pass ? glm::dvec3(item.pick_id, 0, 0) : item.colour;
      const DrawConstants c = draw_constants(frame.view, item.model, colour);
      const GpuMesh& m = mesh(item.shape);
      bind_mesh(m);
      vkCmdPushConstants(cmd, pipeline_layout_, stages, 0, sizeof c, &c);
      vkCmdDrawIndexed(cmd, m.index_count, 1, 0, 0, 0);
    }
  }
  if (frame.arcball && !pick_pass) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, wire_pipeline_);
    const DrawConstants c = draw_constants(frame.view, *frame.arcball, kArcballColour);
    const GpuMesh& m = mesh(ShapeKind::sphere);
    bind_mesh(m);
    vkCmdPushConstants(cmd, pipeline_layout_, stages, 0, sizeof c, &c);
    vkCmdDrawIndexed(cmd, m.index_count, 1, 0, 0, 0);
  }
}

void Renderer::record_pass(VkCommandBuffer cmd, const FrameDesc& frame, bool pick_pass) {
  VkClearValue clears[2]{};
  if (pick_pass) {
    clears[0].color.uint32[0] = 0;  // no shape
  } else {
    clears[0].color = {{static_cast<float>(kClearColour.r), static_cast<float>(kClearColour.g),
                        static_cast<float>(kClearColour.b), 1.0f}};
  }
  clears[1].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = pick_pass ? pick_pass_ : colour_pass_;
  begin.framebuffer = pick_pass ? pick_framebuffer_ : colour_framebuffer_;
  begin.renderArea = {{0, 0}, extent_};
  begin.clearValueCount = 2;
  begin.pClearValues = clears;
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  record_draws(cmd, frame, pick_pass);
  vkCmdEndRenderPass(cmd);
}

void Renderer::record_colour_pass(VkCommandBuffer cmd, const FrameDesc& frame) {
  update_uniforms(frame);  // one frame in flight: the previous one has finished with the uniforms
  record_pass(cmd, frame, false);
}

void Renderer::begin_commands() {
  VK_CHECK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
}

void Renderer::submit_and_wait() {
  VK_CHECK(vkEndCommandBuffer(cmd_));
  if (fake_device_lost_after_ >= 0 && submissions_++ >= fake_device_lost_after_) {
    throw_vk_error("vkQueueSubmit (KEYFRAMER_FAKE_DEVICE_LOST_AFTER)", VK_ERROR_DEVICE_LOST, __FILE__, __LINE__);
  }
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd_;
  VK_CHECK(vkQueueSubmit(ctx_.queue(), 1, &submit, fence_));
  VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence_, VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(ctx_.device(), 1, &fence_));
}

RgbaImage Renderer::render(const FrameDesc& frame) {
  begin_commands();
  record_colour_pass(cmd_, frame);
  if (overlay_) overlay_(cmd_);
  VkBufferImageCopy region{};
  region.bufferRowLength = 0;  // tightly packed: the row pitch is width * 4
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent_.width, extent_.height, 1};
  vkCmdCopyImageToBuffer(cmd_, colour_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.handle(), 1, &region);
  host_read_barrier(cmd_, readback_.handle());
  submit_and_wait();

  RgbaImage image;
  image.width = static_cast<int>(extent_.width);
  image.height = static_cast<int>(extent_.height);
  const std::size_t row = std::size_t{extent_.width} * 4;
  image.pixels.resize(row * extent_.height);
  // R8G8B8A8: bytes are already in RGBA order, rows top first.
  const auto* src = static_cast<const std::uint8_t*>(readback_.mapped());
  for (std::uint32_t y = 0; y < extent_.height; ++y) std::memcpy(&image.pixels[y * row], src + y * row, row);
  return image;
}

std::uint32_t Renderer::pick(const FrameDesc& frame, int x, int y) {
  if (x < 0 || y < 0 || x >= static_cast<int>(extent_.width) || y >= static_cast<int>(extent_.height)) return 0;
  update_uniforms(frame);
  begin_commands();
  record_pass(cmd_, frame, true);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageOffset = {x, y, 0};
  region.imageExtent = {1, 1, 1};
  vkCmdCopyImageToBuffer(cmd_, pick_ids_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, pick_readback_.handle(), 1,
                         &region);
  host_read_barrier(cmd_, pick_readback_.handle());
  submit_and_wait();
  std::uint32_t id = 0;
  std::memcpy(&id, pick_readback_.mapped(), sizeof id);
  return id;
}

}  // namespace kf
