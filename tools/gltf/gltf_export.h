#pragma once
// glTF 2.0 export: the scene's nodes under their own names, the meshes with their colours as materials, and one
// animation whose LINEAR channels reproduce playback (keyframe i at i * S / 60 s; Catmull-Rom baked per step).
#include <cstdint>
#include <string>
#include <vector>

#include "engine/anim/animation_file.h"

namespace kf {

struct GltfFile {
  std::string json;                  // the glTF JSON (for .gltf, with the buffer embedded as a data URI)
  std::vector<std::uint8_t> binary;  // the buffer's bytes
};

// Throws std::runtime_error when the animation has fewer than 4 keyframes.
GltfFile export_gltf(const Animation& anim, int steps_per_segment, bool embed_buffer);

// The whole file: a .glb container (JSON and BIN chunks) or a .gltf text.
std::vector<std::uint8_t> gltf_file_bytes(const Animation& anim, int steps_per_segment, bool binary_container);

std::string base64(const std::vector<std::uint8_t>& bytes);

// The samples an export writes (docs/formats.md, "glTF out"): keyframe j at C_j / 60 s where playback is linear
// between keyframes, every playback step of a segment that eases or curves; the last keyframe at C_{n-1} / 60 s.
struct GltfSamples {
  std::vector<double> times;  // seconds
  std::vector<Frame> frames;
};
GltfSamples gltf_samples(const Animation& anim, int steps_per_segment);
// Node `node`'s translations (x y z) and rotations (x y z w, each on its neighbour's hemisphere) at the samples.
struct GltfChannelValues {
  std::vector<float> t, q;
};
GltfChannelValues gltf_channel_values(const std::vector<Frame>& frames, std::size_t node);

}  // namespace kf
