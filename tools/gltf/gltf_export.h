#pragma once
// glTF 2.0 export: the scene's nodes under their own names, the meshes with their colours as materials, and one
// animation whose LINEAR channels reproduce playback (keyframe i at i * S / 60 s; Catmull-Rom baked per step).
#include <cstdint>
#include <functional>
#include <map>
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
// Where keyframes leave nodes out, each node's channels hold only its own keys' times: C_j for each of its keys,
// plus every step of a span between two of its keys that eases, curves or is Catmull-Rom; a node without keys
// has no channel. `node_samples` then says which samples (indices into times) each node's channels use; it is
// empty when every keyframe holds every node, and every node uses every sample.
struct GltfSamples {
  std::vector<double> times;  // seconds
  std::vector<Frame> frames;
  std::vector<std::vector<std::size_t>> node_samples;
};
GltfSamples gltf_samples(const Animation& anim, int steps_per_segment);
// The samples node `node`'s channels use: all of them, or its own (empty: it has no channel).
std::vector<std::size_t> samples_of_node(const GltfSamples& samples, std::size_t node);
// The input accessor of a set of samples, one per distinct set (one in all where every keyframe holds every node):
// `make` writes the set's times (seconds) as an accessor and returns its index. Both exports write through it.
class GltfInputs {
 public:
  GltfInputs(const GltfSamples& samples, std::function<int(const std::vector<float>&)> make)
      : samples_(samples), make_(std::move(make)) {}
  int of(const std::vector<std::size_t>& at);

 private:
  const GltfSamples& samples_;
  std::function<int(const std::vector<float>&)> make_;
  std::map<std::vector<std::size_t>, int> made_;
};
// Node `node`'s translations (x y z) and rotations (x y z w, each on its neighbour's hemisphere) at the samples
// `at` (indices into frames).
struct GltfChannelValues {
  std::vector<float> t, q;
};
GltfChannelValues gltf_channel_values(const std::vector<Frame>& frames, std::size_t node,
                                      const std::vector<std::size_t>& at);

}  // namespace kf
