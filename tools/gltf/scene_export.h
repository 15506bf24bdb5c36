#pragma once
// glTF out of a scene of your own (docs/formats.md, "glTF out"): the scene's file as it was (nodes, meshes, skins,
// materials, images, cameras, its other animations) with the keyframes as one more animation, sampled as the
// robots' export samples them, replacing an animation of the same name.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/anim/animation_file.h"
#include "engine/scene/scene.h"

namespace kf {

// Buffers are embedded (a .glb's first in its binary chunk, any other as a data URI); an image a data URI held is put
// into the first buffer; an external image's URI is rewritten relative to `output_path`'s folder (kept as it is
// when `output_path` is empty). Throws FileError (the scene file cannot be read again) or std::runtime_error (fewer
// than 4 keyframes).
std::vector<std::uint8_t> scene_gltf_bytes(const Scene& scene, const Animation& anim, int steps_per_segment,
                                           const std::string& animation_name, bool binary_container,
                                           const std::string& output_path = {});
// The same from the scene file's bytes as given (the scene fuzzer's, which has no file): `scene.source` still names
// it in messages and is the folder an external image's URI is relative to.
std::vector<std::uint8_t> scene_gltf_bytes_from(const std::string& source_bytes, const Scene& scene,
                                                const Animation& anim, int steps_per_segment,
                                                const std::string& animation_name, bool binary_container,
                                                const std::string& output_path = {});

}  // namespace kf
