#pragma once
// Descriptor sets of one binding each, as the renderer and the HUD use them: the set layout, a pool with the sets
// it was made for, and the writes. The one place descriptor pools are made and sets allocated.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "engine/render/resources.h"
#include "engine/render/vk_handle.h"

namespace kf {

class VulkanContext;

// A layout of one binding (binding 0, one descriptor of `type`, seen by `stages`), kept in `out`; returns it.
VkDescriptorSetLayout one_binding_layout(const VulkanContext& ctx, VkDescriptorType type, VkShaderStageFlags stages,
                                         OwnedDescriptorSetLayout& out, const char* name);

// A pool for `sets` sets of one descriptor of `type` each; `free_sets` lets sets go back one by one (Dear ImGui's
// backend frees its own).
OwnedDescriptorPool make_descriptor_pool(const VulkanContext& ctx, VkDescriptorType type, std::uint32_t sets,
                                         bool free_sets, const char* name);

// `count` sets of `layout` (one binding of `type`) from a pool made for exactly them; the sets are freed with the
// pool. Both pass the creation fault hook; each set is named `set_name`.
struct DescriptorSets {
  OwnedDescriptorPool pool;
  std::vector<VkDescriptorSet> sets;
};
DescriptorSets allocate_descriptor_sets(const VulkanContext& ctx, VkDescriptorType type, VkDescriptorSetLayout layout,
                                        std::uint32_t count, const char* pool_name, const char* set_name);

// Binding `binding` of `set` is the whole of `buffer`, or `view` through `sampler` (in SHADER_READ_ONLY_OPTIMAL).
void write_buffer_descriptor(const VulkanContext& ctx, VkDescriptorSet set, std::uint32_t binding,
                             VkDescriptorType type, const Buffer& buffer);
void write_image_descriptor(const VulkanContext& ctx, VkDescriptorSet set, std::uint32_t binding, VkSampler sampler,
                            VkImageView view);

}  // namespace kf
