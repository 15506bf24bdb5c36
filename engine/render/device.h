#pragma once
// What a program says and hears about its Vulkan device without seeing Vulkan: the --device choice and the
// failures of a device. The command line (engine/cli) and the editor use these; engine/render/context.h, the
// only place that chooses a device, includes them.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace kf {

// Which device to use (--device, parsed by parse_device_choice): auto prefers a discrete GPU, then an integrated
// one, then any other, then the CPU; cpu asks for the CPU device (lavapipe); index is a place in Vulkan's list.
struct DeviceChoice {
  enum class Kind { automatic, cpu, index };
  Kind kind = Kind::automatic;
  std::uint32_t index = 0;
  std::string name() const;  // as the user wrote it: auto, lavapipe or N
};

// A failure of the device behind a FrameRenderer (VulkanError, engine/render/vk_check.h, is one): never the fault
// of an editor's input, so the editor passes it on to the app, which handles a lost device.
class DeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  virtual bool device_lost() const { return false; }
};

// No usable Vulkan device, or no Vulkan at all: one clear line for the user.
class NoVulkanDevice : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace kf
