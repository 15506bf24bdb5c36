#pragma once
// The pure arcball mathematics of docs/manual.md, "The mouse". Screen coordinates here have y up.
#include <glm/glm.hpp>
#include <optional>

#include "engine/math/rigtform.h"

namespace kf {

// Screen radius of the arcball: 0.25 * min(width, height).
double arcball_screen_radius(int width, int height);

// Lift a screen point onto the unit sphere over a circle of `radius` pixels centred at `centre`.
// A point on or outside the circle goes to the rim (z = 0).
Vec3 arcball_point_on_sphere(const glm::dvec2& centre, double radius, const glm::dvec2& p);

// [0, v1] * [0, -v0]: twice the arc angle between the two lifted points.
Quat arcball_rotation(const glm::dvec2& centre, double radius, const glm::dvec2& p0, const glm::dvec2& p1);

// Vertical field of view (degrees) widened so the narrower side sees at least 60 degrees.
double frustum_fovy_degrees(int width, int height);

// World units per pixel at eye-space depth z (z < 0 in front of the eye).
double screen_to_eye_scale(double z, double fovy_degrees, int height);

// Window position (y up, pixels) of an eye-space point, or nothing when it is not in front of the eye.
std::optional<glm::dvec2> eye_to_screen(const Vec3& eye_point, double fovy_degrees, int width, int height);

}  // namespace kf
