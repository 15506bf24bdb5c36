#include "engine/render/renderer.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>
#include <string>

#include "engine/render/commands.h"
#include "engine/render/descriptors.h"
#include "engine/render/eye_frustum.h"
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

// A scene of your own's draws (shaders/skinned.vert): the view in push constants, each draw an instance.
struct MeshConstants {
  glm::mat4 view;
};
static_assert(sizeof(MeshConstants) <= 128, "push constants must fit the guaranteed 128 bytes");

// A shape's instance from its model-view matrix.
ShapeInstance make_instance(const glm::dmat4& mv, const glm::dvec3& colour, double alpha = 1.0) {
  const glm::dmat3 normal = glm::inverseTranspose(glm::dmat3(mv));
  ShapeInstance c;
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

// `buffer` holds at least `bytes`: grown (doubled at least, never shrunk) with `usage`; the buffer it replaces is
// retired through the submitter, since the frame being recorded may have bound it. Returns whether it was made
// anew.
bool reserve(Submitter& submitter, Buffer& buffer, VkDeviceSize bytes, VkBufferUsageFlags usage, const char* name) {
  if (buffer.size() >= bytes && buffer.handle() != VK_NULL_HANDLE) return false;
  const VkDeviceSize size = std::max<VkDeviceSize>({bytes, 2 * buffer.size(), 256});
  if (buffer.handle() != VK_NULL_HANDLE) submitter.retire(std::move(buffer));  // the frame being recorded may use it
  buffer = Buffer(submitter.context(), size, usage, name);
  return true;
}

std::uint64_t next_target_serial() {
  static std::atomic<std::uint64_t> serial{0};
  return ++serial;
}

}  // namespace

Renderer::Renderer(Submitter& submitter, VkFormat colour_format)
    : ctx_(submitter.context()), submitter_(submitter), colour_format_(colour_format), pipelines_(ctx_) {
  if (colour_format != VK_FORMAT_R8G8B8A8_SRGB && colour_format != VK_FORMAT_B8G8R8A8_SRGB) {
    throw VulkanError("the renderer draws into R8G8B8A8_SRGB or B8G8R8A8_SRGB only", VK_ERROR_FORMAT_NOT_SUPPORTED);
  }
  init_meshes();
  init_descriptors();
  init_render_passes();
  init_pipeline_layout();
}

namespace {

// Onion skins: blended over the scene, depth-tested, writing no depth; lit or plain as the scene is.
PipelineKey ghost_key(ShaderProgram shading) { return {shading, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST, true, false}; }

}  // namespace

VkPipeline Renderer::pipeline(const PipelineKey& key) {
  const VkRenderPass pass = pick_program(key.program) ? pick_pass_.get() : colour_pass_.get();
  const VkPipelineLayout layout = skinned_program(key.program) ? mesh_layout_.get() : pipeline_layout_.get();
  return pipelines_.get(key, pass, layout);
}

Renderer::~Renderer() { submitter_.settle(); }

void Renderer::init_meshes() {
  auto upload = [&](const MeshData& data, const std::string& name) {
    GpuMesh m = upload_mesh(ctx_, data.vertices, data.indices, name);
    double radius = 0.0;
    for (const Vertex& v : data.vertices)
      radius = std::max(radius, glm::length(glm::dvec3(v.position[0], v.position[1], v.position[2])));
    return std::make_pair(std::move(m), radius);
  };
  auto keep = [&](ShapeKind k, std::pair<GpuMesh, double> made) {
    mesh(k) = std::move(made.first);
    bound_radius_[static_cast<std::size_t>(k)] = made.second;
  };
  keep(ShapeKind::cube, upload(make_cube(), "cube"));
  const MeshData sphere = make_sphere(kSphereSlices, kSphereStacks);
  keep(ShapeKind::sphere, upload(sphere, "sphere"));
  arcball_edges_ = std::make_unique<WireEdges>(sphere);
  keep(ShapeKind::ground, upload(make_ground_plane(), "ground"));
}

