#pragma once
// The meshes of a scene of your own, on the CPU, as the renderer takes them (docs/manual.md, "A scene of your
// own"): triangle primitives in one vertex layout (skinned or not), materials (a linear colour factor and an
// sRGB texture), images decoded to RGBA, skins and the nodes that carry them.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace kf {

// A vertex of a scene mesh. A mesh without a skin has joints (0, 0, 0, 0) and weights (1, 0, 0, 0): its one
// matrix is its node's world matrix. `pick_joint` is the joint with the largest weight (the lowest index on a tie).
struct MeshVertex {
  float position[3];
  float normal[3];
  float uv[2];
  std::uint32_t joints[4];
  float weights[4];
  std::uint32_t pick_joint;
};

struct MeshPrimitive {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles
  int material = -1;                   // -1: white
};

struct MeshMaterial {
  glm::vec4 colour{1.0f};  // baseColorFactor, linear
  int image = -1;          // baseColorTexture's image; -1: none
  bool nearest = false;    // its sampler magnifies NEAREST (else LINEAR); it repeats
};

struct MeshImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // sRGB-encoded, top row first
};

struct MeshSkin {
  std::vector<std::size_t> joints;       // frame indices
  std::vector<glm::dmat4> inverse_bind;  // one per joint
};

// A node that draws a mesh: its frame index, the primitives (indices into MeshSet::primitives) and its skin.
struct MeshInstance {
  std::size_t node = 0;
  std::vector<std::size_t> primitives;
  int skin = -1;
};

struct MeshSet {
  std::vector<MeshPrimitive> primitives;
  std::vector<MeshMaterial> materials;
  std::vector<MeshImage> images;
  std::vector<MeshSkin> skins;
  std::vector<MeshInstance> instances;
  std::uint64_t serial = 0;  // unique per set read: what the renderer's uploads are keyed on
};

// One primitive to draw: its vertices go through joint_matrices[joint_base + joint]; pick ids from pick_base.
struct MeshDraw {
  std::uint32_t primitive = 0;
  std::uint32_t joint_base = 0;
  std::uint32_t pick_base = 0;  // 0: not picked (ghosts)
  glm::vec4 tint{1.0f};         // multiplies the material's colour; a ghost's tint replaces it (a < 1)
  bool ghost = false;
};

}  // namespace kf
