#pragma once
// The scene graph: transform nodes (the root and RBT nodes) carry children; shape nodes are leaves.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/math/rigtform.h"

namespace kf {

class SgTransformNode;
class SgShapeNode;

class SgVisitor {
 public:
  virtual ~SgVisitor() = default;
  // Return false to skip the node's children.
  virtual bool visit(SgTransformNode& node) = 0;
  virtual void post_visit(SgTransformNode& node) = 0;
  virtual void visit(SgShapeNode& node) = 0;
};

class SgNode {
 public:
  explicit SgNode(std::string name) : name_(std::move(name)) {}
  virtual ~SgNode() = default;
  virtual void accept(SgVisitor& visitor) = 0;
  // The node as a transform node (one that has children), or null for a shape.
  virtual class SgTransformNode* as_transform() { return nullptr; }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

// Every walk of a tree (accept, destruction, the scene's clone) keeps its path in a vector rather than on the call
// stack, so a file's 100,000-deep chain of nodes is walked like any other.
class SgTransformNode : public SgNode {
 public:
  using SgNode::SgNode;
  ~SgTransformNode() override;
  SgTransformNode(const SgTransformNode&) = delete;
  SgTransformNode& operator=(const SgTransformNode&) = delete;
  void accept(SgVisitor& visitor) override;
  SgTransformNode* as_transform() override { return this; }
  virtual RigTForm rbt() const { return {}; }
  virtual bool is_rbt_node() const { return false; }
  void add_child(std::shared_ptr<SgNode> child) { children_.push_back(std::move(child)); }
  const std::vector<std::shared_ptr<SgNode>>& children() const { return children_; }

 private:
  std::vector<std::shared_ptr<SgNode>> children_;
};

class SgRbtNode : public SgTransformNode {
 public:
  SgRbtNode(std::string name, const RigTForm& rbt) : SgTransformNode(std::move(name)), rbt_(rbt) {}
  RigTForm rbt() const override { return rbt_; }
  bool is_rbt_node() const override { return true; }
  void set_rbt(const RigTForm& rbt) { rbt_ = rbt; }
  // A scene of your own: the file's scale, applied below the RBT (T R S), never keyframed. The robots' is 1.
  const Vec3& scale() const { return scale_; }
  void set_scale(const Vec3& scale) { scale_ = scale; }

 private:
  RigTForm rbt_;
  Vec3 scale_{1.0};
};

enum class ShapeKind : std::uint8_t { cube, sphere, ground };

class SgShapeNode : public SgNode {
 public:
  // affine: the shape's placement in its parent's frame (translation * scale).
  SgShapeNode(std::string name, ShapeKind shape, const glm::dvec3& colour, const glm::dmat4& affine)
      : SgNode(std::move(name)), shape_(shape), colour_(colour), affine_(affine) {}
  void accept(SgVisitor& visitor) override { visitor.visit(*this); }
  ShapeKind shape() const { return shape_; }
  const glm::dvec3& colour() const { return colour_; }
  const glm::dmat4& affine() const { return affine_; }

 private:
  ShapeKind shape_;
  glm::dvec3 colour_;
  glm::dmat4 affine_;
};

// Every RBT node below root, in depth-first pre-order (the order of a Frame).
std::vector<std::shared_ptr<SgRbtNode>> dump_rbt_nodes(const std::shared_ptr<SgNode>& root);

// For each of `nodes` (RBT nodes below root, in frame order), the index in `nodes` of the nearest RBT node above it
// (-1: none).
std::vector<int> rbt_parents(const std::shared_ptr<SgNode>& root, const std::vector<std::shared_ptr<SgRbtNode>>& nodes);

// The product of the RBTs from the root down to and including `target`, or nothing if it is not below root.
std::optional<RigTForm> path_accumulated_rbt(const std::shared_ptr<SgNode>& root, const SgNode* target);

// The nearest RBT node strictly above `target` (nothing when its parent is the root).
SgRbtNode* parent_rbt_node(const std::shared_ptr<SgNode>& root, const SgNode* target);

// One shape to draw: its model matrix in world space, colour, and pick id (1-based; 0 means nothing).
struct DrawItem {
  ShapeKind shape;
  glm::dmat4 model;
  glm::dvec3 colour;
  std::uint32_t pick_id;
  SgRbtNode* owner;  // the nearest RBT node at or above the shape, null when there is none
};

std::vector<DrawItem> collect_draw_list(const std::shared_ptr<SgNode>& root);
// The same into `out`, reusing its storage (no allocation once it has grown to the scene's size).
void collect_draw_list(const std::shared_ptr<SgNode>& root, std::vector<DrawItem>& out);

}  // namespace kf
