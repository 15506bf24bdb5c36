#include <gtest/gtest.h>

#include <cmath>

#include "engine/math/arcball.h"
#include "test_util.h"

namespace kf {
namespace {

double rotation_angle_degrees(const Quat& q) {
  return glm::degrees(2.0 * std::atan2(std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z), std::abs(q.w)));
}

const glm::dvec2 kCentre(255.5, 255.5);
const double kRadius = arcball_screen_radius(512, 512);

TEST(Arcball, ScreenRadiusIsAQuarterOfTheShorterSide) {
  EXPECT_EQ(arcball_screen_radius(512, 512), 128.0);
  EXPECT_EQ(arcball_screen_radius(800, 400), 100.0);
}

TEST(Arcball, ZeroDragIsIdentity) {
  for (glm::dvec2 p : {kCentre, kCentre + glm::dvec2(30, -40), kCentre + glm::dvec2(500, 0)}) {
    const Quat q = arcball_rotation(kCentre, kRadius, p, p);
    EXPECT_LT(test::quat_distance_up_to_sign(q, Quat(1, 0, 0, 0)), 1e-15);
  }
}

TEST(Arcball, CentreToRimIs180Degrees) {
  const Quat q = arcball_rotation(kCentre, kRadius, kCentre, kCentre + glm::dvec2(kRadius, 0));
  EXPECT_NEAR(rotation_angle_degrees(q), 180.0, 1e-9);
  // Points beyond the rim project onto it.
  const Quat far = arcball_rotation(kCentre, kRadius, kCentre, kCentre + glm::dvec2(3 * kRadius, 0));
  EXPECT_LT(test::quat_distance_up_to_sign(q, far), 1e-15);
  // Moving right turns about +y.
  EXPECT_NEAR(std::abs(q.y), 1.0, 1e-12);
}

TEST(Arcball, ClosedMouseLoopIsIdentity) {
  const glm::dvec2 pts[] = {kCentre + glm::dvec2(10, 5), kCentre + glm::dvec2(80, -30), kCentre + glm::dvec2(-50, 90),
                            kCentre + glm::dvec2(200, 200), kCentre + glm::dvec2(10, 5)};
  Quat total(1, 0, 0, 0);
  for (int i = 0; i + 1 < 5; ++i) total = arcball_rotation(kCentre, kRadius, pts[i], pts[i + 1]) * total;
  EXPECT_LT(test::quat_distance_up_to_sign(total, Quat(1, 0, 0, 0)), 1e-12);
}

TEST(Arcball, RotationIsTwiceTheArcAngle) {
  const glm::dvec2 p0 = kCentre + glm::dvec2(20, 10), p1 = kCentre + glm::dvec2(-40, 60);
  const Vec3 v0 = arcball_point_on_sphere(kCentre, kRadius, p0);
  const Vec3 v1 = arcball_point_on_sphere(kCentre, kRadius, p1);
  EXPECT_NEAR(glm::length(v0), 1.0, 1e-15);
  const double arc = glm::degrees(std::acos(glm::dot(v0, v1)));
  const Quat q = arcball_rotation(kCentre, kRadius, p0, p1);
  EXPECT_NEAR(rotation_angle_degrees(q), 2 * arc, 1e-9);
  // The rotation axis is v0 x v1.
  const Vec3 axis = glm::normalize(glm::cross(v0, v1));
  EXPECT_LT(test::max_abs(glm::normalize(Vec3(q.x, q.y, q.z)), axis), 1e-12);
}

TEST(Frustum, FieldOfViewWidensForTallWindows) {
  EXPECT_EQ(frustum_fovy_degrees(512, 512), 60.0);
  EXPECT_EQ(frustum_fovy_degrees(800, 400), 60.0);
  // A window twice as tall as wide: the horizontal field is 60 degrees.
  const double fovy = frustum_fovy_degrees(400, 800);
  const double horizontal = glm::degrees(2 * std::atan(std::tan(glm::radians(fovy / 2)) * 400.0 / 800.0));
  EXPECT_NEAR(horizontal, 60.0, 1e-9);
}

TEST(Frustum, ScreenProjectionAndScale) {
  // The default view: the world origin seen from the sky camera at (0, 0.25, 4).
  const auto p = eye_to_screen(Vec3(0, -0.25, -4), 60.0, 512, 512);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x, 255.5, 1e-12);
  EXPECT_LT(p->y, 255.5);
  EXPECT_FALSE(eye_to_screen(Vec3(0, 0, 1), 60.0, 512, 512).has_value());
  // At depth 4, 512 pixels span 2 * 4 * tan(30 degrees).
  EXPECT_NEAR(screen_to_eye_scale(-4, 60, 512) * 512, 8 * std::tan(glm::radians(30.0)), 1e-12);
}

}  // namespace
}  // namespace kf
