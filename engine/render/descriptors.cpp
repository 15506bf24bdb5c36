#include "engine/render/descriptors.h"

#include "engine/render/context.h"

namespace kf {

VkDescriptorSetLayout one_binding_layout(const VulkanContext& ctx, VkDescriptorType type, VkShaderStageFlags stages,
                                         OwnedDescriptorSetLayout& out, const char* name) {
  VkDescriptorSetLayoutBinding binding{};
  binding.binding = 0;
  binding.descriptorType = type;
  binding.descriptorCount = 1;
  binding.stageFlags = stages;
  VkDescriptorSetLayoutCreateInfo layout{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  layout.bindingCount = 1;
  layout.pBindings = &binding;
  out = create_owned<OwnedDescriptorSetLayout>(ctx, vkCreateDescriptorSetLayout, layout, name);
  return out.get();
}

OwnedDescriptorPool make_descriptor_pool(const VulkanContext& ctx, VkDescriptorType type, std::uint32_t sets,
                                         bool free_sets, const char* name) {
  VkDescriptorPoolSize size{type, sets};
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  if (free_sets) pool.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pool.maxSets = sets;
  pool.poolSizeCount = 1;
  pool.pPoolSizes = &size;
  return create_owned<OwnedDescriptorPool>(ctx, vkCreateDescriptorPool, pool, name);
}

DescriptorSets allocate_descriptor_sets(const VulkanContext& ctx, VkDescriptorType type, VkDescriptorSetLayout layout,
                                        std::uint32_t count, const char* pool_name, const char* set_name) {
  DescriptorSets out{make_descriptor_pool(ctx, type, count, false, pool_name), {}};
  const std::vector<VkDescriptorSetLayout> layouts(count, layout);
  out.sets.resize(count);
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = out.pool.get();
  alloc.descriptorSetCount = count;
  alloc.pSetLayouts = layouts.data();
  checked_creation(set_name, [&] { return vkAllocateDescriptorSets(ctx.device(), &alloc, out.sets.data()); });
  for (const VkDescriptorSet set : out.sets) set_debug_name(ctx, set, set_name);
  return out;
}

namespace {

void write_descriptor(const VulkanContext& ctx, VkDescriptorSet set, std::uint32_t binding, VkDescriptorType type,
                      const VkDescriptorBufferInfo* buffer, const VkDescriptorImageInfo* image) {
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = type;
  write.pBufferInfo = buffer;
  write.pImageInfo = image;
  vkUpdateDescriptorSets(ctx.device(), 1, &write, 0, nullptr);
}

}  // namespace

void write_buffer_descriptor(const VulkanContext& ctx, VkDescriptorSet set, std::uint32_t binding,
                             VkDescriptorType type, const Buffer& buffer) {
  const VkDescriptorBufferInfo info{buffer.handle(), 0, VK_WHOLE_SIZE};
  write_descriptor(ctx, set, binding, type, &info, nullptr);
}

void write_image_descriptor(const VulkanContext& ctx, VkDescriptorSet set, std::uint32_t binding, VkSampler sampler,
                            VkImageView view) {
  const VkDescriptorImageInfo info{sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  write_descriptor(ctx, set, binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, nullptr, &info);
}

}  // namespace kf
