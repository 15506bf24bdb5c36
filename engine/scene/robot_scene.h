#pragma once
// The scene of docs/manual.md, "The screen": sky camera, ground and two ten-joint robots.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scene/scene.h"

namespace kf {

inline constexpr std::size_t kRbtNodeCount = 22;
inline constexpr glm::dvec3 kGroundColour{0.1, 0.95, 0.1};
inline constexpr glm::dvec3 kRobot1Colour{1.0, 0.0, 0.0};
inline constexpr glm::dvec3 kRobot2Colour{0.0, 0.0, 1.0};
inline constexpr double kGroundY = -2.0;
inline constexpr double kGroundHalfSize = 10.0;

Scene make_robot_scene();

// A robot (torso + nine joints) named `prefix`_joint, rooted at an RBT node named `prefix`.
std::shared_ptr<SgRbtNode> make_robot(const std::string& prefix, const RigTForm& base, const glm::dvec3& colour);
// A crowd for the benchmarks and the instancing tests: `count` robots in rows of 50, x from -60 every 2.5, rows 3
// apart from z = -5 back, the two colours alternating (the editor's scene stays two robots).
std::shared_ptr<SgTransformNode> make_robot_crowd(int count);

}  // namespace kf
