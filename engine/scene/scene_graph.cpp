#include "engine/scene/scene_graph.h"

namespace kf {

void SgTransformNode::accept(SgVisitor& visitor) {
  if (visitor.visit(*this)) {
    for (const auto& child : children_) child->accept(visitor);
  }
  visitor.post_visit(*this);
}

namespace {

// Walks the tree keeping the chain of transform nodes from the root to the current node.
class PathVisitor : public SgVisitor {
 public:
  bool visit(SgTransformNode& node) override {
    const RigTForm parent = stack_.empty() ? RigTForm{} : stack_.back().world;
    stack_.push_back({&node, parent * node.rbt()});
    return on_transform(node);
  }
  void post_visit(SgTransformNode&) override { stack_.pop_back(); }
  void visit(SgShapeNode& node) override { on_shape(node); }

 protected:
  struct Entry {
    SgTransformNode* node;
    RigTForm world;
  };
  virtual bool on_transform(SgTransformNode&) { return true; }
  virtual void on_shape(SgShapeNode&) {}
  SgRbtNode* nearest_rbt_node(std::size_t skip_last) const {
    for (std::size_t i = stack_.size() - skip_last; i-- > 0;) {
      if (stack_[i].node->is_rbt_node()) return static_cast<SgRbtNode*>(stack_[i].node);
    }
    return nullptr;
  }
  std::vector<Entry> stack_;
};

// Pre-order walk over shared pointers (a visitor only sees references).
void dump_into(const std::shared_ptr<SgNode>& node, std::vector<std::shared_ptr<SgRbtNode>>& out) {
  auto transform = std::dynamic_pointer_cast<SgTransformNode>(node);
  if (!transform) return;
  if (auto rbt = std::dynamic_pointer_cast<SgRbtNode>(node)) out.push_back(rbt);
  for (const auto& child : transform->children()) dump_into(child, out);
}

class PathFinder : public PathVisitor {
 public:
  explicit PathFinder(const SgNode* target) : target_(target) {}
  std::optional<RigTForm> world;
  SgRbtNode* parent = nullptr;
  bool found = false;

 protected:
  bool on_transform(SgTransformNode& node) override {
    if (&node == target_ && !found) {
      found = true;
      world = stack_.back().world;
      parent = nearest_rbt_node(1);
    }
    return !found;
  }

 private:
  const SgNode* target_;
};

class DrawListCollector : public PathVisitor {
 public:
  explicit DrawListCollector(std::vector<DrawItem>& out) : items(out) { items.clear(); }
  std::vector<DrawItem>& items;

 protected:
  void on_shape(SgShapeNode& node) override {
    const glm::dmat4 model = rigtform_to_matrix(stack_.back().world) * node.affine();
    items.push_back(
        {node.shape(), model, node.colour(), static_cast<std::uint32_t>(items.size() + 1), nearest_rbt_node(0)});
  }
};

}  // namespace

std::vector<std::shared_ptr<SgRbtNode>> dump_rbt_nodes(const std::shared_ptr<SgNode>& root) {
  std::vector<std::shared_ptr<SgRbtNode>> out;
  dump_into(root, out);
  return out;
}

std::vector<int> rbt_parents(const std::shared_ptr<SgNode>& root,
                             const std::vector<std::shared_ptr<SgRbtNode>>& nodes) {
  std::vector<int> parents;
  parents.reserve(nodes.size());
  for (const auto& node : nodes) {
    const SgRbtNode* parent = parent_rbt_node(root, node.get());
    int index = -1;
    for (std::size_t i = 0; parent && i < nodes.size(); ++i) {
      if (nodes[i].get() == parent) index = static_cast<int>(i);
    }
    parents.push_back(index);
  }
  return parents;
}

std::optional<RigTForm> path_accumulated_rbt(const std::shared_ptr<SgNode>& root, const SgNode* target) {
  PathFinder finder(target);
  root->accept(finder);
  return finder.world;
}

SgRbtNode* parent_rbt_node(const std::shared_ptr<SgNode>& root, const SgNode* target) {
  PathFinder finder(target);
  root->accept(finder);
  return finder.parent;
}

std::vector<DrawItem> collect_draw_list(const std::shared_ptr<SgNode>& root) {
  std::vector<DrawItem> items;
  collect_draw_list(root, items);
  return items;
}

void collect_draw_list(const std::shared_ptr<SgNode>& root, std::vector<DrawItem>& out) {
  DrawListCollector collector(out);
  root->accept(collector);
}

}  // namespace kf
