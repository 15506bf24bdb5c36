#include "engine/scene/scene_graph.h"

namespace kf {

SgTransformNode::~SgTransformNode() {
  // The children this node alone holds are taken apart here, their own children first moved out, so freeing a deep
  // chain never recurses through the destructors.
  std::vector<std::shared_ptr<SgNode>> pending = std::move(children_);
  while (!pending.empty()) {
    std::shared_ptr<SgNode> node = std::move(pending.back());
    pending.pop_back();
    if (node.use_count() == 1) {
      if (SgTransformNode* t = node->as_transform()) {
        for (auto& child : t->children_) pending.push_back(std::move(child));
        t->children_.clear();
      }
    }
  }
}

void SgTransformNode::accept(SgVisitor& visitor) {
  // Pre-order with post_visit after a node's children, as a recursive walk would, on a stack of (node, next child).
  struct Step {
    SgTransformNode* node;
    std::size_t next;
  };
  if (!visitor.visit(*this)) return visitor.post_visit(*this);
  std::vector<Step> path{{this, 0}};
  while (!path.empty()) {
    Step& top = path.back();
    if (top.next == top.node->children_.size()) {
      SgTransformNode* done = top.node;
      path.pop_back();
      visitor.post_visit(*done);
      continue;
    }
    SgNode& child = *top.node->children_[top.next++];
    if (SgTransformNode* t = child.as_transform()) {
      if (visitor.visit(*t)) path.push_back({t, 0});
      else visitor.post_visit(*t);
    } else {
      child.accept(visitor);  // a shape: a leaf
    }
  }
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

// Pre-order walk over shared pointers (a visitor only sees references), on a stack of nodes still to visit.
void dump_into(const std::shared_ptr<SgNode>& root, std::vector<std::shared_ptr<SgRbtNode>>& out) {
  std::vector<std::shared_ptr<SgNode>> pending{root};
  while (!pending.empty()) {
    const std::shared_ptr<SgNode> node = std::move(pending.back());
    pending.pop_back();
    SgTransformNode* transform = node->as_transform();
    if (!transform) continue;
    if (auto rbt = std::dynamic_pointer_cast<SgRbtNode>(node)) out.push_back(rbt);
    const auto& kids = transform->children();
    for (auto c = kids.rbegin(); c != kids.rend(); ++c) pending.push_back(*c);
  }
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
