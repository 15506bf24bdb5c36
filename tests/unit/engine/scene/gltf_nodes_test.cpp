// The node rules of a scene of your own (engine/scene/gltf_nodes.h): pre-order with children in glTF order, the
// naming rule, and T R S from a matrix, with the matrices that are not T R S refused.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <stdexcept>

#include "engine/scene/gltf_nodes.h"

namespace kf {
namespace {

TEST(GltfNodes, PreorderWithChildrenInGltfOrderAndEachParent) {
  // 0 -> (1 -> 3), 2; and a second root 4 -> 5.
  const std::vector<std::vector<int>> children{{1, 2}, {3}, {}, {}, {5}, {}};
  const auto order = preorder_nodes(children, {0, 4});
  const std::vector<std::pair<int, int>> want{{0, -1}, {1, 0}, {3, 1}, {2, 0}, {4, -1}, {5, 4}};
  ASSERT_EQ(order.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(order[i].gltf_index, want[i].first) << i;
    EXPECT_EQ(order[i].parent, want[i].second) << i;
  }
}

TEST(GltfNodes, ACycleATwoParentNodeOrAMissingNodeIsRefused) {
  const auto message = [](const std::vector<std::vector<int>>& children, const std::vector<int>& roots) {
    try {
      preorder_nodes(children, roots);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({{1}, {0}}, {0}), "node 0 is reached twice (a cycle, or two parents)");
  EXPECT_EQ(message({{2}, {2}, {}}, {0, 1}), "node 2 is reached twice (a cycle, or two parents)");
  EXPECT_EQ(message({{7}}, {0}), "node 7 does not exist (the file has 1 nodes)");
  EXPECT_EQ(message({{}}, {-1}), "node -1 does not exist (the file has 1 nodes)");
}

TEST(GltfNodes, AChainAHundredThousandDeepNeedsNoDeepStack) {
  std::vector<std::vector<int>> children(100000);
  for (int i = 0; i + 1 < 100000; ++i) children[static_cast<std::size_t>(i)] = {i + 1};
  const auto order = preorder_nodes(children, {0});
  ASSERT_EQ(order.size(), 100000u);
  EXPECT_EQ(order.back().gltf_index, 99999);
  EXPECT_EQ(order.back().parent, 99998);
}

TEST(GltfNodes, NamesAreKeptUnnamedNodesAreNodeIndexAndRepeatsGetTheirIndex) {
  std::set<std::string> taken;
  EXPECT_EQ(gltf_frame_name("hips", 0, taken), "hips");
  EXPECT_EQ(gltf_frame_name("", 3, taken), "node3");
  EXPECT_EQ(gltf_frame_name("hips", 5, taken), "hips.5");
  // A suffixed name an earlier node already has: nodes "a", "a.2", "a" are a, a.2 and a.2.2, never a repeat.
  std::set<std::string> names;
  EXPECT_EQ(gltf_frame_name("a", 0, names), "a");
  EXPECT_EQ(gltf_frame_name("a.2", 1, names), "a.2");
  EXPECT_EQ(gltf_frame_name("a", 2, names), "a.2.2");
  EXPECT_EQ(gltf_frame_name("a", 2, names), "a.2.3");
  EXPECT_EQ(names.size(), 4u);
  EXPECT_EQ(gltf_frame_name("node3", 7, taken), "node3.7");                        // an unnamed node took it first
  EXPECT_EQ(gltf_frame_name("Schulter \xC3\xBC", 8, taken), "Schulter \xC3\xBC");  // any UTF-8, as it is
  EXPECT_EQ(taken.size(), 5u);
}

TEST(GltfNodes, AMatrixOfTRSDecomposesToItsParts) {
  std::mt19937 rng(83);
  std::uniform_real_distribution<double> u(-5, 5), positive(0.01, 4);
  std::normal_distribution<double> g;
  for (int round = 0; round < 2000; ++round) {
    const Vec3 t(u(rng), u(rng), u(rng));
    const Quat r = glm::normalize(Quat(g(rng), g(rng), g(rng), g(rng)));
    const Vec3 s = round % 3 == 0 ? Vec3(positive(rng)) : Vec3(positive(rng), positive(rng), positive(rng));
    const glm::dmat4 m = glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
    const auto trs = decompose_trs(m);
    ASSERT_TRUE(trs) << "round " << round;
    EXPECT_LT(glm::length(trs->rbt.t - t), 1e-12);
    EXPECT_LT(
        std::min(
            glm::length(glm::dvec4(trs->rbt.r.w - r.w, trs->rbt.r.x - r.x, trs->rbt.r.y - r.y, trs->rbt.r.z - r.z)),
            glm::length(glm::dvec4(trs->rbt.r.w + r.w, trs->rbt.r.x + r.x, trs->rbt.r.y + r.y, trs->rbt.r.z + r.z))),
        1e-9)
        << "round " << round;
    EXPECT_LT(glm::length(trs->scale - s), 1e-12 * glm::length(s) + 1e-12);
  }
}

// A zero scale factor is T R S too (it flattens what is below; all three hide it): the rotation comes back from the
// other columns (one zero: the third axis is their cross product; two: the remaining column's direction, reached the
// shortest way), and the scale keeps its zeros.
TEST(GltfNodes, AMatrixWithZeroScaleFactorsIsDecomposed) {
  const Quat q = glm::angleAxis(0.8, glm::normalize(Vec3(1, -2, 0.5)));
  for (const Vec3 s : {Vec3(2, 0, 3), Vec3(0, 1.5, 1), Vec3(1, 1, 0)}) {
    const glm::dmat4 m =
        glm::translate(glm::dmat4(1.0), Vec3(1, 2, 3)) * glm::mat4_cast(q) * glm::scale(glm::dmat4(1.0), s);
    const auto trs = decompose_trs(m);
    ASSERT_TRUE(trs) << s.x << " " << s.y << " " << s.z;
    EXPECT_EQ(trs->scale, s);
    EXPECT_NEAR(std::abs(glm::dot(trs->rbt.r, q)), 1.0, 1e-12);
    EXPECT_LT(glm::length(trs->rbt.t - Vec3(1, 2, 3)), 1e-12);
  }
  // Two zeros: the matrix comes back (the rotation is one of many that do).
  const glm::dmat4 m2 = glm::mat4_cast(q) * glm::scale(glm::dmat4(1.0), Vec3(0, 2, 0));
  const auto two = decompose_trs(m2);
  ASSERT_TRUE(two);
  const glm::dmat4 back = glm::mat4_cast(two->rbt.r) * glm::scale(glm::dmat4(1.0), two->scale);
  for (int c = 0; c < 3; ++c) EXPECT_LT(glm::length(glm::dvec3(back[c] - m2[c])), 1e-12) << c;
  // All zero: the identity rotation, a zero scale.
  const auto none = decompose_trs(glm::scale(glm::translate(glm::dmat4(1.0), Vec3(0, 1, 0)), Vec3(0.0)));
  ASSERT_TRUE(none);
  EXPECT_EQ(none->scale, Vec3(0.0));
  EXPECT_EQ(none->rbt, RigTForm(Vec3(0, 1, 0)));
}

TEST(GltfNodes, AMatrixThatIsNotTRSIsRefused) {
  glm::dmat4 shear(1.0);
  shear[1][0] = 0.5;  // y's column leans into x
  EXPECT_FALSE(decompose_trs(shear));
  EXPECT_FALSE(decompose_trs(glm::scale(glm::dmat4(1.0), Vec3(1, -1, 1))));  // a reflection
  glm::dmat4 projective(1.0);
  projective[2][3] = 0.1;  // a bottom row other than (0, 0, 0, 1)
  EXPECT_FALSE(decompose_trs(projective));
  EXPECT_TRUE(decompose_trs(glm::dmat4(1.0)));
}

}  // namespace
}  // namespace kf
