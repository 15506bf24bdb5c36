#pragma once
// One error policy in every build type: a failed VkResult throws, naming the call, file and line.
#include <vulkan/vulkan.h>

#include <string>

#include "engine/render/frame_renderer.h"

namespace kf {

class VulkanError : public DeviceError {
 public:
  VulkanError(const std::string& what, VkResult result) : DeviceError(what), result_(result) {}
  VkResult result() const { return result_; }
  bool device_lost() const override { return result_ == VK_ERROR_DEVICE_LOST; }

 private:
  VkResult result_;
};

const char* vk_result_name(VkResult result);
[[noreturn]] void throw_vk_error(const char* call, VkResult result, const char* file, int line);

}  // namespace kf

#define VK_CHECK(call)                                                                                     \
  do {                                                                                                     \
    const VkResult vk_check_result_ = (call);                                                              \
    if (vk_check_result_ != VK_SUCCESS) ::kf::throw_vk_error(#call, vk_check_result_, __FILE__, __LINE__); \
  } while (0)
