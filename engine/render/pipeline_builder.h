#pragma once
// Graphics pipelines from the embedded SPIR-V: one vertex layout, dynamic viewport, depth on, back faces culled.
#include <vulkan/vulkan.h>

namespace kf {

enum class ShaderProgram { diffuse, solid, pick };

class PipelineBuilder {
 public:
  PipelineBuilder(VkDevice device, VkPipelineLayout layout) : device_(device), layout_(layout) {}
  VkPipeline build(VkRenderPass pass, ShaderProgram program, VkPolygonMode mode) const;

 private:
  VkDevice device_;
  VkPipelineLayout layout_;
};

}  // namespace kf
