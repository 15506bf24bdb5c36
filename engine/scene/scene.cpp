#include "engine/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <map>

namespace kf {

std::vector<std::string> Scene::node_names() const {
  std::vector<std::string> names;
  names.reserve(rbt_nodes.size());
  for (const auto& node : rbt_nodes) names.push_back(node->name());
  return names;
}

Scene Scene::clone() const {
  Scene out;
  std::map<const SgNode*, std::shared_ptr<SgRbtNode>> copies;
  // Transform nodes are copied; shape nodes are immutable leaves and shared. Iteratively: each copied node's children
  // are copied in order off a stack of (original, copy) pairs.
  const auto copy_of = [&](const std::shared_ptr<SgNode>& node) -> std::shared_ptr<SgNode> {
    if (!node->as_transform()) return node;
    if (auto rbt = std::dynamic_pointer_cast<SgRbtNode>(node)) {
      auto r = std::make_shared<SgRbtNode>(rbt->name(), rbt->rbt());
      r->set_scale(rbt->scale());
      copies[node.get()] = r;
      return r;
    }
    return std::make_shared<SgTransformNode>(node->name());
  };
  out.root = std::static_pointer_cast<SgTransformNode>(copy_of(root));
  std::vector<std::pair<const SgTransformNode*, SgTransformNode*>> pending{{root.get(), out.root.get()}};
  while (!pending.empty()) {
    const auto [from, to] = pending.back();
    pending.pop_back();
    for (const auto& child : from->children()) {
      std::shared_ptr<SgNode> fresh = copy_of(child);
      if (SgTransformNode* t = fresh->as_transform()) pending.push_back({child->as_transform(), t});
      to->add_child(std::move(fresh));
    }
  }
  auto mapped = [&](const std::shared_ptr<SgRbtNode>& n) { return n ? copies.at(n.get()) : nullptr; };
  out.sky = mapped(sky);
  out.ground = mapped(ground);
  out.robot1 = mapped(robot1);
  out.robot2 = mapped(robot2);
  for (const auto& n : rbt_nodes) out.rbt_nodes.push_back(mapped(n));
  out.parents = parents;
  for (const SgRbtNode* e : eyes) out.eyes.push_back(copies.at(e).get());
  out.meshes = meshes;
  out.source = source;
  out.gltf_nodes = gltf_nodes;
  return out;
}

std::optional<std::size_t> frame_index_of(const Scene& scene, const std::string& name) {
  for (std::size_t i = 0; i < scene.rbt_nodes.size(); ++i) {
    if (scene.rbt_nodes[i]->name() == name) return i;
  }
  return std::nullopt;
}

std::optional<std::size_t> frame_index_of(const Scene& scene, const SgRbtNode* node) {
  for (std::size_t i = 0; i < scene.rbt_nodes.size(); ++i) {
    if (scene.rbt_nodes[i].get() == node) return i;
  }
  return std::nullopt;
}

std::string view_name(const Scene& scene, View view) { return eye_node(scene, view)->name(); }

std::optional<View> view_from_name(const Scene& scene, std::string_view name) {
  for (View v = 0; v < scene.eyes.size(); ++v) {
    if (scene.eyes[v]->name() == name) return v;
  }
  return std::nullopt;
}

SgRbtNode* eye_node(const Scene& scene, View view) {
  return view < scene.eyes.size() ? scene.eyes[view] : scene.sky.get();
}

std::string view_names(const Scene& scene) {
  std::string out;
  for (std::size_t i = 0; i < scene.eyes.size(); ++i) {
    if (i) out += i + 1 == scene.eyes.size() ? " or " : ", ";
    out += scene.eyes[i]->name();
  }
  return out;
}

bool uniform_scale(const Vec3& s) {
  const double largest = std::max({std::abs(s.x), std::abs(s.y), std::abs(s.z)});
  const double smallest = std::min({std::abs(s.x), std::abs(s.y), std::abs(s.z)});
  return largest > 0.0 && largest - smallest <= 1e-5 * largest;  // a zero scale hides: nothing to drag through
}

namespace {

// `node`'s placement under `parent` (null: under the root), its local RBT `l`.
WorldPlacement placed(const WorldPlacement* parent, const SgRbtNode& node, const RigTForm& l) {
  const WorldPlacement above = parent ? *parent : WorldPlacement{};
  WorldPlacement w;
  const Vec3& s = node.scale();
  // The rigid part: the parent's uniform scale stretches the node's offset. With no scale anywhere this is the
  // plain product of RBTs (the robots' frames, bit for bit).
  w.rigid = above.scale == 1.0 ? above.rigid * l : above.rigid * RigTForm(above.scale * l.t, l.r);
  w.scale = above.scale * (s.x + s.y + s.z) / 3.0;
  w.non_uniform = above.non_uniform ? above.non_uniform : (uniform_scale(s) ? nullptr : &node);
  glm::dmat4 local = rigtform_to_matrix(l);
  if (s != Vec3(1.0)) local = glm::scale(local, s);
  w.matrix = parent ? above.matrix * local : local;
  return w;
}

template <class LocalOf>
void placements_of(const Scene& scene, const LocalOf& local_of, std::vector<WorldPlacement>& out) {
  out.resize(scene.rbt_nodes.size());
  for (std::size_t i = 0; i < scene.rbt_nodes.size(); ++i) {  // parents come first in the frame
    const int p = scene.parents[i];
    out[i] = placed(p < 0 ? nullptr : &out[static_cast<std::size_t>(p)], *scene.rbt_nodes[i], local_of(i));
  }
}

}  // namespace

void world_placements(const Scene& scene, std::vector<WorldPlacement>& out) {
  placements_of(
      scene, [&](std::size_t i) { return scene.rbt_nodes[i]->rbt(); }, out);
}

void world_placements(const Scene& scene, const std::vector<RigTForm>& frame, std::vector<WorldPlacement>& out) {
  placements_of(
      scene, [&](std::size_t i) { return frame.at(i); }, out);
}

WorldPlacement world_placement(const Scene& scene, std::size_t index) {
  // Only the chain from the root down to the node.
  std::vector<std::size_t> chain{index};
  for (int p = scene.parents.at(index); p >= 0; p = scene.parents[static_cast<std::size_t>(p)])
    chain.push_back(static_cast<std::size_t>(p));
  std::optional<WorldPlacement> w;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    w = placed(w ? &*w : nullptr, *scene.rbt_nodes[*it], scene.rbt_nodes[*it]->rbt());
  return *w;
}

void collect_scene_draws(const Scene& scene, SceneDraws& out) {
  collect_draw_list(scene.root, out.items);
  out.meshes.clear();
  out.joint_matrices.clear();
  out.mesh_pick_owner.clear();
  if (!scene.meshes) return;
  world_placements(scene, out.placements);
  const MeshSet& set = *scene.meshes;
  auto next_pick = [&] { return static_cast<std::uint32_t>(out.items.size() + out.mesh_pick_owner.size() + 1); };
  for (const MeshInstance& instance : set.instances) {
    const auto joint_base = static_cast<std::uint32_t>(out.joint_matrices.size());
    const std::uint32_t pick_base = next_pick();
    if (instance.skin >= 0) {
      // glTF's joint matrix is inverse(world of the mesh's node) x world of joint x inverse bind; the vertex then
      // goes through the mesh node's world matrix, which cancels the first factor.
      const MeshSkin& skin = set.skins[static_cast<std::size_t>(instance.skin)];
      for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        out.joint_matrices.emplace_back(out.placements[skin.joints[j]].matrix * skin.inverse_bind[j]);
        out.mesh_pick_owner.push_back(scene.rbt_nodes[skin.joints[j]].get());
      }
    } else {
      out.joint_matrices.emplace_back(out.placements[instance.node].matrix);
      out.mesh_pick_owner.push_back(scene.rbt_nodes[instance.node].get());
    }
    for (const std::size_t p : instance.primitives) {
      out.meshes.push_back({static_cast<std::uint32_t>(p), joint_base, pick_base, glm::vec4(1.0f), false});
    }
  }
}

