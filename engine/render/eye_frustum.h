#pragma once
// The view frustum in eye space, for leaving out what lies wholly outside it: the renderer culls shape and mesh
// instances with it (engine/render/renderer.cpp); tests/unit/engine/render/eye_frustum_test.cpp checks each plane.
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

#include "engine/render/frame_renderer.h"

namespace kf {

// The view frustum in eye space (the eye at the origin looking down -z, symmetric), for leaving out what lies
// wholly outside it.
class EyeFrustum {
 public:
  explicit EyeFrustum(const Projection& p)
      : near_(p.near_plane),
        far_(p.far_plane),
        tan_y_(std::tan(glm::radians(p.fovy_degrees) * 0.5)),
        tan_x_(tan_y_ * p.aspect),
        inv_x_(1.0 / std::sqrt(1.0 + tan_x_ * tan_x_)),
        inv_y_(1.0 / std::sqrt(1.0 + tan_y_ * tan_y_)) {}

  // Whether a shape whose vertices lie within `radius` of its origin, placed by `model_view`, is wholly outside:
  // its bounding sphere (the radius scaled by the longest column) is beyond a plane by more than its radius. A
  // margin of 1% and 1e-6 keeps the test conservative against the rasterizer's float arithmetic.
  bool excludes(const glm::dmat4& model_view, double radius) const {
    const double scale = std::max({glm::length(glm::dvec3(model_view[0])), glm::length(glm::dvec3(model_view[1])),
                                   glm::length(glm::dvec3(model_view[2]))});
    const double r = radius * scale * 1.01 + 1e-6;
    const glm::dvec3 c(model_view[3]);
    const double depth = -c.z;
    if (depth + r < near_ || depth - r > far_) return true;
    // The side planes pass through the eye: the right one's outward normal is (1, 0, tan_x) normalised.
    return (std::abs(c.x) - tan_x_ * depth) * inv_x_ > r || (std::abs(c.y) - tan_y_ * depth) * inv_y_ > r;
  }

 private:
  double near_, far_, tan_y_, tan_x_, inv_x_, inv_y_;
};

}  // namespace kf
