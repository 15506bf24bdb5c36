#include "engine/math/arcball.h"

#include <algorithm>
#include <cmath>

namespace kf {

double arcball_screen_radius(int width, int height) { return 0.25 * std::min(width, height); }

Vec3 arcball_point_on_sphere(const glm::dvec2& centre, double radius, const glm::dvec2& p) {
  glm::dvec2 d = p - centre;
  const double len2 = glm::dot(d, d);
  const double r2 = radius * radius;
  if (len2 >= r2) {
    if (len2 == 0.0) return {0.0, 0.0, 1.0};  // a zero-radius ball: nothing to project
    d *= radius / std::sqrt(len2);
    return glm::normalize(Vec3(d, 0.0));
  }
  return glm::normalize(Vec3(d, std::sqrt(r2 - len2)));
}

Quat arcball_rotation(const glm::dvec2& centre, double radius, const glm::dvec2& p0, const glm::dvec2& p1) {
  const Vec3 v0 = arcball_point_on_sphere(centre, radius, p0);
  const Vec3 v1 = arcball_point_on_sphere(centre, radius, p1);
  const Quat a(0.0, v1.x, v1.y, v1.z);
  const Quat b(0.0, -v0.x, -v0.y, -v0.z);
  return glm::normalize(a * b);
}

double frustum_fovy_degrees(int width, int height) {
  constexpr double min_fov = 60.0;
  if (width >= height) return min_fov;
  const double half = glm::radians(min_fov * 0.5);
  return glm::degrees(std::atan2(std::sin(half) * height / width, std::cos(half)) * 2.0);
}

double screen_to_eye_scale(double z, double fovy_degrees, int height) {
  return -(z * std::tan(glm::radians(fovy_degrees) * 0.5)) * 2.0 / height;
}

std::optional<glm::dvec2> eye_to_screen(const Vec3& p, double fovy_degrees, int width, int height) {
  if (p.z >= 0.0) return std::nullopt;
  const double f = 1.0 / std::tan(glm::radians(fovy_degrees) * 0.5);
  const double aspect = static_cast<double>(width) / height;
  const double ndc_x = (f / aspect) * p.x / -p.z;
  const double ndc_y = f * p.y / -p.z;
  // Pixel centres, as the course's getScreenSpaceCoord: ndc -1 and 1 are the outer edges.
  return glm::dvec2(ndc_x * width / 2.0 + (width - 1) / 2.0, ndc_y * height / 2.0 + (height - 1) / 2.0);
}

}  // namespace kf
