// Instanced drawing and frustum culling (engine/render/renderer.cpp): each shape kind is one instanced draw, and a
// shape wholly outside the view frustum is left out without changing a pixel or a pick.
#include <cstring>

#include "engine/render/renderer.h"
#include "engine/scene/robot_scene.h"
#include "harness.h"

namespace kf::test {
namespace {

using InstancingTest = VulkanTest;

// The default view: 21 shapes of three kinds, recorded as three instanced draws and the arcball's (the parts wholly
// outside the 512 x 512 frame are left out).
TEST_F(InstancingTest, TheDefaultViewIsOneDrawAShapeKind) {
  Scene scene = make_robot_scene();
  const auto items = collect_draw_list(scene.root);
  ASSERT_EQ(items.size(), 21u);
  FrameDesc desc;
  desc.items = &items;
  desc.view = rigtform_to_matrix(inv(scene.sky->rbt()));
  desc.arcball = glm::dmat4(1.0);
  (void)renderer_->render(desc);
  const Renderer::PassStats& stats = rendering_->renderer.last_pass_stats();
  EXPECT_GT(stats.culled, 0u);
  EXPECT_LT(stats.culled, 8u);
  EXPECT_EQ(stats.instances + stats.culled, 22u);
  EXPECT_EQ(stats.draws, 4u);  // cubes, spheres, the ground, the arcball
}

// A crowd seen from (0, 2, 8): most robots lie past the far plane (50) or beside the frustum and are culled; the
// picture and the picks are byte for byte those with culling off, and a robot cut by the frame's edge is drawn.
TEST_F(InstancingTest, CullingChangesNoPixelAndNoPick) {
  const auto root = make_robot_crowd(200);
  const auto items = collect_draw_list(root);
  FrameDesc desc;
  desc.items = &items;
  desc.view = rigtform_to_matrix(inv(RigTForm(Vec3(0, 2, 8))));
  Renderer& r = rendering_->renderer;
  const RgbaImage culled = renderer_->render(desc);
  const Renderer::PassStats with = r.last_pass_stats();
  r.set_culling(false);
  const RgbaImage all = renderer_->render(desc);
  const Renderer::PassStats without = r.last_pass_stats();
  EXPECT_GT(with.culled, items.size() / 2);
  EXPECT_EQ(with.culled + with.instances, items.size());
  EXPECT_EQ(without.culled, 0u);
  EXPECT_EQ(without.instances, items.size());
  EXPECT_EQ(with.draws, 2u);  // cubes and spheres
  ASSERT_EQ(culled.pixels.size(), all.pixels.size());
  EXPECT_TRUE(culled.pixels == all.pixels) << "culling changed the picture";
  // Robots cut by the frame's left and right edges are drawn: those columns differ from an empty frame's.
  const std::vector<DrawItem> none;
  FrameDesc empty = desc;
  empty.items = &none;
  const RgbaImage sky = renderer_->render(empty);
  for (const int x : {0, culled.width - 1}) {
    int drawn = 0;
    for (int y = 0; y < culled.height; ++y) drawn += std::memcmp(culled.at(x, y), sky.at(x, y), 4) != 0;
    EXPECT_GT(drawn, 10) << "column " << x;
  }
  std::vector<std::uint32_t> picks_all;
  for (int y = 16; y < 512; y += 64)
    for (int x = 16; x < 512; x += 64) picks_all.push_back(renderer_->pick(desc, x, y));
  r.set_culling(true);
  std::size_t i = 0, hits = 0;
  for (int y = 16; y < 512; y += 64) {
    for (int x = 16; x < 512; x += 64) {
      const std::uint32_t id = renderer_->pick(desc, x, y);
      EXPECT_EQ(id, picks_all[i++]) << x << ", " << y;
      hits += id != 0;
    }
  }
  EXPECT_GT(hits, 5u);
}

}  // namespace
}  // namespace kf::test
