#pragma once
// The node rules of a scene of your own (docs/manual.md, "A scene of your own", once it lands; issue 26): the
// frame order, the names and the T R S of a glTF file's nodes, as pure functions the glTF scene reader is built on.
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "engine/math/rigtform.h"

namespace kf {

// A node's place in the order: its glTF index and the place in the same list of its parent (-1: a root of the
// scene). The frame is sky, ground, then these.
struct OrderedNode {
  int gltf_index;
  int parent;
};

// Every node of the scene's trees in depth-first pre-order, children in glTF order, from `roots`. Throws
// std::invalid_argument naming the node where the file breaks glTF's rules: an index out of range, or a node
// reached twice (a cycle, or a node with two parents).
std::vector<OrderedNode> preorder_nodes(const std::vector<std::vector<int>>& children, const std::vector<int>& roots);

// The frame name of glTF node `index`: its `name`, or "node<INDEX>" when it has none; a name an earlier node has
// already taken (in `taken`, which this adds to) gets ".<INDEX>" appended, and when that is taken too ".2", ".3", ...
// after it, so every name is unique. Names are kept as they are (any UTF-8).
std::string gltf_frame_name(const std::string& gltf_name, int index, std::set<std::string>& taken);

// A node's local transform as T R S: T and R its RBT, S its scale.
struct Trs {
  RigTForm rbt;
  Vec3 scale{1.0};
};
// A glTF `matrix` (column-major, as glTF and glm store it) as T R S, or nothing where it is not one: a shear, a
// negative determinant (a reflection), a zero scale, or a bottom row other than (0, 0, 0, 1). `tolerance` is
// relative to the matrix's scale.
std::optional<Trs> decompose_trs(const glm::dmat4& m, double tolerance = 1e-6);

}  // namespace kf
