#include "engine/render/context.h"

#include <dlfcn.h>
#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "engine/render/vk_check.h"

namespace kf {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* kNoDeviceHint =
    "no usable Vulkan device; for software rendering install Debian's mesa-vulkan-drivers (lavapipe)";

VKAPI_ATTR VkBool32 VKAPI_CALL debug_callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* ctx = static_cast<VulkanContext*>(user);
  Severity s = Severity::verbose;
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) s = Severity::error;
  else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) s = Severity::warning;
  else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT) s = Severity::info;
  ctx->count_message(s, data && data->pMessage ? data->pMessage : "");
  return VK_FALSE;
}

// Sanitizer builds only: keep the driver and layer libraries mapped after the loader closes them, so that
// LeakSanitizer can name them and tests/lsan.supp can suppress what they leak (and nothing else).
#if defined(__SANITIZE_ADDRESS__)
#define KF_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define KF_ADDRESS_SANITIZER 1
#endif
#endif
void pin_vulkan_libraries_for_leak_reports() {
#ifdef KF_ADDRESS_SANITIZER
  for (const char* lib : {"libvulkan_lvp.so", "libVkLayer_khronos_validation.so"}) {
    dlopen(lib, RTLD_NOW | RTLD_NODELETE);
  }
#endif
}

bool instance_extension_available(const char* name, const std::vector<const char*>& layers) {
  auto offered_by = [&](const char* layer) {
    std::uint32_t count = 0;
    if (vkEnumerateInstanceExtensionProperties(layer, &count, nullptr) != VK_SUCCESS) return false;
    std::vector<VkExtensionProperties> extensions(count);
    if (vkEnumerateInstanceExtensionProperties(layer, &count, extensions.data()) != VK_SUCCESS) return false;
    for (const auto& e : extensions) {
      if (std::strcmp(e.extensionName, name) == 0) return true;
    }
    return false;
  };
  if (offered_by(nullptr)) return true;
  for (const char* layer : layers) {
    if (offered_by(layer)) return true;
  }
  return false;
}

bool env_set(const char* name) {
  const char* v = std::getenv(name);
  return v && *v && std::strcmp(v, "0") != 0;
}

bool layer_available(const char* name) {
  std::uint32_t count = 0;
  if (vkEnumerateInstanceLayerProperties(&count, nullptr) != VK_SUCCESS) return false;
  std::vector<VkLayerProperties> layers(count);
  if (vkEnumerateInstanceLayerProperties(&count, layers.data()) != VK_SUCCESS) return false;
  for (const auto& l : layers) {
    if (std::strcmp(l.layerName, name) == 0) return true;
  }
  return false;
}

int type_rank(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

}  // namespace

bool validation_requested_by_environment() { return env_set("KEYFRAMER_VALIDATE"); }

bool layers_requested_by_environment() {
  return env_set("VK_INSTANCE_LAYERS") || env_set("VK_LOADER_LAYERS_ENABLE") ||
         env_set("ENABLE_VULKAN_RENDERDOC_CAPTURE");
}

bool debug_names_requested_by_environment() {
  return env_set("KEYFRAMER_DEBUG_NAMES") || env_set("VK_INSTANCE_LAYERS") ||
         env_set("ENABLE_VULKAN_RENDERDOC_CAPTURE");
}

VkDevice device_of(const VulkanContext& ctx) { return ctx.device(); }

void set_debug_name(const VulkanContext& ctx, VkObjectType type, std::uint64_t handle, const char* name) {
  ctx.set_object_name(type, handle, name);
}

void VulkanContext::count_message(Severity s, const char* text) {
  ++counts_[static_cast<std::size_t>(s)];
  if (on_message_) on_message_(static_cast<int>(s), text);
  if (s >= Severity::warning) {
    std::fprintf(stderr, "vulkan validation %s: %s\n", s == Severity::error ? "error" : "warning", text);
  }
}

void VulkanContext::set_object_name(VkObjectType type, std::uint64_t handle, const char* name) const {
  if (!set_name_ || handle == 0) return;
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name;
  set_name_(device_.get(), &info);  // a name is a hint: its result changes nothing
}

void VulkanContext::begin_label(VkCommandBuffer cmd, const char* label) const {
  if (!begin_label_) return;
  VkDebugUtilsLabelEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
  info.pLabelName = label;
  begin_label_(cmd, &info);
}

void VulkanContext::end_label(VkCommandBuffer cmd) const {
  if (end_label_) end_label_(cmd);
}

namespace {

// A software driver (lavapipe) allocates and frees its vertex and bin buffers on every draw. glibc hands a freed
// heap top back to the kernel past 128 KiB, and each page then faults back in on the next frame: on the 2-core
// machine of BENCHMARKS.md that was a third of a 2,000-robot frame (perf: the kernel's page-fault path). The
// process keeps up to 256 MiB of freed memory instead (and serves blocks up to 32 MiB from the heap), set once
// for every program that renders. The peak resident size is unchanged; what was freed stays resident.
void keep_freed_memory() {
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
  });
}

}  // namespace