void Renderer::init_descriptors() {
  one_binding_layout(ctx_, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                     set_layout_, "frame_set_layout");

  DescriptorSets frame = allocate_descriptor_sets(ctx_, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, set_layout_.get(), 1,
                                                  "frame_descriptors", "frame_set");
  descriptor_pool_ = std::move(frame.pool);
  descriptor_set_ = frame.sets[0];

  uniforms_ = Buffer(ctx_, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "frame_uniforms");
  write_buffer_descriptor(ctx_, descriptor_set_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniforms_);
}

void Renderer::init_render_passes() {
  colour_pass_ = make_render_pass(ctx_, colour_format_, ctx_.depth_format(), "colour_pass");
  pick_pass_ = make_render_pass(ctx_, kPickFormat, ctx_.depth_format(), "pick_pass");
}

void Renderer::init_pipeline_layout() {
  VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};  // no push constants
  layout.setLayoutCount = 1;
  layout.pSetLayouts = set_layout_.address();
  pipeline_layout_ = create_owned<OwnedPipelineLayout>(ctx_, vkCreatePipelineLayout, layout, "mesh_layout");
}

RenderTarget Renderer::make_target(VkExtent2D extent) const {
  return make_target(Image(ctx_, extent, colour_format_,
                           VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                           VK_IMAGE_ASPECT_COLOR_BIT, "colour"));
}

