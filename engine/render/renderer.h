#pragma once
// Turns a draw list into one recorded command buffer per frame, always offscreen; reads back colour or a pick id.
#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "engine/image/image.h"
#include "engine/render/context.h"
#include "engine/render/resources.h"
#include "engine/scene/scene_graph.h"

namespace kf {

inline constexpr double kNearPlane = 0.1;
inline constexpr double kFarPlane = 50.0;
inline constexpr glm::dvec3 kClearColour{128.0 / 255.0, 200.0 / 255.0, 255.0 / 255.0};  // linear
inline constexpr glm::dvec3 kLight1{2.0, 3.0, 14.0};
inline constexpr glm::dvec3 kLight2{-2.0, -3.0, -5.0};
inline constexpr glm::dvec3 kArcballColour{0.27, 0.82, 0.35};

struct FrameDesc {
  const std::vector<DrawItem>* items = nullptr;
  glm::dmat4 view{1.0};              // world to eye: the inverse of the eye's world RBT
  bool solid = false;                // 'f': unlit
  std::optional<glm::dmat4> arcball;  // the wireframe sphere's model matrix, when one is drawn
};

// The projection of behaviour.md section 2, for Vulkan's clip space (y down, depth 0..1).
glm::dmat4 projection_matrix(int width, int height);

class Renderer {
 public:
  Renderer(VulkanContext& ctx, VkExtent2D extent);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  VkExtent2D extent() const { return extent_; }
  const VkPhysicalDeviceLimits& limits() const { return ctx_.properties().limits; }
  void resize(VkExtent2D extent);

  // Render and read back the frame as 8-bit sRGB RGBA, top row first.
  RgbaImage render(const FrameDesc& frame);
  // Render the id pass and read one pixel (origin top left): the pick id there, 0 for nothing.
  std::uint32_t pick(const FrameDesc& frame, int x, int y);

  // For a window: record the colour pass into `cmd`; the colour image ends in TRANSFER_SRC_OPTIMAL.
  // The caller waits for the previous frame first (one frame in flight).
  void record_colour_pass(VkCommandBuffer cmd, const FrameDesc& frame);
  VkImage colour_image() const { return colour_.handle(); }
  VkImageView colour_view() const { return colour_.view(); }
  // Recorded after the colour pass of every render() (captures and screenshots): the window's --hud.
  void set_capture_overlay(std::function<void(VkCommandBuffer)> overlay) { overlay_ = std::move(overlay); }
  VkFormat colour_format() const { return colour_.format(); }

 private:
  struct GpuMesh {
    Buffer vertices;
    Buffer indices;
    std::uint32_t index_count = 0;
  };

  void init_meshes();
  void init_descriptors();
  void init_render_passes();
  void init_pipelines();
  void init_targets();
  void init_frame_sync();
  void destroy_targets();

  void update_uniforms(const FrameDesc& frame);
  void record_draws(VkCommandBuffer cmd, const FrameDesc& frame, bool pick_pass);
  void record_pass(VkCommandBuffer cmd, const FrameDesc& frame, bool pick_pass);
  void submit_and_wait();
  void begin_commands();

  VulkanContext& ctx_;
  VkExtent2D extent_;
  std::function<void(VkCommandBuffer)> overlay_;
  // Test hook (KEYFRAMER_FAKE_DEVICE_LOST_AFTER=N): the submission after N frames reports a lost device.
  long long fake_device_lost_after_ = -1;
  long long submissions_ = 0;

  std::array<GpuMesh, 3> meshes_;  // by ShapeKind
  GpuMesh& mesh(ShapeKind k) { return meshes_[static_cast<std::size_t>(k)]; }

  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
  VkDescriptorSet descriptor_set_ = VK_NULL_HANDLE;
  Buffer uniforms_;

  VkRenderPass colour_pass_ = VK_NULL_HANDLE;
  VkRenderPass pick_pass_ = VK_NULL_HANDLE;
  VkPipelineLayout pipeline_layout_ = VK_NULL_HANDLE;
  VkPipeline diffuse_pipeline_ = VK_NULL_HANDLE;
  VkPipeline solid_pipeline_ = VK_NULL_HANDLE;
  VkPipeline wire_pipeline_ = VK_NULL_HANDLE;
  VkPipeline pick_pipeline_ = VK_NULL_HANDLE;

  Image colour_;
  Image pick_ids_;
  Image depth_;
  VkFramebuffer colour_framebuffer_ = VK_NULL_HANDLE;
  VkFramebuffer pick_framebuffer_ = VK_NULL_HANDLE;
  Buffer readback_;
  Buffer pick_readback_;

  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
};

}  // namespace kf
