// WireEdges (engine/render/geometry.h): the arcball's wireframe as a line list, the edges polygon mode LINE with
// back faces culled draws. (The arcball's goldens check the pixels: the same as polygon mode's, byte for byte.)
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/render/geometry.h"

namespace kf {
namespace {

using Edge = std::pair<std::uint32_t, std::uint32_t>;
Edge unordered(std::uint32_t a, std::uint32_t b) { return {std::min(a, b), std::max(a, b)}; }

// The edges of the triangles facing the eye at the origin, by brute force over the mesh; how many triangles.
std::set<Edge> front_edges(const MeshData& m, const glm::dmat4& mv, std::size_t& triangles) {
  std::set<Edge> out;
  triangles = 0;
  auto eye = [&](std::uint32_t i) {
    const Vertex& v = m.vertices[i];
    return glm::dvec3(mv * glm::dvec4(v.position[0], v.position[1], v.position[2], 1.0));
  };
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 a = eye(m.indices[t]), b = eye(m.indices[t + 1]), c = eye(m.indices[t + 2]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) <= 1e-12 * glm::length(b - a) * glm::length(c - a) || glm::dot(n, a) >= 0.0) continue;
    ++triangles;
    for (std::size_t e = 0; e < 3; ++e) out.insert(unordered(m.indices[t + e], m.indices[t + (e + 1) % 3]));
  }
  return out;
}

void expect_front_edges_once(const MeshData& sphere, const glm::dmat4& mv) {
  WireEdges wire(sphere);
  std::vector<std::uint32_t> lines;
  wire.front_lines(mv, lines);
  ASSERT_EQ(lines.size() % 2, 0u);
  std::set<Edge> got;
  for (std::size_t i = 0; i < lines.size(); i += 2) {
    EXPECT_TRUE(got.insert(unordered(lines[i], lines[i + 1])).second) << "edge drawn twice: " << lines[i];
  }
  std::size_t triangles = 0;
  const std::set<Edge> want = front_edges(sphere, mv, triangles);
  EXPECT_EQ(got, want);
  // About half the lines polygon mode rasterizes (three a front triangle): neighbours share their edges.
  EXPECT_GT(triangles, 50u);
  EXPECT_LT(got.size(), triangles * 3 * 6 / 10);
}

TEST(WireEdges, TheFrontFacesEdgesEachOnce) {
  const MeshData sphere = make_sphere(kSphereSlices, kSphereStacks);
  expect_front_edges_once(sphere, glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -5)));
  // From the side, scaled (the arcball's radius) and closer.
  const glm::dmat4 side = glm::translate(glm::dmat4(1.0), glm::dvec3(0.3, -0.2, -3)) *
                          glm::rotate(glm::dmat4(1.0), 1.1, glm::dvec3(1, 0.5, 0)) *
                          glm::scale(glm::dmat4(1.0), glm::dvec3(1.5));
  expect_front_edges_once(sphere, side);
}

TEST(WireEdges, TheOtherSideShowsTheOtherHalf) {
  const MeshData sphere = make_sphere(kSphereSlices, kSphereStacks);
  WireEdges wire(sphere);
  std::vector<std::uint32_t> front, back;
  // From far away (in perspective, a band round the middle faces neither eye when it is near).
  wire.front_lines(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -1000)), front);
  wire.front_lines(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -1000)) *
                       glm::rotate(glm::dmat4(1.0), glm::pi<double>(), glm::dvec3(0, 1, 0)),
                   back);
  std::set<Edge> a, b;
  for (std::size_t i = 0; i < front.size(); i += 2) a.insert(unordered(front[i], front[i + 1]));
  for (std::size_t i = 0; i < back.size(); i += 2) b.insert(unordered(back[i], back[i + 1]));
  std::size_t shared = 0;
  for (const Edge& e : a) shared += b.count(e);
  EXPECT_LT(shared, a.size() / 4);  // only the silhouette's edges are in both
  // Between them every edge of a triangle with an area: the poles' triangles of none (a slice each) face neither
  // way, and the edges only they have (between the pole's copies, and two at the seam) are never drawn.
  std::set<Edge> both = a, with_area;
  both.insert(b.begin(), b.end());
  for (std::size_t t = 0; t < sphere.indices.size(); t += 3) {
    auto p = [&](std::size_t k) {
      const float* v = sphere.vertices[sphere.indices[t + k]].position;
      return glm::dvec3(v[0], v[1], v[2]);
    };
    if (glm::length(glm::cross(p(1) - p(0), p(2) - p(0))) < 1e-9) continue;
    for (std::size_t e = 0; e < 3; ++e)
      with_area.insert(unordered(sphere.indices[t + e], sphere.indices[t + (e + 1) % 3]));
  }
  EXPECT_EQ(both, with_area);
  EXPECT_EQ(with_area.size(), wire.edge_count() - 2 * kSphereSlices - 2);
}

TEST(WireEdges, ATriangleInItsOwnOrderOrNotAtAll) {
  MeshData m;
  m.vertices = {{{0, 0, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 0, 1}}, {{0, 1, 0}, {0, 0, 1}}};
  m.indices = {0, 1, 2};  // counter-clockwise seen from +z
  WireEdges wire(m);
  std::vector<std::uint32_t> lines{7, 7};
  wire.front_lines(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -2)), lines);  // seen from +z: its front
  EXPECT_EQ(lines, (std::vector<std::uint32_t>{0, 1, 1, 2, 2, 0}));
  wire.front_lines(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -2)) *
                       glm::rotate(glm::dmat4(1.0), glm::pi<double>(), glm::dvec3(0, 1, 0)),
                   lines);
  EXPECT_TRUE(lines.empty());  // its back: culled, and the lines of the call before are gone
}

}  // namespace
}  // namespace kf
