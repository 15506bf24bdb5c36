#pragma once
// Frame manifests (docs/formats.md, "Frame manifests"): for every frame of a render, its step and the SHA-256 of the
// PNG's bytes and of the raw pixels, with what made it (size, view, the animation's hash, the Vulkan device and
// driver), so render-farm parts can prove they equal one whole run without copying images.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/image/image.h"

namespace kf {

std::string sha256_hex(std::string_view bytes);
std::string pixels_sha256(const RgbaImage& image);

struct ManifestFrame {
  std::int64_t frame = 0;  // the file's number (frame_NNNNN.png)
  std::int64_t step = 0;   // the timeline step it shows
  std::string png_sha256, pixels_sha256;
  bool operator==(const ManifestFrame&) const = default;
};

struct Manifest {
  std::string animation;  // the path the render read
  std::string animation_sha256;
  std::string scene;  // a scene of your own's glTF file (absolute), "" for the robots
  int width = 0, height = 0;
  std::string view = "sky";
  int steps_per_segment = 0;
  std::string interpolation = "linear";
  bool onion = false;
  std::vector<std::string> trails;
  std::optional<int> loops;
  std::string device;  // VkPhysicalDeviceProperties::deviceName
  std::uint32_t driver_version = 0;
  std::string vulkan_api;             // "1.3.255"
  std::vector<ManifestFrame> frames;  // in frame order
};

// Atomic. Throws FileError.
void write_manifest(const std::string& path, const Manifest& manifest);
// Throws FileError: one line naming the file and what is wrong.
Manifest read_manifest(const std::string& path);

}  // namespace kf
