#pragma once
// glTF 2.0 in (docs/formats.md, "glTF in"): one animation of a .gltf or .glb file read with tinygltf, its channels
// mapped by node name onto the scene's RBT nodes, and its time turned into keyframes at whole playback steps.
// LINEAR channels whose key times all lie on whole steps come back exactly, a keyframe at each distinct key time
// with per-segment steps; anything else (STEP, CUBICSPLINE, times between steps) is evaluated as the glTF
// specification's Appendix C says at every step, and keyframes are kept only where dropping them would move a
// node by more than the tolerance.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/anim/animation_file.h"

namespace kf {

struct GltfImportOptions {
  std::optional<std::string> animation;  // a name or an index; nothing: the first
  double step_tolerance = 1e-6;          // seconds: a key time this close to k / 60 s is on step k
  double tolerance = 1e-4;               // position units and radians, for dropping sampled keyframes
  // The pose of a node that no channel animates and the file does not have (by name): the scene's own. Without
  // it, the robots' rest pose (the identity for a node they lack).
  std::optional<Frame> rest;
};

struct GltfImport {
  Animation animation;
  std::string name;                // the animation's name ("" when it has none)
  int index = 0;                   // and its index in the file
  bool exact = false;              // keyframes at the key times (LINEAR on whole steps), not sampled
  std::int64_t steps = 0;          // the last step, C_{n-1}
  std::vector<std::string> notes;  // one line each: what was ignored (unknown nodes, scale, weights)
};

// Whether `text` is a glTF file: the GLB magic, or a JSON object with an "asset" key (and no keyframer format).
bool looks_like_gltf(std::string_view text);

// `path` names the file in messages and resolves external buffers. Throws AnimationFileError: one line naming
// the file, the animation and the channel or accessor.
GltfImport import_gltf(std::string_view bytes, const std::string& path, const std::vector<std::string>& nodes,
                       const GltfImportOptions& options = {});

}  // namespace kf