std::vector<std::size_t> trail_roots(const Scene& scene) {
  if (scene.robots()) return {*frame_index_of(scene, scene.robot1.get()), *frame_index_of(scene, scene.robot2.get())};
  std::vector<std::size_t> roots;
  if (!scene.meshes) return roots;
  // The nodes that draw a mesh or are a skin's joints; then each root above one of them.
  std::vector<std::size_t> holders;
  for (const MeshInstance& inst : scene.meshes->instances) holders.push_back(inst.node);
  for (const MeshSkin& skin : scene.meshes->skins)
    holders.insert(holders.end(), skin.joints.begin(), skin.joints.end());
  for (std::size_t i = 2; i < scene.rbt_nodes.size(); ++i) {
    if (scene.parents[i] >= 0) continue;
    for (const std::size_t holder : holders) {
      std::size_t n = holder;
      while (scene.parents[n] >= 0 && n != i) n = static_cast<std::size_t>(scene.parents[n]);
      if (n == i) {
        roots.push_back(i);
        break;
      }
    }
  }
  return roots;
}

const SgRbtNode* picked_node(const Scene& scene, const SceneDraws& draws, std::uint32_t id) {
  if (id == 0) return nullptr;
  if (id <= draws.items.size()) {
    const SgRbtNode* owner = draws.items[id - 1].owner;
    return owner == scene.ground.get() ? nullptr : owner;
  }
  const std::size_t k = id - draws.items.size() - 1;
  return k < draws.mesh_pick_owner.size() ? draws.mesh_pick_owner[k] : nullptr;
}

}  // namespace kf
