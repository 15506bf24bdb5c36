// The view frustum the renderer culls with (engine/render/eye_frustum.h): each of its six planes, against a sphere
// placed in the test just inside and just outside it, and an exact count of culled spheres on a grid computed here
// from the planes' equations.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/render/eye_frustum.h"

namespace kf {
namespace {

constexpr Projection kProjection{60.0, 1.5, 0.1, 50.0};  // fovy 60 degrees, 3:2, near 0.1, far 50

glm::dmat4 at(const glm::dvec3& c, double scale = 1.0) {
  return glm::scale(glm::translate(glm::dmat4(1.0), c), glm::dvec3(scale));
}

// Each plane: a point on it at depth 10 (or on the near / far plane), its outward unit normal.
struct Plane {
  const char* name;
  glm::dvec3 point, normal;
};

std::vector<Plane> planes() {
  const double ty = std::tan(glm::radians(30.0)), tx = ty * 1.5;
  return {
      {"near", {0, 0, -0.1}, {0, 0, 1}},
      {"far", {0, 0, -50}, {0, 0, -1}},
      {"right", {10 * tx, 0, -10}, glm::normalize(glm::dvec3(1, 0, tx))},
      {"left", {-10 * tx, 0, -10}, glm::normalize(glm::dvec3(-1, 0, tx))},
      {"top", {0, 10 * ty, -10}, glm::normalize(glm::dvec3(0, 1, ty))},
      {"bottom", {0, -10 * ty, -10}, glm::normalize(glm::dvec3(0, -1, ty))},
  };
}

TEST(EyeFrustum, EachPlaneLeavesOutASphereWhollyBeyondItAndKeepsOneThatTouchesIt) {
  const EyeFrustum f(kProjection);
  for (const Plane& p : planes()) {
    // A sphere of radius 0.5 (a unit shape scaled by 0.5) centred 0.6 beyond the plane: wholly outside; 0.4 beyond:
    // it still reaches inside.
    EXPECT_TRUE(f.excludes(at(p.point + 0.6 * p.normal, 0.5), 1.0)) << p.name;
    EXPECT_FALSE(f.excludes(at(p.point + 0.4 * p.normal, 0.5), 1.0)) << p.name;
    // The radius counts, scaled by the model-view's longest column.
    EXPECT_FALSE(f.excludes(at(p.point + 0.6 * p.normal, 0.7), 1.0)) << p.name;
    // Inside: never.
    EXPECT_FALSE(f.excludes(at(p.point - 0.6 * p.normal, 0.5), 1.0)) << p.name;
  }
  EXPECT_FALSE(f.excludes(at({0, 0, -10}), 1.0));
}

TEST(EyeFrustum, ExactlyTheSpheresBeyondSomePlaneByMoreThanTheirRadiusAreCulled) {
  const EyeFrustum f(kProjection);
  const auto ps = planes();
  int culled = 0, expected = 0;
  const double r = 0.3;
  for (int ix = -20; ix <= 20; ++ix)
    for (int iy = -15; iy <= 15; ++iy)
      for (int iz = -2; iz <= 60; ++iz) {
        const glm::dvec3 c(ix * 0.9, iy * 0.9, -iz * 0.95);
        bool outside = false;
        double nearest = 1e9;
        for (const Plane& p : ps) {
          const double d = glm::dot(c - p.point, p.normal);
          outside = outside || d > r;
          nearest = std::min(nearest, std::abs(std::abs(d) - r));
        }
        if (nearest < 0.02) continue;  // within the margin the renderer keeps (1% and 1e-6): not counted either way
        expected += outside ? 1 : 0;
        culled += f.excludes(at(c, r), 1.0) ? 1 : 0;
      }
  EXPECT_EQ(culled, expected);
  EXPECT_GT(expected, 1000);
}

}  // namespace
}  // namespace kf
