#pragma once
// Records a draw list into the target and command buffer it is given: the colour pass (lit, solid, the arcball's
// wireframe) or the id pass for picking. It owns the meshes, pipelines and render passes, and no submission:
// Submitter submits, and OffscreenRenderer, the window and the benchmarks choose what to render into.
#include <vulkan/vulkan.h>

#include <functional>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/render/context.h"
#include "engine/render/draw_batches.h"
#include "engine/render/frame_renderer.h"
#include "engine/render/gpu_mesh.h"
#include "engine/render/instances.h"
#include "engine/render/pipeline_builder.h"
#include "engine/render/resources.h"
#include "engine/render/submitter.h"
#include "engine/render/vk_handle.h"

namespace kf {

class WireEdges;  // engine/render/geometry.h

inline constexpr glm::dvec3 kClearColour{128.0 / 255.0, 200.0 / 255.0, 255.0 / 255.0};  // linear
inline constexpr glm::dvec3 kLight1{2.0, 3.0, 14.0};
inline constexpr glm::dvec3 kLight2{-2.0, -3.0, -5.0};

// What a frame is drawn into: sRGB colour, pick ids and depth of one size, with their framebuffers. Each target
// has a serial number of its own, so a cache keyed on it never mistakes a new target for an old one.
class RenderTarget {
 public:
  VkExtent2D extent() const { return colour_.extent(); }
  const Image& colour() const { return colour_; }
  const Image& pick_ids() const { return pick_ids_; }
  std::uint64_t serial() const { return serial_; }

 private:
  friend class Renderer;
  Image colour_;
  Image pick_ids_;
  Image depth_;
  OwnedFramebuffer colour_framebuffer_;
  OwnedFramebuffer pick_framebuffer_;
  std::uint64_t serial_ = 0;
};

class Renderer {
 public:
  // `colour_format` is the targets' sRGB colour format: R8G8B8A8_SRGB (the default, what PNGs hold) or
  // B8G8R8A8_SRGB (a window whose swapchain has it then copies frames instead of blitting them).
  // It records what its submitter submits: what it replaces (a mesh set, a grown buffer) and the staging of its
  // uploads are retired through it, freed once the frame that last used them has finished.
  explicit Renderer(Submitter& submitter, VkFormat colour_format = kDefaultColourFormat);
  ~Renderer();  // waits for the submitter's last frame: nothing it owns is destroyed while in use
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  VulkanContext& context() const { return ctx_; }
  static constexpr VkFormat kDefaultColourFormat = VK_FORMAT_R8G8B8A8_SRGB;
  VkFormat colour_format() const { return colour_format_; }
  RenderTarget make_target(VkExtent2D extent) const;
  // The same around a colour image of the caller's (the renderer's format, COLOR_ATTACHMENT usage): a window's
  // frame drawn straight into memory the X server reads (editor/app/x11_shm_presenter.cpp).
  RenderTarget make_target(Image colour) const;

  // The colour pass into `target`; its colour image ends in TRANSFER_SRC_OPTIMAL, ready to be copied out.
  // One frame in flight: the caller's previous submission has finished with the uniforms and instances.
  // `inside`, when given, records more draws into the same pass after the scene's: the HUD, whose pipeline is made
  // for colour_pass(). One pass, so a software rasterizer bins and rasterizes scene and HUD in one go.
  void record_colour_pass(VkCommandBuffer cmd, const RenderTarget& target, const FrameDesc& frame,
                          const std::function<void(VkCommandBuffer)>& inside = {});
  // The scene's colour pass (colour and depth attachments), for pipelines drawn inside it.
  VkRenderPass colour_pass() const { return colour_pass_.get(); }
  // The id pass (pick ids, 0 for nothing) into `target`; its id image ends in TRANSFER_SRC_OPTIMAL.
  void record_pick_pass(VkCommandBuffer cmd, const RenderTarget& target, const FrameDesc& frame);

  // What the last recorded pass drew: each shape kind's items are one instanced draw (each mesh primitive's
  // likewise), and items wholly outside the view frustum are left out (culled) unless culling is off (tests
  // compare the two pictures).
  struct PassStats {
    std::uint32_t draws = 0;      // draw commands recorded
    std::uint32_t instances = 0;  // instances they draw
    std::uint32_t culled = 0;     // robot shapes left out
  };
  const PassStats& last_pass_stats() const { return stats_; }
  void set_culling(bool on) { culling_ = on; }