RenderTarget Renderer::make_target(Image colour) const {
  if (colour.format() != colour_format_) {
    throw VulkanError("a target's colour image is not in the renderer's format", VK_ERROR_FORMAT_NOT_SUPPORTED);
  }
  const VkExtent2D extent = colour.extent();
  RenderTarget t;
  t.serial_ = next_target_serial();
  t.colour_ = std::move(colour);
  t.pick_ids_ = Image(ctx_, extent, kPickFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                      VK_IMAGE_ASPECT_COLOR_BIT, "pick_ids");
  t.depth_ = Image(ctx_, extent, ctx_.depth_format(), VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                   VK_IMAGE_ASPECT_DEPTH_BIT, "depth");
  auto framebuffer = [&](const OwnedRenderPass& pass, VkImageView attachment, const char* name) {
    VkImageView views[2] = {attachment, t.depth_.view()};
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

// What one pass's layers share: the command buffer, the frame, and the instance slots handed out so far.
struct Renderer::Pass {
  VkCommandBuffer cmd;
  const FrameDesc& frame;
  bool pick;
  ShaderProgram shading;  // the colour pass's: lit or plain ('f')
  EyeFrustum frustum;
  ShapeInstance* instances;     // the frame's shape instances (mapped)
  std::uint32_t next = 0;       // the next free one
  std::uint32_t mesh_next = 0;  // the next free mesh instance
  bool meshes = false;          // a mesh set is uploaded and the frame draws some of it
};

void Renderer::record_draws(VkCommandBuffer cmd, VkExtent2D extent, const FrameDesc& frame, bool pick_pass) {
  using L = DrawLayer;
  // The layers in drawing order. Trail dots, lines, the arcball and onion skins are never picked; the skins go
  // last, blended over everything opaque.
  static constexpr struct {
    L layer;
    bool picked;
  } kLayers[] = {
      {L::shapes, true},   {L::meshes, true},  {L::markers, false},     {L::lines, false},
      {L::arcball, false}, {L::ghosts, false}, {L::mesh_ghosts, false},
  };
  // Every instance the pass draws, counted first: the instance buffers grow before they are bound.
  auto size_of = [](const auto* list) -> std::size_t { return list ? list->size() : 0; };
  std::size_t count = size_of(frame.items);
  if (!pick_pass)
    count += size_of(frame.markers) + (frame.arcball ? 1 : 0) + size_of(frame.ghosts) + frame.lines.size();
  reserve(submitter_, instances_, count * sizeof(ShapeInstance), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "instances");
  const std::size_t mesh_count = size_of(frame.mesh_draws) + (pick_pass ? 0 : size_of(frame.mesh_ghosts));
  Pass pass{cmd,
            frame,
            pick_pass,
            shading_program(false, frame.solid),
            EyeFrustum(projection_for(static_cast<int>(extent.width), static_cast<int>(extent.height))),
            static_cast<ShapeInstance*>(instances_.mapped())};
  pass.meshes = mesh_count > 0 && frame.mesh_set && mesh_set_;
  if (pass.meshes) {
    reserve(submitter_, mesh_instances_, mesh_count * sizeof(MeshDrawInstance), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
            "mesh_instances");
  }
  VkViewport viewport{0, 0, static_cast<float>(extent.width), static_cast<float>(extent.height), 0, 1};
  VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  for (const auto& row : kLayers) {
    if (!pick_pass || row.picked) record_layer(pass, row.layer);
  }
}

void Renderer::record_layer(Pass& pass, DrawLayer layer) {
  const FrameDesc& frame = pass.frame;
  switch (layer) {
    case DrawLayer::shapes:
      if (frame.items)
        record_items(pass, *frame.items, pipeline({pass.pick ? ShaderProgram::pick : pass.shading}), 1.0, false);
      return;
    case DrawLayer::meshes:
      if (pass.meshes && frame.mesh_draws && !frame.mesh_draws->empty())
        record_mesh_draws(pass, *frame.mesh_draws, false);
      return;
    case DrawLayer::markers:  // shaded as the scene is
      if (frame.markers) record_items(pass, *frame.markers, pipeline({pass.shading}), 1.0, false);
      return;
    case DrawLayer::lines:
      if (!frame.lines.empty()) record_lines(pass);
      return;
    case DrawLayer::arcball:
      if (frame.arcball) record_arcball(pass);
      return;
    case DrawLayer::ghosts:
      if (frame.ghosts && !frame.ghosts->empty())
        record_items(pass, *frame.ghosts, pipeline(ghost_key(pass.shading)), frame.ghost_alpha, true);
      return;
    case DrawLayer::mesh_ghosts:
      if (pass.meshes && frame.mesh_ghosts && !frame.mesh_ghosts->empty())
        record_mesh_draws(pass, *frame.mesh_ghosts, true);
      return;
  }
}

// What every shape pipeline reads: set 0 (the frame's uniforms) and binding 1 (the instances,
// engine/render/instances.h). Bound again by each layer, since a mesh layer's pipeline layout disturbs set 0.
void Renderer::bind_shape_inputs(VkCommandBuffer cmd) const {
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout_.get(), 0, 1, &descriptor_set_, 0,
                          nullptr);
  const VkDeviceSize zero = 0;
  const VkBuffer instances = instances_.handle();
  vkCmdBindVertexBuffers(cmd, 1, 1, &instances, &zero);
}

void Renderer::record_items(Pass& pass, const std::vector<DrawItem>& items, VkPipeline shapes, double alpha,
                            bool in_order) {
  const VkCommandBuffer cmd = pass.cmd;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, shapes);
  bind_shape_inputs(cmd);
  const VkDeviceSize zero = 0;
  // An item wholly outside the view frustum is left out: it would give no fragment (a crowd's far rows, past the
  // far plane).
  visible_.clear();
  for (std::size_t i = 0; i < items.size(); ++i) {
    const DrawItem& item = items[i];
    const glm::dmat4 mv = pass.frame.view * item.model;
    if (culling_ && pass.frustum.excludes(mv, bound_radius_[static_cast<std::size_t>(item.shape)])) {
      ++stats_.culled;
    } else {
      visible_.push_back({static_cast<std::uint32_t>(i), mv});
    }
  }
  const auto& batches = batches_.lay_out(
      visible_.size(), meshes_.size(), in_order, pass.next,
      [&](std::size_t i) { return static_cast<std::uint32_t>(items[visible_[i].item].shape); },
      [&](std::size_t i, std::uint32_t instance) {
        const DrawItem& item = items[visible_[i].item];
        pass.instances[instance] =
            make_instance(visible_[i].model_view, pass.pick ? glm::dvec3(item.pick_id, 0, 0) : item.colour, alpha);
      });
  const GpuMesh* bound = nullptr;
  for (const DrawBatch& b : batches) {
    const GpuMesh& m = meshes_[b.key];
    if (bound != &m) {
      const VkBuffer vb = m.vertices.handle();
      vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero);
      vkCmdBindIndexBuffer(cmd, m.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
      bound = &m;
    }
    vkCmdDrawIndexed(cmd, m.index_count, b.count, 0, 0, b.first);
    count_draw(b.count);
  }
}

