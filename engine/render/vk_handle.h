#pragma once
// One move-only owner for every Vulkan handle, the instance and the device included: no hand-written destroy
// sequences, and a constructor that throws part way destroys what its members already own. Device objects are made
// with `create_owned`, which checks the result, names the object for validation messages and capture tools, and
// passes the creation fault hook (docs/architecture.md, "Faults"); every other creation and allocation passes the
// hook through `checked_creation`.
#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include "engine/render/vk_check.h"

namespace kf {

static_assert(sizeof(void*) == 8, "handle types are told apart by type: needs 64-bit Vulkan handles");

class VulkanContext;

// Parent: what the handle is destroyed through (a VkDevice, a VkInstance, or nothing for the instance and the device
// themselves).
template <typename Parent, typename T, void (*Destroy)(Parent, T, const VkAllocationCallbacks*)>
class Owner {
 public:
  using handle_type = T;
  Owner() = default;
  Owner(Parent parent, T handle) noexcept : parent_(parent), handle_(handle) {}
  ~Owner() { reset(); }
  Owner(Owner&& o) noexcept : parent_(o.parent_), handle_(std::exchange(o.handle_, VK_NULL_HANDLE)) {}
  Owner& operator=(Owner&& o) noexcept {
    if (this != &o) {
      reset();
      parent_ = o.parent_;
      handle_ = std::exchange(o.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }
  Owner(const Owner&) = delete;
  Owner& operator=(const Owner&) = delete;

  T get() const { return handle_; }
  const T* address() const { return &handle_; }
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }
  void reset() noexcept {
    if (handle_ != VK_NULL_HANDLE) Destroy(parent_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }

 private:
  Parent parent_{};
  T handle_ = VK_NULL_HANDLE;
};

// What a VkDevice makes.
template <typename T, void (*Destroy)(VkDevice, T, const VkAllocationCallbacks*)>
using Owned = Owner<VkDevice, T, Destroy>;

// The instance, the device and what the instance makes (docs/architecture.md, "Faults"). The device waits until
// it is idle before it goes: the one place the program waits for the whole device (VulkanContext::wait_idle).
VkResult wait_device_idle(VkDevice device);
void destroy_instance(std::nullptr_t, VkInstance instance, const VkAllocationCallbacks* allocator);
void destroy_device(std::nullptr_t, VkDevice device, const VkAllocationCallbacks* allocator);
void destroy_debug_messenger(VkInstance instance, VkDebugUtilsMessengerEXT messenger,
                             const VkAllocationCallbacks* allocator);
using OwnedInstance = Owner<std::nullptr_t, VkInstance, destroy_instance>;
using OwnedDevice = Owner<std::nullptr_t, VkDevice, destroy_device>;
using OwnedMessenger = Owner<VkInstance, VkDebugUtilsMessengerEXT, destroy_debug_messenger>;
using OwnedSurface = Owner<VkInstance, VkSurfaceKHR, vkDestroySurfaceKHR>;

using OwnedBuffer = Owned<VkBuffer, vkDestroyBuffer>;
using OwnedImage = Owned<VkImage, vkDestroyImage>;
using OwnedImageView = Owned<VkImageView, vkDestroyImageView>;
using OwnedMemory = Owned<VkDeviceMemory, vkFreeMemory>;
using OwnedFence = Owned<VkFence, vkDestroyFence>;
using OwnedSemaphore = Owned<VkSemaphore, vkDestroySemaphore>;
using OwnedCommandPool = Owned<VkCommandPool, vkDestroyCommandPool>;
using OwnedRenderPass = Owned<VkRenderPass, vkDestroyRenderPass>;
using OwnedFramebuffer = Owned<VkFramebuffer, vkDestroyFramebuffer>;
using OwnedPipeline = Owned<VkPipeline, vkDestroyPipeline>;
using OwnedPipelineLayout = Owned<VkPipelineLayout, vkDestroyPipelineLayout>;
using OwnedShaderModule = Owned<VkShaderModule, vkDestroyShaderModule>;
using OwnedDescriptorPool = Owned<VkDescriptorPool, vkDestroyDescriptorPool>;
using OwnedDescriptorSetLayout = Owned<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using OwnedSampler = Owned<VkSampler, vkDestroySampler>;
using OwnedSwapchain = Owned<VkSwapchainKHR, vkDestroySwapchainKHR>;

// The VkObjectType of each handle type, for debug names.
template <typename T>
struct ObjectTypeOf;
#define KF_OBJECT_TYPE(T, E)                 \
  template <>                                \
  struct ObjectTypeOf<T> {                   \
    static constexpr VkObjectType value = E; \
  };
KF_OBJECT_TYPE(VkBuffer, VK_OBJECT_TYPE_BUFFER)
KF_OBJECT_TYPE(VkImage, VK_OBJECT_TYPE_IMAGE)
KF_OBJECT_TYPE(VkImageView, VK_OBJECT_TYPE_IMAGE_VIEW)
KF_OBJECT_TYPE(VkDeviceMemory, VK_OBJECT_TYPE_DEVICE_MEMORY)
KF_OBJECT_TYPE(VkFence, VK_OBJECT_TYPE_FENCE)
KF_OBJECT_TYPE(VkSemaphore, VK_OBJECT_TYPE_SEMAPHORE)
KF_OBJECT_TYPE(VkCommandPool, VK_OBJECT_TYPE_COMMAND_POOL)
KF_OBJECT_TYPE(VkCommandBuffer, VK_OBJECT_TYPE_COMMAND_BUFFER)
KF_OBJECT_TYPE(VkRenderPass, VK_OBJECT_TYPE_RENDER_PASS)
KF_OBJECT_TYPE(VkFramebuffer, VK_OBJECT_TYPE_FRAMEBUFFER)
KF_OBJECT_TYPE(VkPipeline, VK_OBJECT_TYPE_PIPELINE)
KF_OBJECT_TYPE(VkPipelineLayout, VK_OBJECT_TYPE_PIPELINE_LAYOUT)
KF_OBJECT_TYPE(VkShaderModule, VK_OBJECT_TYPE_SHADER_MODULE)
KF_OBJECT_TYPE(VkDescriptorPool, VK_OBJECT_TYPE_DESCRIPTOR_POOL)
KF_OBJECT_TYPE(VkDescriptorSetLayout, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT)
KF_OBJECT_TYPE(VkDescriptorSet, VK_OBJECT_TYPE_DESCRIPTOR_SET)
KF_OBJECT_TYPE(VkSampler, VK_OBJECT_TYPE_SAMPLER)
KF_OBJECT_TYPE(VkSwapchainKHR, VK_OBJECT_TYPE_SWAPCHAIN_KHR)
#undef KF_OBJECT_TYPE

// Names `handle` when the context has debug names on (validation or a capture tool); otherwise does nothing.
void set_debug_name(const VulkanContext& ctx, VkObjectType type, std::uint64_t handle, const char* name);
template <typename T>
void set_debug_name(const VulkanContext& ctx, T handle, const char* name) {
  set_debug_name(ctx, ObjectTypeOf<T>::value, reinterpret_cast<std::uint64_t>(handle), name);
}

// The creation fault hook: true when this creation is the one to fail (KEYFRAMER_FAIL_CREATE_AT=N fails the N-th
// creation in the process, counted from 1: the instance is the first; the test hook `fail_creation_at` too).
bool creation_should_fail();
namespace test_hooks {
// Fail the n-th creation from now (1 = the next one); 0 turns the hook off. Returns the creations counted so far.
long long fail_creation_at(long long n);
}  // namespace test_hooks

VkDevice device_of(const VulkanContext& ctx);

// A creation (or an allocation) through the fault hook: `create()` unless this is the one to fail, which then
// fails as out of memory. Anything but VK_SUCCESS throws VulkanError("creating NAME failed: RESULT").
template <typename Create>
void checked_creation(const char* name, Create create) {
  VkResult r = VK_ERROR_OUT_OF_DEVICE_MEMORY;
  if (!creation_should_fail()) r = create();
  if (r != VK_SUCCESS) throw VulkanError(std::string("creating ") + name + " failed: " + vk_result_name(r), r);
}

// `create(device, &info, nullptr, &handle)` into an owner: checked, named and open to the fault hook. A failure
// throws VulkanError("creating NAME failed: RESULT"): the name says which object, wherever it was made.
template <typename Owner, typename Info, typename Create>
Owner create_owned(const VulkanContext& ctx, Create create, const Info& info, const char* name) {
  typename Owner::handle_type handle = VK_NULL_HANDLE;
  checked_creation(name, [&] { return create(device_of(ctx), &info, nullptr, &handle); });
  set_debug_name(ctx, handle, name);
  return Owner(device_of(ctx), handle);
}

}  // namespace kf
