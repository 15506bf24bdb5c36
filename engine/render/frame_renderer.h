#pragma once
// What the editor and the script runner ask of a renderer, with no Vulkan in sight: a frame described as a draw
// list and a view, rendered to an image or probed for a pick id. The Vulkan OffscreenRenderer implements it;
// the unit tests use a fake, so the editor's rules run without a device.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "engine/image/image.h"
#include "engine/render/device.h"
#include "engine/scene/scene.h"

namespace kf {

inline constexpr double kNearPlane = 0.1;
inline constexpr double kFarPlane = 50.0;
// The arcball's wireframe, and the lines drawn over the scene in its colour (the bones' dots and lines).
inline constexpr glm::dvec3 kArcballColour{0.27, 0.82, 0.35};

struct FrameDesc {
  const std::vector<DrawItem>* items = nullptr;
  glm::dmat4 view{1.0};               // world to eye: the inverse of the eye's world RBT
  bool solid = false;                 // 'f': unlit
  std::optional<glm::dmat4> arcball;  // the wireframe sphere's model matrix, when one is drawn
  // Onion skins: drawn after everything else, translucent (ghost_alpha), depth-tested, writing no depth. Like
  // markers and lines, never in the pick pass.
  const std::vector<DrawItem>* ghosts = nullptr;
  double ghost_alpha = 0.35;
  // Opaque shapes that are not part of the scene (a motion trail's keyframe dots), shaded as the scene is.
  const std::vector<DrawItem>* markers = nullptr;
  // Polylines in world space (motion trails, an IK drag's chain), one plain colour each, depth-tested unless over.
  struct Polyline {
    const std::vector<glm::vec3>* points = nullptr;
    glm::dvec3 colour{1.0};
    bool over = false;  // drawn over the scene (no depth test), after the depth-tested lines
  };
  std::vector<Polyline> lines;
  // A scene of your own (engine/scene/mesh_set.h): its meshes, the primitives to draw, their onion-skin ghosts
  // (drawn with the shape ghosts), and the matrices both are skinned by. The set is the same object for as long as
  // the scene is open: the renderer uploads it once.
  const MeshSet* mesh_set = nullptr;
  const std::vector<MeshDraw>* mesh_draws = nullptr;
  const std::vector<MeshDraw>* mesh_ghosts = nullptr;
  const std::vector<glm::mat4>* joint_matrices = nullptr;
};

// The scene's shapes and meshes into `desc` (the draws must outlive it).
inline void describe_draws(const SceneDraws& draws, const Scene& scene, FrameDesc& desc) {
  desc.items = &draws.items;
  if (!scene.meshes) return;
  desc.mesh_set = scene.meshes.get();
  desc.mesh_draws = &draws.meshes;
  desc.joint_matrices = &draws.joint_matrices;
}

// The eye's projection for an image of width x height (docs/manual.md, "The screen"): the one home of the field
// of view, the aspect and the clip planes; `keyframer-gltf` exports the same camera.
struct Projection {
  double fovy_degrees;
  double aspect;
  double near_plane;
  double far_plane;
};
Projection projection_for(int width, int height);
// The same, as a matrix for Vulkan's clip space (y down, depth 0..1).
glm::dmat4 projection_matrix(int width, int height);

struct ImageSize {
  int width = 0;
  int height = 0;
};

class FrameRenderer {
 public:
  virtual ~FrameRenderer() = default;
  // The frame as 8-bit sRGB RGBA, top row first, at the current size.
  virtual RgbaImage render(const FrameDesc& frame) = 0;
  // The pick id at pixel (x, y), origin top left; 0 for nothing (and outside the image).
  virtual std::uint32_t pick(const FrameDesc& frame, int x, int y) = 0;
  virtual void resize(int width, int height) = 0;
  virtual ImageSize size() const = 0;
  // The largest image this renderer can make (the device's framebuffer limits).
  virtual ImageSize max_size() const = 0;
};

}  // namespace kf