void Renderer::record_arcball(Pass& pass) {
  const VkCommandBuffer cmd = pass.cmd;
  const glm::dmat4 model_view = pass.frame.view * *pass.frame.arcball;
  arcball_edges_->front_lines(model_view, arcball_lines_);
  reserve(submitter_, arcball_indices_, arcball_lines_.size() * sizeof(std::uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
          "arcball_lines");
  std::memcpy(arcball_indices_.mapped(), arcball_lines_.data(), arcball_lines_.size() * sizeof(std::uint32_t));
  // Drawn with the current shader, as the course draws it: lit edges, or plain under 'f'.
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline({pass.shading, VK_PRIMITIVE_TOPOLOGY_LINE_LIST}));
  bind_shape_inputs(cmd);
  pass.instances[pass.next] = make_instance(model_view, kArcballColour);
  const VkDeviceSize offset = 0;
  const VkBuffer sphere = mesh(ShapeKind::sphere).vertices.handle();
  vkCmdBindVertexBuffers(cmd, 0, 1, &sphere, &offset);  // the sphere's vertices, the frame's edges
  vkCmdBindIndexBuffer(cmd, arcball_indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, static_cast<std::uint32_t>(arcball_lines_.size()), 1, 0, 0, pass.next++);
  count_draw(1);
}

// The trails and an IK drag's chain: each polyline one instance of the line pipeline.
void Renderer::record_lines(Pass& pass) {
  const FrameDesc& frame = pass.frame;
  std::size_t count = 0;
  for (const FrameDesc::Polyline& line : frame.lines) count += line.points ? line.points->size() : 0;
  if (count == 0) return;
  reserve(submitter_, line_vertices_, count * sizeof(Vertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "trail_vertices");
  auto* out = static_cast<Vertex*>(line_vertices_.mapped());
  for (const FrameDesc::Polyline& line : frame.lines) {
    if (!line.points) continue;
    for (const glm::vec3& p : *line.points) *out++ = Vertex{{p.x, p.y, p.z}, {0.0f, 0.0f, 0.0f}};
  }
  const VkCommandBuffer cmd = pass.cmd;
  bind_shape_inputs(cmd);
  const VkDeviceSize offset = 0;
  const VkBuffer vb = line_vertices_.handle();
  vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
  std::uint32_t first = 0;
  VkPipeline bound = VK_NULL_HANDLE;
  for (const FrameDesc::Polyline& line : frame.lines) {
    const auto n = static_cast<std::uint32_t>(line.points ? line.points->size() : 0);
    if (n == 0) continue;
    // Over the scene (an IK drag's chain and target): no depth test, no depth written.
    const VkPipeline strip =
        pipeline({ShaderProgram::solid, VK_PRIMITIVE_TOPOLOGY_LINE_STRIP, false, !line.over, !line.over});
    if (strip != bound) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, strip);
      bound = strip;
    }
    pass.instances[pass.next] = make_instance(frame.view, line.colour);
    vkCmdDraw(cmd, n, 1, first, pass.next++);
    count_draw(1);
    first += n;
  }
}

void Renderer::init_mesh_layout() {
  const VkDescriptorSetLayout layouts[3] = {
      set_layout_.get(),
      one_binding_layout(ctx_, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT, joints_layout_,
                         "joints_set_layout"),
      one_binding_layout(ctx_, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT, texture_layout_,
                         "texture_set_layout"),
  };
  VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(MeshConstants)};
  VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout.setLayoutCount = 3;
  layout.pSetLayouts = layouts;
  layout.pushConstantRangeCount = 1;
  layout.pPushConstantRanges = &range;
  mesh_layout_ = create_owned<OwnedPipelineLayout>(ctx_, vkCreatePipelineLayout, layout, "skinned_layout");

  DescriptorSets joints = allocate_descriptor_sets(ctx_, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, joints_layout_.get(), 1,
                                                   "joints_descriptors", "joints_set");
  joints_pool_ = std::move(joints.pool);
  joints_set_ = joints.sets[0];
}

