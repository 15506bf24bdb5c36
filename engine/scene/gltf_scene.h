#pragma once
// A scene of your own (docs/manual.md, "A scene of your own"): a glTF 2.0 file's default scene (`scene`, else
// scene 0) read with tinygltf into a Scene: the sky camera and the ground, then the file's nodes in depth-first
// pre-order under the names of engine/scene/gltf_nodes.h, each node's T and R its RBT and S its file scale; its
// triangle meshes, materials, images and skins; its camera nodes as eyes.
#include <string>
#include <string_view>

#include "engine/io/file_io.h"
#include "engine/scene/scene.h"

namespace kf {

// One line: "PATH: what is wrong (naming the node, mesh or accessor)".
class SceneFileError : public FileError {
 public:
  using FileError::FileError;
};

// Budgets (docs/formats.md, "Limits"): a scene past one is refused in one line naming it rather than exhausting
// memory. The file with its external buffers and images (engine/scene/gltf_accessor.h's kMaxGltfBytes); the
// vertices and indices of every mesh as drawn (a strip or a fan as a list, a primitive without normals one vertex an
// index; a mesh once however many nodes draw it); the decoded pixels of the textures a drawn material uses (no
// other image is decoded); the joint matrices a frame computes (each skinned mesh instance's joints, 1 for another).
inline constexpr std::size_t kMaxSceneBytes = std::size_t{1} << 30;
inline constexpr std::size_t kMaxSceneVertices = 16'000'000;
inline constexpr std::size_t kMaxSceneIndices = 48'000'000;
inline constexpr std::size_t kMaxScenePixels = std::size_t{1} << 28;
inline constexpr std::size_t kMaxJointMatrices = 1'000'000;
struct SceneBudget {
  std::size_t vertices = kMaxSceneVertices;
  std::size_t indices = kMaxSceneIndices;
  std::size_t pixels = kMaxScenePixels;
  std::size_t joint_matrices = kMaxJointMatrices;
};

// Throws SceneFileError. `path` names the file in messages and resolves external buffers and images.
Scene read_gltf_scene(const std::string& path);
// `budget` is the defaults above but in tests (which try each limit small).
Scene parse_gltf_scene(std::string_view bytes, const std::string& path, const SceneBudget& budget = {});

// The scene a command line names: the robots for "", else the glTF file. Throws SceneFileError.
Scene load_scene(const std::string& path);

// The box around the scene as posed now (skinned meshes as posed; without meshes, the RBT nodes' origins but the
// sky's and the ground's), as the sky camera and the ground are placed by it at rest.
void scene_bounds(const Scene& scene, glm::dvec3& lo, glm::dvec3& hi);

}  // namespace kf