 private:
  void init_meshes();
  void init_descriptors();
  void init_render_passes();
  void init_pipeline_layout();

  void update_uniforms(const FrameDesc& frame, VkExtent2D extent);
  void record_pass(VkCommandBuffer cmd, const RenderTarget& target, const FrameDesc& frame, bool pick_pass,
                   const std::function<void(VkCommandBuffer)>& inside = {});

  // A frame is drawn as layers, in the order of kLayers (renderer.cpp): the scene's shapes, its meshes, the trail
  // dots, the lines, the arcball, the onion skins; the pick pass draws only the layers that can be picked. Each
  // layer binds what it draws with, so a new layer is a row and a function.
  struct Pass;
  enum class DrawLayer { shapes, meshes, markers, lines, arcball, ghosts, mesh_ghosts };
  void record_draws(VkCommandBuffer cmd, VkExtent2D extent, const FrameDesc& frame, bool pick_pass);
  void record_layer(Pass& pass, DrawLayer layer);
  void bind_shape_inputs(VkCommandBuffer cmd) const;
  // Items as one instanced draw per shape kind (ghosts, blended, in runs that keep the list's order), culled.
  void record_items(Pass& pass, const std::vector<DrawItem>& items, VkPipeline pipeline, double alpha, bool in_order);
  void record_lines(Pass& pass);
  void record_arcball(Pass& pass);
  void record_mesh_draws(Pass& pass, const std::vector<MeshDraw>& draws, bool ghosts);

  // A scene of your own: its meshes and images on the device (engine/render/gpu_mesh.h), uploaded (the images by a
  // copy recorded before the pass) the first time a frame names the set; the mesh layout is made then too, and the
  // mesh pipelines when first drawn, so the robots never pay.
  void prepare_mesh_set(VkCommandBuffer cmd, const FrameDesc& frame);
  void init_mesh_layout();

  VulkanContext& ctx_;
  Submitter& submitter_;
  VkFormat colour_format_;
  std::array<GpuMesh, 3> meshes_;  // by ShapeKind
  GpuMesh& mesh(ShapeKind k) { return meshes_[static_cast<std::size_t>(k)]; }

  OwnedDescriptorSetLayout set_layout_;
  OwnedDescriptorPool descriptor_pool_;
  VkDescriptorSet descriptor_set_ = VK_NULL_HANDLE;  // freed with its pool
  Buffer uniforms_;
  // The frame's robot shapes, arcball and trails, one instance each (set 0, binding 1), rewritten each frame.
  Buffer instances_;
  DrawBatches batches_;
  struct Visible {
    std::uint32_t item;     // in the list being drawn
    glm::dmat4 model_view;  // computed once, for culling and the instance
  };
  std::vector<Visible> visible_;          // the items of a list that are drawn (scratch)
  std::array<double, 3> bound_radius_{};  // by ShapeKind: how far the mesh's vertices reach from its origin
  bool culling_ = true;
  PassStats stats_;
  void count_draw(std::uint32_t instances) {
    ++stats_.draws;
    stats_.instances += instances;
  }

  OwnedRenderPass colour_pass_;
  OwnedRenderPass pick_pass_;
  OwnedPipelineLayout pipeline_layout_;
  Buffer line_vertices_;                      // the frame's polylines, rewritten each frame
  std::unique_ptr<WireEdges> arcball_edges_;  // the sphere's edges, for the arcball's wireframe
  std::vector<std::uint32_t> arcball_lines_;  // the frame's: its front faces' edges
  Buffer arcball_indices_;                    // those, rewritten each frame

  std::unique_ptr<GpuMeshSet> mesh_set_;
  OwnedDescriptorSetLayout joints_layout_;
  OwnedDescriptorSetLayout texture_layout_;
  OwnedDescriptorPool joints_pool_;
  VkDescriptorSet joints_set_ = VK_NULL_HANDLE;  // freed with its pool
  Buffer joint_matrices_;                        // the frame's joint matrices, rewritten each frame
  Buffer mesh_instances_;                        // the frame's mesh draws, one instance each, rewritten each frame
  OwnedPipelineLayout mesh_layout_;

  // Every pipeline, by key, built on first use; pipeline() adds the pass and the layout its program needs. Last, so
  // the pipelines go first.
  PipelineCache pipelines_;
  VkPipeline pipeline(const PipelineKey& key);
};

}  // namespace kf
