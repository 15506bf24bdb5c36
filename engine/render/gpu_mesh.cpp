#include "engine/render/gpu_mesh.h"

#include "engine/render/commands.h"
#include "engine/render/context.h"
#include "engine/render/submitter.h"

namespace kf {

MeshImage fit_image(const MeshImage& image, std::uint32_t max_side) {
  const auto w = static_cast<std::uint32_t>(image.width), h = static_cast<std::uint32_t>(image.height);
  const std::uint32_t side = std::max(w, h);
  if (side <= max_side || max_side == 0) return image;
  const std::uint32_t f = (side + max_side - 1) / max_side;
  MeshImage out;
  out.width = static_cast<int>((w + f - 1) / f);
  out.height = static_cast<int>((h + f - 1) / f);
  out.rgba.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 4);
  std::size_t o = 0;
  for (std::uint32_t y0 = 0; y0 < h; y0 += f) {
    for (std::uint32_t x0 = 0; x0 < w; x0 += f) {
      std::uint32_t sum[4] = {0, 0, 0, 0}, n = 0;
      for (std::uint32_t y = y0; y < std::min(h, y0 + f); ++y) {
        for (std::uint32_t x = x0; x < std::min(w, x0 + f); ++x, ++n) {
          const std::uint8_t* px = &image.rgba[(std::size_t{y} * w + x) * 4];
          for (int c = 0; c < 4; ++c) sum[c] += px[c];
        }
      }
      for (int c = 0; c < 4; ++c) out.rgba[o++] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  }
  return out;
}

GpuMeshSet::GpuMeshSet(const VulkanContext& ctx, const MeshSet& set, VkDescriptorSetLayout texture_layout)
    : serial_(set.serial) {
  for (std::size_t i = 0; i < set.primitives.size(); ++i) {
    const MeshPrimitive& p = set.primitives[i];
    primitives_.push_back(upload_mesh(ctx, p.vertices, p.indices, "primitive" + std::to_string(i)));
  }
  static const MeshImage white{1, 1, {255, 255, 255, 255}};
  // Images wider or taller than the device's textures can be are drawn from a smaller copy (fit_image).
  const std::uint32_t max_side = ctx.properties().limits.maxImageDimension2D;
  std::vector<MeshImage> fitted;
  fitted.reserve(set.images.size());
  std::vector<const MeshImage*> sources;
  for (const MeshImage& image : set.images) {
    if (image.rgba.empty()) {
      sources.push_back(&white);  // not decoded: no drawn material uses it
    } else if (static_cast<std::uint32_t>(std::max(image.width, image.height)) > max_side) {
      fitted.push_back(fit_image(image, max_side));
      sources.push_back(&fitted.back());
    } else {
      sources.push_back(&image);
    }
  }
  sources.push_back(&white);
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const MeshImage& src = *sources[i];
    const VkExtent2D extent{static_cast<std::uint32_t>(src.width), static_cast<std::uint32_t>(src.height)};
    std::string name = "texture";
    name += std::to_string(i);
    images_.emplace_back(ctx, extent, VK_FORMAT_R8G8B8A8_SRGB,
                         VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_IMAGE_ASPECT_COLOR_BIT,
                         name.c_str());
    staging_.emplace_back(ctx, src.rgba.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, (name + ".staging").c_str());
    std::memcpy(staging_.back().mapped(), src.rgba.data(), src.rgba.size());
  }
  VkSamplerCreateInfo sampler{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sampler.magFilter = VK_FILTER_LINEAR;
  sampler.minFilter = VK_FILTER_LINEAR;
  sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  sampler.addressModeU = sampler.addressModeV = sampler.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  sampler.maxLod = 0.0f;
  linear_ = create_owned<OwnedSampler>(ctx, vkCreateSampler, sampler, "texture_linear");
  sampler.magFilter = sampler.minFilter = VK_FILTER_NEAREST;
  nearest_ = create_owned<OwnedSampler>(ctx, vkCreateSampler, sampler, "texture_nearest");
  const auto count = static_cast<std::uint32_t>(2 * images_.size());
  textures_ = allocate_descriptor_sets(ctx, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, texture_layout, count,
                                       "texture_descriptors", "texture_set");
  for (std::uint32_t i = 0; i < count; ++i) {
    write_image_descriptor(ctx, textures_.sets[i], 0, (i % 2 ? nearest_ : linear_).get(), images_[i / 2].view());
  }
}

void GpuMeshSet::record_upload(VkCommandBuffer cmd, Submitter& submitter) {
  if (uploaded_) return;
  for (std::size_t i = 0; i < images_.size(); ++i) {
    const Image& image = images_[i];
    transition_image(
        cmd, image.handle(),
        {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0,
         VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT});
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {image.extent().width, image.extent().height, 1};
    vkCmdCopyBufferToImage(cmd, staging_[i].handle(), image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
    transition_image(
        cmd, image.handle(),
        {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
         VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT});
  }
  uploaded_ = true;
  submitter.retire(std::move(staging_));  // freed once this frame's copies have run
  staging_.clear();
}

VkDescriptorSet GpuMeshSet::texture(const MeshMaterial& material) const {
  const std::size_t white = images_.size() - 1;
  const std::size_t image = material.image >= 0 ? static_cast<std::size_t>(material.image) : white;
  return textures_.sets.at(2 * image + (material.nearest ? 1 : 0));
}

}  // namespace kf
