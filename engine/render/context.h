#pragma once
// The Vulkan context: instance (with the Khronos validation layer when asked), device choice, queue.
#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/render/device.h"
#include "engine/render/vk_handle.h"

namespace kf {

struct ContextOptions {
  bool validate = false;  // the Khronos validation layer and a debug messenger
  DeviceChoice device;
  std::vector<const char*> instance_extensions;  // e.g. what a window system needs
  bool want_swapchain = false;
  // Debug names and pass labels (VK_EXT_debug_utils): on with validation, under a capture tool
  // (VK_INSTANCE_LAYERS or RenderDoc's ENABLE_VULKAN_RENDERDOC_CAPTURE), or with KEYFRAMER_DEBUG_NAMES=1.
  bool debug_names = false;
  // Sees every validation message (warnings and errors) with its text; tests use it. May be empty.
  std::function<void(int severity, const char* text)> on_message;
};

enum class Severity : int { verbose = 0, info = 1, warning = 2, error = 3 };

class VulkanContext {
 public:
  explicit VulkanContext(const ContextOptions& options);
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;

  VkInstance instance() const { return instance_.get(); }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkDevice device() const { return device_.get(); }
  VkQueue queue() const { return queue_; }
  std::uint32_t queue_family() const { return queue_family_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  std::string device_name() const { return properties_.deviceName; }
  bool validating() const { return static_cast<bool>(messenger_); }
  // Waits until the device has finished all its work: before its objects are destroyed (a renderer, a swapchain,
  // the HUD) or remade (a swapchain on a resize), and by the device itself before it goes. The program's one path
  // to vkDeviceWaitIdle (a test checks that nothing else calls it).
  VkResult wait_idle() const { return wait_device_idle(device_.get()); }
  bool debug_names() const { return set_name_ != nullptr; }

  // Validation messages seen so far, by severity.
  std::uint64_t message_count(Severity s) const { return counts_[static_cast<std::size_t>(s)]; }
  // The validation errors reported so far; 0 without validation.
  std::uint64_t validation_errors() const { return validating() ? message_count(Severity::error) : 0; }
  void count_message(Severity s, const char* text);

  // Debug names and labels; each does nothing while debug names are off.
  void set_object_name(VkObjectType type, std::uint64_t handle, const char* name) const;
  void begin_label(VkCommandBuffer cmd, const char* label) const;
  void end_label(VkCommandBuffer cmd) const;

  // A memory type with all of `flags`, and with `preferred` too where one has them.
  std::uint32_t find_memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags flags,
                                 VkMemoryPropertyFlags preferred = 0) const;
  VkFormat depth_format() const { return depth_format_; }

  // VK_EXT_external_memory_host, enabled where the device offers it (lavapipe does): memory the process already
  // has (an X server's shared segment) imported as device memory. The pointer and size must be multiples of
  // host_pointer_alignment(). Memory types that may hold `pointer`; 0 where importing is not available.
  bool imports_host_memory() const { return get_host_pointer_properties_ != nullptr; }
  VkDeviceSize host_pointer_alignment() const { return host_pointer_alignment_; }
  std::uint32_t host_pointer_memory_types(const void* pointer) const;

 private:
  void create_instance(const ContextOptions& options);
  void load_debug_utils();
  void choose_physical_device(const DeviceChoice& choice);
  void create_device(bool want_swapchain);
  void choose_depth_format();

  // First, so they outlive the instance: its destruction may still report messages to them.
  std::array<std::uint64_t, 4> counts_{};
  std::function<void(int, const char*)> on_message_;
  // Owners, destroyed in the reverse order: the device (after it is idle), the messenger, the instance. A
  // constructor that fails part way leaves each made one to its owner.
  OwnedInstance instance_;
  OwnedMessenger messenger_;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  OwnedDevice device_;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queue_family_ = 0;
  VkFormat depth_format_ = VK_FORMAT_UNDEFINED;
  bool debug_utils_enabled_ = false;
  PFN_vkSetDebugUtilsObjectNameEXT set_name_ = nullptr;
  PFN_vkGetMemoryHostPointerPropertiesEXT get_host_pointer_properties_ = nullptr;
  VkDeviceSize host_pointer_alignment_ = 0;
  PFN_vkCmdBeginDebugUtilsLabelEXT begin_label_ = nullptr;
  PFN_vkCmdEndDebugUtilsLabelEXT end_label_ = nullptr;
};

// "KEYFRAMER_VALIDATE=1" in the environment turns validation on.
bool validation_requested_by_environment();
// A capture tool's layer or KEYFRAMER_DEBUG_NAMES=1 in the environment asks for debug names.
bool debug_names_requested_by_environment();
// Whether the environment asks the Vulkan loader for layers of its own (VK_INSTANCE_LAYERS,
// VK_LOADER_LAYERS_ENABLE: GFXReconstruct's capture layer, for one) or for RenderDoc's.
bool layers_requested_by_environment();

// A pass label for as long as it lives (RenderDoc and validation messages show it).
class DebugLabel {
 public:
  DebugLabel(const VulkanContext& ctx, VkCommandBuffer cmd, const char* label) : ctx_(ctx), cmd_(cmd) {
    ctx_.begin_label(cmd_, label);
  }
  ~DebugLabel() { ctx_.end_label(cmd_); }
  DebugLabel(const DebugLabel&) = delete;
  DebugLabel& operator=(const DebugLabel&) = delete;

 private:
  const VulkanContext& ctx_;
  VkCommandBuffer cmd_;
};

}  // namespace kf
