#pragma once
// Mesh data on the CPU: the course's unit cube, 20 x 10 unit sphere and ground plane.
#include <cstdint>
#include <vector>

namespace kf {

struct Vertex {
  float position[3];
  float normal[3];
};

struct MeshData {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
};

MeshData make_cube();                          // side 1, one normal per face
MeshData make_sphere(int slices, int stacks);  // radius 1, poles on z, smooth normals
MeshData make_ground_plane();                  // x and z in [-1, 1] at y = 0, normal +y

inline constexpr int kSphereSlices = 20;
inline constexpr int kSphereStacks = 10;

}  // namespace kf