void Renderer::prepare_mesh_set(VkCommandBuffer cmd, const FrameDesc& frame) {
  if (!frame.mesh_set) return;
  const MeshSet& set = *frame.mesh_set;
  if (!mesh_layout_) init_mesh_layout();
  if (!mesh_set_ || mesh_set_->serial() != set.serial) {
    if (mesh_set_) submitter_.retire(std::move(mesh_set_));  // a frame in flight may still draw the old set
    mesh_set_ = std::make_unique<GpuMeshSet>(ctx_, set, texture_layout_.get());
  }
  mesh_set_->record_upload(cmd, submitter_);  // recorded once, into the first command buffer that draws the set
  // The frame's joint matrices (one frame in flight: the previous one has finished with the buffer).
  const std::vector<glm::mat4>* mats = frame.joint_matrices;
  if (reserve(submitter_, joint_matrices_, std::max<std::size_t>(mats ? mats->size() : 0, 1) * sizeof(glm::mat4),
              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "joint_matrices")) {
    write_buffer_descriptor(ctx_, joints_set_, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, joint_matrices_);
  }
  if (mats && !mats->empty()) std::memcpy(joint_matrices_.mapped(), mats->data(), mats->size() * sizeof(glm::mat4));
}

void Renderer::record_mesh_draws(Pass& pass, const std::vector<MeshDraw>& draws, bool ghosts) {
  const VkCommandBuffer cmd = pass.cmd;
  const FrameDesc& frame = pass.frame;
  const MeshSet& set = *frame.mesh_set;
  const ShaderProgram shading = shading_program(true, frame.solid);
  const PipelineKey key = pass.pick ? PipelineKey{ShaderProgram::mesh_pick}
                          : ghosts  ? ghost_key(shading)
                                    : PipelineKey{shading};
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline(key));
  const VkDescriptorSet sets[2] = {descriptor_set_, joints_set_};
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mesh_layout_.get(), 0, 2, sets, 0, nullptr);
  const MeshConstants c{glm::mat4(frame.view)};
  vkCmdPushConstants(cmd, mesh_layout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof c, &c);
  auto material_of = [&](const MeshPrimitive& p) {
    return p.material >= 0 ? set.materials.at(static_cast<std::size_t>(p.material)) : MeshMaterial{};
  };
  // Each primitive's draws as one instanced draw (ghosts, blended, in runs that keep the list's order).
  const VkDeviceSize zero = 0;
  const VkBuffer instances = mesh_instances_.handle();
  vkCmdBindVertexBuffers(cmd, 1, 1, &instances, &zero);
  auto* out = static_cast<MeshDrawInstance*>(mesh_instances_.mapped());
  const auto& batches = batches_.lay_out(
      draws.size(), set.primitives.size(), ghosts, pass.mesh_next, [&](std::size_t i) { return draws[i].primitive; },
      [&](std::size_t i, std::uint32_t instance) {
        const MeshDraw& d = draws[i];
        // A ghost is drawn in its tint alone, as the robots' ghosts are; otherwise the material's factor (x the
        // tint).
        MeshDrawInstance& m = out[instance];
        m.colour = d.ghost ? glm::vec4(glm::vec3(d.tint), static_cast<float>(frame.ghost_alpha))
                           : material_of(set.primitives.at(d.primitive)).colour * d.tint;
        if (!d.ghost) m.colour.a = 1.0f;
        m.bases = glm::uvec4(d.joint_base, d.pick_base, 0u, 0u);
      });
  VkDescriptorSet bound_texture = VK_NULL_HANDLE;
  for (const DrawBatch& b : batches) {
    const GpuMesh& m = mesh_set_->primitive(b.key);
    if (m.index_count == 0) continue;
    const VkDescriptorSet texture = mesh_set_->texture(material_of(set.primitives.at(b.key)));
    if (!pass.pick && texture != bound_texture) {
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mesh_layout_.get(), 2, 1, &texture, 0, nullptr);
      bound_texture = texture;
    }
    const VkBuffer vb = m.vertices.handle();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero);
    vkCmdBindIndexBuffer(cmd, m.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, m.index_count, b.count, 0, 0, b.first);
    count_draw(b.count);
  }
}

void Renderer::record_pass(VkCommandBuffer cmd, const RenderTarget& target, const FrameDesc& frame, bool pick_pass,
                           const std::function<void(VkCommandBuffer)>& inside) {
  stats_ = {};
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
  update_uniforms(frame, extent);  // one frame in flight: the previous one has finished with the uniforms and instances
  prepare_mesh_set(cmd, frame);    // outside the pass: a first frame's image uploads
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
