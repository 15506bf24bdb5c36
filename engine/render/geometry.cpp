#include "engine/render/geometry.h"

#include <array>
#include <cmath>
#include <numbers>

namespace kf {

namespace {

using V3 = std::array<float, 3>;

// A square face of half-size h whose outward normal is n = u x v.
void add_face(MeshData& m, V3 n, V3 u, V3 v, float h) {
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  const float su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
  for (int k = 0; k < 4; ++k) {
    Vertex vert{};
    for (int a = 0; a < 3; ++a) {
      vert.position[a] = (n[static_cast<std::size_t>(a)] + su[k] * u[static_cast<std::size_t>(a)] +
                          sv[k] * v[static_cast<std::size_t>(a)]) *
                         h;
      vert.normal[a] = n[static_cast<std::size_t>(a)];
    }
    m.vertices.push_back(vert);
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}

}  // namespace

MeshData make_cube() {
  MeshData m;
  const float h = 0.5f;
  add_face(m, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, h);
  add_face(m, {-1, 0, 0}, {0, 0, 1}, {0, 1, 0}, h);
  add_face(m, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}, h);
  add_face(m, {0, -1, 0}, {1, 0, 0}, {0, 0, 1}, h);
  add_face(m, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, h);
  add_face(m, {0, 0, -1}, {0, 1, 0}, {1, 0, 0}, h);
  return m;
}

MeshData make_ground_plane() {
  MeshData m;
  // add_face puts the face at n * h; shift it back to y = 0.
  add_face(m, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}, 1.0f);
  for (Vertex& v : m.vertices) v.position[1] = 0.0f;
  return m;
}

MeshData make_sphere(int slices, int stacks) {
  MeshData m;
  const double per_slice = 2 * std::numbers::pi / slices;
  const double per_stack = std::numbers::pi / stacks;
  const auto column = static_cast<std::uint32_t>(stacks + 1);
  for (int i = 0; i <= slices; ++i) {
    for (int j = 0; j <= stacks; ++j) {
      const double x = std::cos(per_slice * i) * std::sin(per_stack * j);
      const double y = std::sin(per_slice * i) * std::sin(per_stack * j);
      const double z = std::cos(per_stack * j);
      const Vertex v{{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)},
                     {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)}};
      m.vertices.push_back(v);
      if (i < slices && j < stacks) {
        const auto a = column * static_cast<std::uint32_t>(i) + static_cast<std::uint32_t>(j);
        const auto b = a + column;
        for (std::uint32_t k : {a, a + 1, b + 1, a, b + 1, b}) m.indices.push_back(k);
      }
    }
  }
  return m;
}

}  // namespace kf
