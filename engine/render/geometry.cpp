#include "engine/render/geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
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

WireEdges::WireEdges(const MeshData& mesh) : triangles_(mesh.indices) {
  for (const Vertex& v : mesh.vertices) positions_.emplace_back(v.position[0], v.position[1], v.position[2]);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> numbers;  // by (smaller, larger) index
  for (std::size_t t = 0; t + 2 < triangles_.size(); t += 3) {
    for (std::size_t e = 0; e < 3; ++e) {
      const std::uint32_t from = triangles_[t + e], to = triangles_[t + (e + 1) % 3];
      const auto next = static_cast<std::uint32_t>(numbers.size());
      edge_of_.push_back(numbers.try_emplace({std::min(from, to), std::max(from, to)}, next).first->second);
    }
  }
  eye_.resize(positions_.size());
  drawn_.resize(numbers.size());
}

void WireEdges::front_lines(const glm::dmat4& model_view, std::vector<std::uint32_t>& lines) {
  lines.clear();
  for (std::size_t i = 0; i < positions_.size(); ++i) eye_[i] = glm::dvec3(model_view * glm::dvec4(positions_[i], 1.0));
  std::fill(drawn_.begin(), drawn_.end(), 0);
  for (std::size_t t = 0; t + 2 < triangles_.size(); t += 3) {
    const glm::dvec3 &a = eye_[triangles_[t]], &b = eye_[triangles_[t + 1]], &c = eye_[triangles_[t + 2]];
    // Facing the eye: the counter-clockwise normal points from the triangle toward the origin. A triangle of no
    // area, to rounding (the sphere's poles: its corners there differ by 1e-16), faces neither way and is culled,
    // as the rasterizer, working in floats, culls it.
    const glm::dvec3 normal = glm::cross(b - a, c - a);
    const double size = glm::length(b - a) * glm::length(c - a);
    if (!(glm::length(normal) > 1e-12 * size && glm::dot(normal, a) < 0.0)) continue;
    for (std::size_t e = 0; e < 3; ++e) {
      const std::uint32_t n = edge_of_[t + e];
      if (drawn_[n]) continue;
      drawn_[n] = 1;
      lines.insert(lines.end(), {triangles_[t + e], triangles_[t + (e + 1) % 3]});
    }
  }
}

}  // namespace kf
