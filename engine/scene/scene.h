#pragma once
// A scene: the tree of RBT nodes a Frame poses, whose eyes `v` cycles, and what is drawn. The robot scene
// (engine/scene/robot_scene.h) is one; a glTF file's scene (engine/scene/gltf_scene.h) is another. Both have the
// sky camera and the ground first.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scene/mesh_set.h"
#include "engine/scene/scene_graph.h"

namespace kf {

// Whose eye a frame is seen through: an index into Scene::eyes. 0 is the sky camera.
using View = std::size_t;
inline constexpr View kSkyView = 0;

struct Scene {
  std::shared_ptr<SgTransformNode> root;
  std::shared_ptr<SgRbtNode> sky;
  std::shared_ptr<SgRbtNode> ground;
  // The robot scene's two robots; null in a scene of your own.
  std::shared_ptr<SgRbtNode> robot1;
  std::shared_ptr<SgRbtNode> robot2;
  std::vector<std::shared_ptr<SgRbtNode>> rbt_nodes;  // in frame order
  std::vector<int> parents;      // for each RBT node, the frame index of the RBT node above it (-1: under the root)
  std::vector<SgRbtNode*> eyes;  // what `v` cycles: the sky camera first
  // A scene of your own: its meshes, skins, materials and images, shared by every copy of the scene; and the file.
  std::shared_ptr<const MeshSet> meshes;
  std::string source;           // the glTF file it was read from ("" for the robots)
  std::vector<int> gltf_nodes;  // for each RBT node, its glTF node index (-1: the sky, the ground, the robots')

  bool robots() const { return robot1 != nullptr; }
  std::vector<std::string> node_names() const;
  // A copy with nodes of its own (posing it leaves this one alone); meshes are shared.
  Scene clone() const;
};

// The frame index of a node by name, or nothing.
std::optional<std::size_t> frame_index_of(const Scene& scene, const std::string& name);
std::optional<std::size_t> frame_index_of(const Scene& scene, const SgRbtNode* node);

// The spelling of a view on command lines and in manifests: its eye's node name ("sky", "robot1", a camera node's).
std::string view_name(const Scene& scene, View view);
std::optional<View> view_from_name(const Scene& scene, std::string_view name);
SgRbtNode* eye_node(const Scene& scene, View view);
// "sky, robot1 or robot2": the views a command line may name.
std::string view_names(const Scene& scene);

// Where a node is in the world. `matrix` is the whole world matrix (scales included); `rigid` is its rigid part
// and `scale` the uniform scale above and at the node, exact where every scale on the way is uniform; otherwise
// `non_uniform` names the first node (from the root) whose scale is not, and `rigid` is only approximate.
struct WorldPlacement {
  glm::dmat4 matrix{1.0};
  RigTForm rigid;
  double scale = 1.0;
  const SgRbtNode* non_uniform = nullptr;
};
// Scale factors agree to 1e-5, relative (exported rigs carry factors such as 0.9999998): uniform. A zero scale is not
// (it hides what is below it, which no drag can move through).
bool uniform_scale(const Vec3& s);
// Every RBT node's placement, in frame order (parents come first in it).
void world_placements(const Scene& scene, std::vector<WorldPlacement>& out);
// The same for the scene posed by `frame` (one RBT per node), leaving the scene as it is.
void world_placements(const Scene& scene, const std::vector<RigTForm>& frame, std::vector<WorldPlacement>& out);
WorldPlacement world_placement(const Scene& scene, std::size_t index);

// What a trail follows with nothing picked: the robots, or each root node of a scene of your own whose subtree
// draws a mesh or holds a skin's joints.
std::vector<std::size_t> trail_roots(const Scene& scene);

// What a frame draws of a scene: shapes (the robots' parts, the ground) and mesh primitives with the matrices
// their vertices are skinned by, and which node each pick id belongs to.
struct SceneDraws {
  std::vector<DrawItem> items;
  std::vector<MeshDraw> meshes;
  std::vector<glm::mat4> joint_matrices;
  std::vector<const SgRbtNode*> mesh_pick_owner;  // pick id - items.size() - 1 -> the node it picks
  std::vector<WorldPlacement> placements;         // scratch: the nodes' world placements
};
// Fills `out` (reusing its storage) for the scene as posed now. Pick ids: 1 .. items.size() for the shapes, then
// one per mesh node, or per joint of a skin.
void collect_scene_draws(const Scene& scene, SceneDraws& out);
// The node a pick id picks (nothing for 0 or the ground).
const SgRbtNode* picked_node(const Scene& scene, const SceneDraws& draws, std::uint32_t id);

}  // namespace kf
