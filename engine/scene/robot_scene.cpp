#include "engine/scene/robot_scene.h"

#include <glm/gtc/matrix_transform.hpp>

namespace kf {

namespace {

glm::dmat4 placement(const glm::dvec3& centre, const glm::dvec3& scale) {
  return glm::scale(glm::translate(glm::dmat4(1.0), centre), scale);
}

struct JointSpec {
  const char* suffix;
  int parent;  // index into the spec table; -1 is the torso
  glm::dvec3 offset;
  ShapeKind shape;
  glm::dvec3 centre;
  glm::dvec3 scale;
};

// The nine joints of a robot, in frame order (the order files use: docs/formats.md).
const JointSpec kJoints[] = {
    {"upper_right_arm", -1, {0.5, 0.75, 0}, ShapeKind::sphere, {0.35, 0, 0}, {0.35, 0.125, 0.125}},
    {"lower_right_arm", 0, {0.7, 0, 0}, ShapeKind::cube, {0.35, 0, 0}, {0.7, 0.25, 0.25}},
    {"upper_left_arm", -1, {-0.5, 0.75, 0}, ShapeKind::sphere, {-0.35, 0, 0}, {0.35, 0.125, 0.125}},
    {"lower_left_arm", 2, {-0.7, 0, 0}, ShapeKind::cube, {-0.35, 0, 0}, {0.7, 0.25, 0.25}},
    {"upper_right_leg", -1, {0.375, -0.75, 0}, ShapeKind::sphere, {0, -0.5, 0}, {0.125, 0.5, 0.125}},
    {"lower_right_leg", 4, {0, -1, 0}, ShapeKind::cube, {0, -0.5, 0}, {0.25, 1, 0.25}},
    {"upper_left_leg", -1, {-0.375, -0.75, 0}, ShapeKind::sphere, {0, -0.5, 0}, {0.125, 0.5, 0.125}},
    {"lower_left_leg", 6, {0, -1, 0}, ShapeKind::cube, {0, -0.5, 0}, {0.25, 1, 0.25}},
    {"head", -1, {0, 0.75, 0}, ShapeKind::sphere, {0, 0.525, 0}, {0.35, 0.35, 0.35}},
};

}  // namespace

std::shared_ptr<SgRbtNode> make_robot(const std::string& prefix, const RigTForm& base, const glm::dvec3& colour) {
  auto torso = std::make_shared<SgRbtNode>(prefix, base);
  torso->add_child(std::make_shared<SgShapeNode>(prefix + "_torso_shape", ShapeKind::cube, colour,
                                                 placement({0, 0, 0}, {1, 1.5, 0.25})));
  std::vector<std::shared_ptr<SgRbtNode>> joints;
  for (const JointSpec& spec : kJoints) {
    auto joint = std::make_shared<SgRbtNode>(prefix + "_" + spec.suffix, RigTForm(spec.offset));
    joint->add_child(std::make_shared<SgShapeNode>(prefix + "_" + spec.suffix + "_shape", spec.shape, colour,
                                                   placement(spec.centre, spec.scale)));
    (spec.parent < 0 ? static_cast<SgTransformNode&>(*torso) : *joints[static_cast<std::size_t>(spec.parent)])
        .add_child(joint);
    joints.push_back(joint);
  }
  return torso;
}

std::shared_ptr<SgTransformNode> make_robot_crowd(int count) {
  auto root = std::make_shared<SgTransformNode>("root");
  for (int i = 0; i < count; ++i) {
    root->add_child(make_robot("robot" + std::to_string(i), RigTForm(Vec3(i % 50 * 2.5 - 60, 1, -(i / 50) * 3.0 - 5)),
                               i % 2 ? kRobot1Colour : kRobot2Colour));
  }
  return root;
}

Scene make_robot_scene() {
  Scene scene;
  scene.root = std::make_shared<SgTransformNode>("root");
  scene.sky = std::make_shared<SgRbtNode>("sky", RigTForm(Vec3(0, 0.25, 4)));
  scene.ground = std::make_shared<SgRbtNode>("ground", RigTForm());
  scene.ground->add_child(
      std::make_shared<SgShapeNode>("ground_shape", ShapeKind::ground, kGroundColour,
                                    placement({0, kGroundY, 0}, {kGroundHalfSize, 1.0, kGroundHalfSize})));
  scene.robot1 = make_robot("robot1", RigTForm(Vec3(-2, 1, 0)), kRobot1Colour);
  scene.robot2 = make_robot("robot2", RigTForm(Vec3(2, 1, 0)), kRobot2Colour);
  scene.root->add_child(scene.sky);
  scene.root->add_child(scene.ground);
  scene.root->add_child(scene.robot1);
  scene.root->add_child(scene.robot2);
  scene.rbt_nodes = dump_rbt_nodes(scene.root);
  scene.parents = rbt_parents(scene.root, scene.rbt_nodes);
  scene.eyes = {scene.sky.get(), scene.robot1.get(), scene.robot2.get()};
  return scene;
}

}  // namespace kf