VulkanContext::VulkanContext(const ContextOptions& options) : on_message_(options.on_message) {
  pin_vulkan_libraries_for_leak_reports();
  keep_freed_memory();
  create_instance(options);
  choose_physical_device(options.device);
  create_device(options.want_swapchain);
  load_debug_utils();
  choose_depth_format();
}

void VulkanContext::create_instance(const ContextOptions& options) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "Keyframer";
  app.applicationVersion = VK_MAKE_VERSION(0, 1, 0);
  app.pEngineName = "Keyframer";
  app.apiVersion = VK_API_VERSION_1_1;

  std::vector<const char*> extensions = options.instance_extensions;
  std::vector<const char*> layers;
  if (options.validate) {
    if (!layer_available(kValidationLayer)) {
      throw NoVulkanDevice(std::string("validation was asked for but ") + kValidationLayer +
                           " is not installed (Debian package vulkan-validationlayers)");
    }
    layers.push_back(kValidationLayer);
  }
  const bool want_names = options.validate || options.debug_names || debug_names_requested_by_environment();
  debug_utils_enabled_ =
      options.validate || (want_names && instance_extension_available(VK_EXT_DEBUG_UTILS_EXTENSION_NAME, layers));
  if (debug_utils_enabled_) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

  VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = debug_callback;
  messenger_info.pUserData = this;

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  if (options.validate) info.pNext = &messenger_info;  // also covers instance creation itself
  // KEYFRAMER_SYNC_VALIDATION=1 adds synchronization validation (one CI pass runs the tests so).
  const VkValidationFeatureEnableEXT sync_enable = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  const char* sync_env = std::getenv("KEYFRAMER_SYNC_VALIDATION");
  if (options.validate && sync_env && std::strcmp(sync_env, "1") == 0) {
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = &sync_enable;
    messenger_info.pNext = &features;
  }

  VkInstance instance = VK_NULL_HANDLE;
  try {
    checked_creation("the Vulkan instance", [&] { return vkCreateInstance(&info, nullptr, &instance); });
  } catch (const VulkanError& e) {
    if (e.result() == VK_ERROR_INCOMPATIBLE_DRIVER || e.result() == VK_ERROR_INITIALIZATION_FAILED) {
      throw NoVulkanDevice(kNoDeviceHint);
    }
    throw;
  }
  instance_ = OwnedInstance(nullptr, instance);

  if (options.validate) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) throw VulkanError("vkCreateDebugUtilsMessengerEXT is missing", VK_ERROR_EXTENSION_NOT_PRESENT);
    messenger_info.pNext = nullptr;  // the validation features belonged to the instance's chain only
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    checked_creation("the debug messenger", [&] { return create(instance, &messenger_info, nullptr, &messenger); });
    messenger_ = OwnedMessenger(instance, messenger);
  }
}

std::string DeviceChoice::name() const {
  switch (kind) {
    case Kind::automatic: return "auto";
    case Kind::cpu: return "lavapipe";
    case Kind::index: break;
  }
  return std::to_string(index);
}

