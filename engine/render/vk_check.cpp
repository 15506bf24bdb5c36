#include "engine/render/vk_check.h"

namespace kf {

const char* vk_result_name(VkResult result) {
  switch (result) {
#define KF_CASE(x) \
  case x: return #x;
    KF_CASE(VK_SUCCESS)
    KF_CASE(VK_NOT_READY)
    KF_CASE(VK_TIMEOUT)
    KF_CASE(VK_INCOMPLETE)
    KF_CASE(VK_SUBOPTIMAL_KHR)
    KF_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    KF_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    KF_CASE(VK_ERROR_INITIALIZATION_FAILED)
    KF_CASE(VK_ERROR_DEVICE_LOST)
    KF_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    KF_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    KF_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    KF_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    KF_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    KF_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    KF_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    KF_CASE(VK_ERROR_SURFACE_LOST_KHR)
    KF_CASE(VK_ERROR_OUT_OF_DATE_KHR)
    KF_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
#undef KF_CASE
    default: return "VK_RESULT_UNKNOWN";
  }
}

void throw_vk_error(const char* call, VkResult result, const char* file, int line) {
  throw VulkanError(std::string(file) + ":" + std::to_string(line) + ": " + call + " failed: " + vk_result_name(result),
                    result);
}

}  // namespace kf
