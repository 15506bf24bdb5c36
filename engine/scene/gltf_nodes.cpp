#include "engine/scene/gltf_nodes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kf {

std::vector<OrderedNode> preorder_nodes(const std::vector<std::vector<int>>& children, const std::vector<int>& roots) {
  const auto count = static_cast<int>(children.size());
  std::vector<bool> seen(children.size(), false);
  std::vector<OrderedNode> out;
  // An explicit stack (a file may nest thousands of levels): the node and its parent's frame index.
  std::vector<OrderedNode> stack;
  for (auto r = roots.rbegin(); r != roots.rend(); ++r) stack.push_back({*r, -1});
  while (!stack.empty()) {
    const OrderedNode n = stack.back();
    stack.pop_back();
    if (n.gltf_index < 0 || n.gltf_index >= count) {
      throw std::invalid_argument("node " + std::to_string(n.gltf_index) + " does not exist (the file has " +
                                  std::to_string(count) + " nodes)");
    }
    if (seen[static_cast<std::size_t>(n.gltf_index)]) {
      throw std::invalid_argument("node " + std::to_string(n.gltf_index) +
                                  " is reached twice (a cycle, or two parents)");
    }
    seen[static_cast<std::size_t>(n.gltf_index)] = true;
    const int frame_index = static_cast<int>(out.size());
    out.push_back(n);
    const std::vector<int>& kids = children[static_cast<std::size_t>(n.gltf_index)];
    for (auto c = kids.rbegin(); c != kids.rend(); ++c) stack.push_back({*c, frame_index});
  }
  return out;
}

std::string gltf_frame_name(const std::string& gltf_name, int index, std::set<std::string>& taken) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "node" + std::to_string(...).
  std::string name = gltf_name;
  if (name.empty()) {
    name = "node";
    name += std::to_string(index);
  }
  if (taken.count(name)) {
    name += '.';
    name += std::to_string(index);
    // Still taken (nodes "a", "a.2", "a": the third's "a.2" is the second's): ".2", ".3", ... after it.
    const std::string base = name;
    for (int k = 2; taken.count(name); ++k) {
      name = base;
      name += '.';
      name += std::to_string(k);
    }
  }
  taken.insert(name);
  return name;
}

std::optional<Trs> decompose_trs(const glm::dmat4& m, double tolerance) {
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0) return std::nullopt;
  const Vec3 c0(m[0]), c1(m[1]), c2(m[2]);
  const Vec3 s(glm::length(c0), glm::length(c1), glm::length(c2));
  const double largest = std::max({s.x, s.y, s.z});
  if (!std::isfinite(largest)) return std::nullopt;
  if (largest == 0.0) {  // all three zero: nothing below shows; the translation alone is kept
    Trs hidden;
    hidden.rbt = RigTForm(Vec3(m[3]));
    hidden.scale = Vec3(0.0);
    return hidden;
  }
  const double eps = tolerance * largest;
  // A zero column (a zero scale factor, which flattens or hides what is below): its axis is the cross product of
  // the other two; with two zero columns, the rotation takes the remaining axis the shortest way to its column.
  Vec3 x = s.x > eps ? c0 / s.x : Vec3(0.0), y = s.y > eps ? c1 / s.y : Vec3(0.0), z = s.z > eps ? c2 / s.z : Vec3(0.0);
  const int zeros = (s.x > eps ? 0 : 1) + (s.y > eps ? 0 : 1) + (s.z > eps ? 0 : 1);
  if (zeros == 1) {
    if (s.x <= eps) x = glm::cross(y, z);
    if (s.y <= eps) y = glm::cross(z, x);
    if (s.z <= eps) z = glm::cross(x, y);
  } else if (zeros == 3) {
    x = Vec3(1, 0, 0);
    y = Vec3(0, 1, 0);
    z = Vec3(0, 0, 1);
  } else if (zeros == 2) {
    const int kept = s.x > eps ? 0 : s.y > eps ? 1 : 2;
    const Vec3 axis = kept == 0 ? x : kept == 1 ? y : z;
    Vec3 unit(0.0);
    unit[kept] = 1.0;
    const Quat q = shortest_rotation(unit, axis);
    x = q * Vec3(1, 0, 0);
    y = q * Vec3(0, 1, 0);
    z = q * Vec3(0, 0, 1);
  }
  Vec3 scale = s;
  for (int i = 0; i < 3; ++i)
    if (scale[i] <= eps) scale[i] = 0.0;
  // The columns of R S divided by S must be orthonormal (no shear) and right-handed (no reflection).
  if (std::abs(glm::dot(x, y)) > tolerance || std::abs(glm::dot(y, z)) > tolerance ||
      std::abs(glm::dot(z, x)) > tolerance) {
    return std::nullopt;
  }
  if (glm::dot(glm::cross(x, y), z) <= 0.0) return std::nullopt;
  const glm::dmat3 r(x, y, z);
  Trs out;
  out.rbt = RigTForm(Vec3(m[3]), glm::normalize(glm::quat_cast(r)));
  out.scale = scale;
  return out;
}

}  // namespace kf