void VulkanContext::choose_physical_device(const DeviceChoice& choice) {
  std::uint32_t count = 0;
  VK_CHECK(vkEnumeratePhysicalDevices(instance_.get(), &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  VK_CHECK(vkEnumeratePhysicalDevices(instance_.get(), &count, devices.data()));

  auto graphics_family = [](VkPhysicalDevice d) -> int {
    std::uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(d, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(d, &n, families.data());
    for (std::uint32_t i = 0; i < n; ++i) {
      if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) return static_cast<int>(i);
    }
    return -1;
  };

  int best = -1;
  int best_rank = 1 << 30;
  for (std::size_t i = 0; i < devices.size(); ++i) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(devices[i], &p);
    if (graphics_family(devices[i]) < 0) continue;
    int rank = type_rank(p.deviceType);
    if (choice.kind == DeviceChoice::Kind::cpu) {
      if (p.deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU) continue;
    } else if (choice.kind == DeviceChoice::Kind::index) {
      if (choice.index != i) continue;
      rank = 0;
    }
    if (rank < best_rank) {
      best = static_cast<int>(i);
      best_rank = rank;
    }
  }
  if (best < 0) {
    if (choice.kind == DeviceChoice::Kind::automatic || devices.empty()) throw NoVulkanDevice(kNoDeviceHint);
    throw NoVulkanDevice("no Vulkan device matches --device " + choice.name() + " (" + std::to_string(devices.size()) +
                         " found; use auto, lavapipe or an index from 0 to " + std::to_string(devices.size() - 1) +
                         ")");
  }
  physical_ = devices[static_cast<std::size_t>(best)];
  queue_family_ = static_cast<std::uint32_t>(graphics_family(physical_));
  vkGetPhysicalDeviceProperties(physical_, &properties_);
}

void VulkanContext::create_device(bool want_swapchain) {
  VkPhysicalDeviceFeatures supported{};
  vkGetPhysicalDeviceFeatures(physical_, &supported);
  if (!supported.fillModeNonSolid) {
    throw NoVulkanDevice(device_name() + " lacks fillModeNonSolid, which the arcball's wireframe needs");
  }
  VkPhysicalDeviceFeatures features{};
  features.fillModeNonSolid = VK_TRUE;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;

  std::vector<const char*> extensions;
  if (want_swapchain) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  std::uint32_t count = 0;
  vkEnumerateDeviceExtensionProperties(physical_, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> offered(count);
  vkEnumerateDeviceExtensionProperties(physical_, nullptr, &count, offered.data());
  const bool host_memory = properties_.apiVersion >= VK_API_VERSION_1_1 &&
                           std::any_of(offered.begin(), offered.end(), [](const VkExtensionProperties& e) {
                             return std::strcmp(e.extensionName, VK_EXT_EXTERNAL_MEMORY_HOST_EXTENSION_NAME) == 0;
                           });
  if (host_memory) extensions.push_back(VK_EXT_EXTERNAL_MEMORY_HOST_EXTENSION_NAME);

  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue_info;
  info.pEnabledFeatures = &features;
  info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VkDevice device = VK_NULL_HANDLE;
  checked_creation("the Vulkan device", [&] { return vkCreateDevice(physical_, &info, nullptr, &device); });
  device_ = OwnedDevice(nullptr, device);
  vkGetDeviceQueue(device, queue_family_, 0, &queue_);
  if (host_memory) {
    get_host_pointer_properties_ = reinterpret_cast<PFN_vkGetMemoryHostPointerPropertiesEXT>(
        vkGetDeviceProcAddr(device, "vkGetMemoryHostPointerPropertiesEXT"));
    VkPhysicalDeviceExternalMemoryHostPropertiesEXT host{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_EXTERNAL_MEMORY_HOST_PROPERTIES_EXT};
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props.pNext = &host;
    vkGetPhysicalDeviceProperties2(physical_, &props);
    host_pointer_alignment_ = host.minImportedHostPointerAlignment;
  }
}

std::uint32_t VulkanContext::host_pointer_memory_types(const void* pointer) const {
  if (!get_host_pointer_properties_) return 0;
  VkMemoryHostPointerPropertiesEXT props{VK_STRUCTURE_TYPE_MEMORY_HOST_POINTER_PROPERTIES_EXT};
  if (get_host_pointer_properties_(device(), VK_EXTERNAL_MEMORY_HANDLE_TYPE_HOST_ALLOCATION_BIT_EXT, pointer, &props) !=
      VK_SUCCESS) {
    return 0;
  }
  return props.memoryTypeBits;
}

void VulkanContext::load_debug_utils() {
  if (!debug_utils_enabled_) return;
  set_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
      vkGetInstanceProcAddr(instance_.get(), "vkSetDebugUtilsObjectNameEXT"));
  begin_label_ = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
      vkGetInstanceProcAddr(instance_.get(), "vkCmdBeginDebugUtilsLabelEXT"));
  end_label_ = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
      vkGetInstanceProcAddr(instance_.get(), "vkCmdEndDebugUtilsLabelEXT"));
  if (!begin_label_ || !end_label_) begin_label_ = nullptr, end_label_ = nullptr;
  set_debug_name(*this, VK_OBJECT_TYPE_QUEUE, reinterpret_cast<std::uint64_t>(queue_), "graphics_queue");
}

void VulkanContext::choose_depth_format() {
  for (VkFormat f : {VK_FORMAT_D32_SFLOAT, VK_FORMAT_X8_D24_UNORM_PACK32, VK_FORMAT_D16_UNORM}) {
    VkFormatProperties p;
    vkGetPhysicalDeviceFormatProperties(physical_, f, &p);
    if (p.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) {
      depth_format_ = f;
      return;
    }
  }
  throw VulkanError("no depth format is supported", VK_ERROR_FORMAT_NOT_SUPPORTED);
}

std::uint32_t VulkanContext::find_memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags flags,
                                              VkMemoryPropertyFlags preferred) const {
  VkPhysicalDeviceMemoryProperties mem;
  vkGetPhysicalDeviceMemoryProperties(physical_, &mem);
  const VkMemoryPropertyFlags best = flags | preferred;
  for (std::uint32_t i = 0; preferred && i < mem.memoryTypeCount; ++i) {
    if ((type_bits & (1u << i)) && (mem.memoryTypes[i].propertyFlags & best) == best) return i;
  }
  for (std::uint32_t i = 0; i < mem.memoryTypeCount; ++i) {
    if ((type_bits & (1u << i)) && (mem.memoryTypes[i].propertyFlags & flags) == flags) return i;
  }
  throw VulkanError("no suitable memory type", VK_ERROR_OUT_OF_DEVICE_MEMORY);
}

}  // namespace kf
