#pragma once
// The Vulkan context: instance (with the Khronos validation layer when asked), device choice, queue.
#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace kf {

struct ContextOptions {
  bool validate = false;           // the Khronos validation layer and a debug messenger
  std::string device = "auto";     // auto | lavapipe | N (index among the devices Vulkan reports)
  std::vector<const char*> instance_extensions;  // e.g. what a window system needs
  bool want_swapchain = false;
};

// No usable Vulkan device, or no Vulkan at all: one clear line for the user.
class NoVulkanDevice : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Severity : int { verbose = 0, info = 1, warning = 2, error = 3 };

class VulkanContext {
 public:
  explicit VulkanContext(const ContextOptions& options);
  ~VulkanContext();
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  std::uint32_t queue_family() const { return queue_family_; }
  VkCommandPool command_pool() const { return command_pool_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  std::string device_name() const { return properties_.deviceName; }
  bool validating() const { return messenger_ != VK_NULL_HANDLE; }

  // Validation messages seen so far, by severity.
  std::uint64_t message_count(Severity s) const { return counts_[static_cast<std::size_t>(s)]; }
  void count_message(Severity s) { ++counts_[static_cast<std::size_t>(s)]; }

  std::uint32_t find_memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags flags) const;
  VkFormat depth_format() const { return depth_format_; }

  // Record and submit a one-off command buffer, then wait for it.
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record);

 private:
  void create_instance(const ContextOptions& options);
  void choose_physical_device(const std::string& choice);
  void create_device(bool want_swapchain);
  void choose_depth_format();
  void destroy();

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queue_family_ = 0;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  VkFormat depth_format_ = VK_FORMAT_UNDEFINED;
  std::array<std::uint64_t, 4> counts_{};
};

// "KEYFRAMER_VALIDATE=1" in the environment turns validation on.
bool validation_requested_by_environment();

}  // namespace kf
