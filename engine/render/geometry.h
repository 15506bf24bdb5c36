#pragma once
// Mesh data on the CPU: the course's unit cube, 20 x 10 unit sphere and ground plane.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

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

// A mesh drawn as a wireframe through a line list, as polygon mode LINE with back faces culled draws it: the edges
// of the triangles that face the eye, each once (an edge two such triangles share is drawn by the first, in the
// direction it has there), in triangle order. Half the lines polygon mode rasterizes, and none of its
// triangle-to-line stage (lavapipe does that on the CPU). Edges are pairs of vertex indices.
class WireEdges {
 public:
  explicit WireEdges(const MeshData& mesh);
  // The front-facing triangles' edges under `model_view` (to eye space: the eye at the origin, a perspective
  // projection; counter-clockwise from outside is the front), as index pairs into `lines`, which it replaces.
  void front_lines(const glm::dmat4& model_view, std::vector<std::uint32_t>& lines);
  std::size_t edge_count() const { return drawn_.size(); }

 private:
  std::vector<glm::dvec3> positions_;
  std::vector<std::uint32_t> triangles_;  // three vertex indices a triangle
  std::vector<std::uint32_t> edge_of_;    // three edge numbers a triangle: (v0 v1), (v1 v2), (v2 v0)
  std::vector<glm::dvec3> eye_;           // scratch: the positions in eye space
  std::vector<unsigned char> drawn_;      // scratch, an entry an edge: already in the lines
};

}  // namespace kf
