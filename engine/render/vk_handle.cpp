#include "engine/render/vk_handle.h"

#include <atomic>
#include <cstdlib>

namespace kf {

namespace {

std::atomic<long long> creations{0};
std::atomic<long long> fail_at{-1};  // the creation number that fails; -1: read the environment first

long long environment_fail_at() {
  const char* n = std::getenv("KEYFRAMER_FAIL_CREATE_AT");
  return n ? std::atoll(n) : 0;
}

}  // namespace

bool creation_should_fail() {
  long long expected = -1;
  fail_at.compare_exchange_strong(expected, environment_fail_at());
  const long long n = ++creations;
  const long long target = fail_at.load();
  return target > 0 && n == target;
}

namespace test_hooks {
long long fail_creation_at(long long n) {
  const long long seen = creations.load();
  fail_at = n > 0 ? seen + n : 0;
  return seen;
}
}  // namespace test_hooks

void destroy_instance(std::nullptr_t, VkInstance instance, const VkAllocationCallbacks* allocator) {
  vkDestroyInstance(instance, allocator);
}

VkResult wait_device_idle(VkDevice device) {
  return vkDeviceWaitIdle(device);  // the program's only wait for the whole device
}

void destroy_device(std::nullptr_t, VkDevice device, const VkAllocationCallbacks* allocator) {
  // Nothing the device made is in use when it goes. A lost device answers at once; its result changes nothing
  // about what may be destroyed next.
  (void)wait_device_idle(device);
  vkDestroyDevice(device, allocator);
}

void destroy_debug_messenger(VkInstance instance, VkDebugUtilsMessengerEXT messenger,
                             const VkAllocationCallbacks* allocator) {
  const auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
  if (destroy) destroy(instance, messenger, allocator);
}

}  // namespace kf
