#pragma once
// Meshes on the device: one mesh's vertex and index buffers (the robots' shapes, a scene's primitives), and a scene
// of your own's whole mesh set (engine/scene/mesh_set.h) with its textures and samplers. The renderer draws them;
// uploading them is here.
#include <vulkan/vulkan.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "engine/render/descriptors.h"
#include "engine/render/resources.h"
#include "engine/render/vk_handle.h"
#include "engine/scene/mesh_set.h"

namespace kf {

class Submitter;
class VulkanContext;

struct GpuMesh {
  Buffer vertices;
  Buffer indices;
  std::uint32_t index_count = 0;
};

// A mesh's vertices (the robots' Vertex or a scene's MeshVertex) and indices in host-visible buffers; at least 4
// bytes each, so an empty primitive still has buffers to bind.
template <typename V>
GpuMesh upload_mesh(const VulkanContext& ctx, const std::vector<V>& vertices, const std::vector<std::uint32_t>& indices,
                    const std::string& name) {
  const VkDeviceSize vbytes = vertices.size() * sizeof(V), ibytes = indices.size() * sizeof(std::uint32_t);
  GpuMesh m;
  m.vertices =
      Buffer(ctx, std::max<VkDeviceSize>(vbytes, 4), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, (name + ".vertices").c_str());
  m.indices =
      Buffer(ctx, std::max<VkDeviceSize>(ibytes, 4), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, (name + ".indices").c_str());
  if (vbytes) std::memcpy(m.vertices.mapped(), vertices.data(), vbytes);
  if (ibytes) std::memcpy(m.indices.mapped(), indices.data(), ibytes);
  m.index_count = static_cast<std::uint32_t>(indices.size());
  return m;
}

// `image` made small enough for a device whose textures are at most `max_side` pixels a side
// (maxImageDimension2D: 16384 on lavapipe, 4096 at the least Vulkan allows): each side divided by the smallest whole
// factor that fits, each texel the mean of the factor x factor block it covers (cut at the right and bottom edges).
// An image that fits already is returned as it is.
MeshImage fit_image(const MeshImage& image, std::uint32_t max_side);

// A scene of your own on the device: a mesh per primitive, an image per texture (and a white one for materials
// without), a linear and a nearest sampler, and a descriptor set per image and sampler (of `texture_layout`, one
// combined image sampler). Made when a frame first names the set; its images are filled by copies recorded into
// that frame's command buffer.
class GpuMeshSet {
 public:
  GpuMeshSet(const VulkanContext& ctx, const MeshSet& set, VkDescriptorSetLayout texture_layout);

  std::uint64_t serial() const { return serial_; }
  // The images' copies from their staging buffers, recorded into `cmd` (outside a render pass) the first time only;
  // the staging is retired through `submitter`, freed once those copies have run.
  void record_upload(VkCommandBuffer cmd, Submitter& submitter);
  const GpuMesh& primitive(std::size_t i) const { return primitives_.at(i); }
  // The set that samples a material's texture: its image, or white; through the nearest sampler when it asks.
  VkDescriptorSet texture(const MeshMaterial& material) const;

 private:
  std::uint64_t serial_ = 0;
  std::vector<GpuMesh> primitives_;
  std::vector<Image> images_;  // the set's, then the white one
  std::vector<Buffer> staging_;
  bool uploaded_ = false;
  OwnedSampler linear_;
  OwnedSampler nearest_;
  DescriptorSets textures_;  // two per image (linear, nearest)
};

}  // namespace kf
