#pragma once
// The scene of docs/manual.md, "The screen": sky camera, ground and two ten-joint robots.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scene/scene_graph.h"

namespace kf {

struct RobotScene {
  std::shared_ptr<SgTransformNode> root;
  std::shared_ptr<SgRbtNode> sky;
  std::shared_ptr<SgRbtNode> ground;
  std::shared_ptr<SgRbtNode> robot1;
  std::shared_ptr<SgRbtNode> robot2;
  std::vector<std::shared_ptr<SgRbtNode>> rbt_nodes;  // the 22, in frame order

  std::vector<std::string> node_names() const;
};

inline constexpr std::size_t kRbtNodeCount = 22;
inline constexpr glm::dvec3 kGroundColour{0.1, 0.95, 0.1};
inline constexpr glm::dvec3 kRobot1Colour{1.0, 0.0, 0.0};
inline constexpr glm::dvec3 kRobot2Colour{0.0, 0.0, 1.0};
inline constexpr double kGroundY = -2.0;
inline constexpr double kGroundHalfSize = 10.0;

RobotScene make_robot_scene();

// Whose eye a frame is seen through: the editor's 'v' cycles them, keyframer-render's --view names them.
enum class View { sky = 0, robot1 = 1, robot2 = 2 };
inline constexpr View kViews[] = {View::sky, View::robot1, View::robot2};
const char* view_name(View view);  // "sky", "robot1", "robot2": the spelling on command lines
std::optional<View> view_from_name(std::string_view name);
SgRbtNode* eye_node(const RobotScene& scene, View view);

// A robot (torso + nine joints) named `prefix`_joint, rooted at an RBT node named `prefix`.
std::shared_ptr<SgRbtNode> make_robot(const std::string& prefix, const RigTForm& base, const glm::dvec3& colour);

}  // namespace kf
