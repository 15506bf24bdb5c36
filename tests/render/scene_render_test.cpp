// A scene of your own on the device (docs/manual.md, "A scene of your own"): a textured quad's colours, a skinned
// arm drawn where glTF's formula puts its vertices, and the id pass giving joints.
#include <glm/gtc/quaternion.hpp>

#include <functional>

#include "../unit/test_characters.h"
#include "engine/image/compare.h"
#include "engine/render/gpu_mesh.h"
#include "engine/scene/gltf_scene.h"
#include "harness.h"

namespace kf::test {
namespace {

class SceneRenderTest : public VulkanTest {
 protected:
  // Opens `b` (written as FILE.glb in the test's folder) as the scene of a fresh editor.
  Editor& open(GltfBuilder& b, const std::string& file = "scene.glb") {
    const std::string bytes = b.glb();
    std::ofstream((out_dir_ / file).string(), std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return make_editor("animation.json", 512, 512, (out_dir_ / file).string());
  }
  // Where world point p lands in the current eye's 512 x 512 image (pixel column and row).
  glm::dvec2 screen_of(const glm::dvec3& p) {
    const FrameDesc desc = editor_->frame_desc();
    const glm::dvec4 clip = projection_matrix(512, 512) * desc.view * glm::dvec4(p, 1.0);
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    return {(ndc.x + 1.0) * 256.0, (ndc.y + 1.0) * 256.0};  // Vulkan's y is down already
  }
  static std::array<int, 3> pixel(const RgbaImage& image, glm::dvec2 at) {
    EXPECT_TRUE(at.x >= 0 && at.y >= 0 && at.x < image.width && at.y < image.height) << at.x << "," << at.y;
    at = glm::clamp(at, glm::dvec2(0.0), glm::dvec2(image.width - 1, image.height - 1));
    const auto i =
        (static_cast<std::size_t>(at.y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(at.x)) * 4;
    return {image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]};
  }
};

int srgb(double linear) {
  const double s = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
  return static_cast<int>(std::lround(s * 255.0));
}

// Solid shading: base colour = baseColorFactor (linear) x the texel (sRGB, decoded to linear), encoded to sRGB by
// the target. Red x 0.5 in red is srgb(0.5) = 188; the other texels' red is 0 or (white) 188 too.
// The texture's four quarters, seen at the quarters' centres of the quad.
void expect_quarters(const RgbaImage& image, const std::function<glm::dvec2(glm::dvec3)>& screen_of,
                     const std::string& what) {
  const int half = srgb(0.5);
  struct Expect {
    glm::dvec3 at;
    std::array<int, 3> rgb;
  };
  for (const Expect& e : {Expect{{-0.5, 0.5, 0}, {half, 0, 0}}, Expect{{0.5, 0.5, 0}, {0, 255, 0}},
                          Expect{{-0.5, -0.5, 0}, {0, 0, 255}}, Expect{{0.5, -0.5, 0}, {half, 255, 255}}}) {
    const glm::dvec2 at = screen_of(e.at);
    const auto i =
        (static_cast<std::size_t>(at.y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(at.x)) * 4;
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(image.pixels[i + static_cast<std::size_t>(c)], e.rgb[static_cast<std::size_t>(c)], 1)
          << what << ": " << e.at.x << "," << e.at.y << " channel " << c;
  }
}

TEST_F(SceneRenderTest, ATexturedQuadShowsFactorTimesTexel) {
  GltfBuilder b = textured_quad();
  open(b);
  run("key f\n");
  const int half = srgb(0.5);
  expect_quarters(
      renderer_->render(editor_->frame_desc()), [&](glm::dvec3 p) { return screen_of(p); }, "2 x 2");
  // Without the texture the quad is the factor alone (white x factor).
  GltfBuilder plain = textured_quad();
  plain.doc()["materials"][0]["pbrMetallicRoughness"].erase("baseColorTexture");
  open(plain, "plain.glb");
  run("key f\n");
  const auto got = pixel(renderer_->render(editor_->frame_desc()), screen_of({-0.5, 0.5, 0}));
  EXPECT_NEAR(got[0], half, 1);
  EXPECT_EQ(got[1], 255);
  EXPECT_EQ(got[2], 255);
}

// A texture wider than the device's textures can be (lavapipe: maxImageDimension2D 16384) is drawn from a copy of
// half the size (engine/render/gpu_mesh.h, fit_image), with the validation layer's silence: the quad shows the
// same four quarters. Without the copy, creating the image is an error of the validation layer.
TEST_F(SceneRenderTest, ATextureWiderThanTheDeviceAllowsIsDrawnFromASmallerCopy) {
  const std::uint32_t limit = context_->properties().limits.maxImageDimension2D;
  GltfBuilder b = textured_quad(static_cast<int>(limit) + 16, 4);
  open(b);
  run("key f\n");
  expect_quarters(
      renderer_->render(editor_->frame_desc()), [&](glm::dvec3 p) { return screen_of(p); },
      std::to_string(limit + 16) + " x 4");
}

// fit_image on its own: each side divided by the smallest whole factor that fits, a texel the mean of its block
// (cut at the edge); an image that fits comes back as it is.
TEST(FitImage, DividesBySmallestWholeFactorAndAveragesEachBlock) {
  MeshImage image{5, 2, {}};
  for (int i = 0; i < 10; ++i) image.rgba.insert(image.rgba.end(), {static_cast<std::uint8_t>(10 * i), 0, 0, 255});
  const MeshImage same = fit_image(image, 5);
  EXPECT_EQ(same.width, 5);
  EXPECT_EQ(same.rgba, image.rgba);
  const MeshImage half = fit_image(image, 4);  // factor 2: 3 x 1
  ASSERT_EQ(half.width, 3);
  ASSERT_EQ(half.height, 1);
  // Blocks {0, 10, 50, 60}, {20, 30, 70, 80}, {40, 90}: means 30, 50, 65.
  EXPECT_EQ(half.rgba, (std::vector<std::uint8_t>{30, 0, 0, 255, 50, 0, 0, 255, 65, 0, 0, 255}));
  const MeshImage third = fit_image(image, 2);  // factor 3: 2 x 1
  ASSERT_EQ(third.width, 2);
  // {0, 10, 20, 50, 60, 70} = 35, {30, 40, 80, 90} = 60.
  EXPECT_EQ(third.rgba, (std::vector<std::uint8_t>{35, 0, 0, 255, 60, 0, 0, 255}));
}

// The arm with its lower joint turned 45 degrees about z: the far half of the bar rises from the elbow, where glTF's
// formula (evaluated here: rest worlds Rz(30) and Rz(30) T(1, 0, 0), their inverses as inverse binds) puts it; the
// near half, whose joint rests, stays in the bind pose (along x from the origin).
TEST_F(SceneRenderTest, ASkinnedArmIsDrawnWhereGltfsFormulaPutsItAndPicksItsJoints) {
  GltfBuilder b = skinned_arm();
  open(b);
  run("key f\n");
  const std::size_t lower = *frame_index_of(editor_->scene(), std::string("lower"));
  const glm::dquat bend = glm::angleAxis(M_PI / 4, glm::dvec3(0, 0, 1));
  editor_->scene().rbt_nodes[lower]->set_rbt(RigTForm(Vec3(1, 0, 0), bend));
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const glm::dmat4 rz30{{c, s, 0, 0}, {-s, c, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  const glm::dmat4 g_upper = rz30,
                   g_lower = rz30 * glm::translate(glm::dmat4(1.0), glm::dvec3(1, 0, 0)) * glm::mat4_cast(bend);
  const glm::dmat4 ibm_upper = glm::inverse(rz30),
                   ibm_lower = glm::inverse(rz30 * glm::translate(glm::dmat4(1.0), glm::dvec3(1, 0, 0)));
  auto skinned = [&](glm::dvec3 v) {  // vertices with x < 1 follow upper, x > 1 lower (weights 1)
    const glm::dmat4 m = v.x < 1 ? g_upper * ibm_upper : g_lower * ibm_lower;
    return glm::dvec3(m * glm::dvec4(v, 1.0));
  };
  const RgbaImage image = renderer_->render(editor_->frame_desc());
  const std::array<int, 3> clear{srgb(kClearColour.r), srgb(kClearColour.g), srgb(kClearColour.b)};
  const glm::dvec3 far_end = skinned({1.75, 0.0, 0.0}), near_half = skinned({0.5, 0.0, 0.0});
  EXPECT_NE(pixel(image, screen_of(far_end)), clear) << "nothing drawn where the formula puts the forearm";
  EXPECT_NE(pixel(image, screen_of(near_half)), clear);
  // Where the forearm was before the bend there is only sky now.
  EXPECT_EQ(pixel(image, screen_of(glm::dvec3(1.75, 0, 0))), clear);
  // The id pass: the joint with the largest weight at the provoking (first) vertex: lower beyond x = 1.5, upper
  // before it (the vertices at x = 1 are half and half, and a tie goes to the lower joint index, upper's).
  auto pick_at = [&](glm::dvec3 p) {
    const glm::dvec2 at = screen_of(p);
    run("key p\nclick left " + std::to_string(static_cast<int>(at.x)) + " " + std::to_string(static_cast<int>(at.y)) +
        "\n");
    return editor_->picked() ? editor_->picked()->name() : std::string("nothing");
  };
  EXPECT_EQ(pick_at(far_end), "lower");
  EXPECT_EQ(pick_at(skinned({1.25, 0.0, 0.0})), "upper");
  EXPECT_EQ(pick_at(near_half), "upper");
  EXPECT_EQ(pick_at(glm::dvec3(1.75, 0, 0)), "nothing");
}

// Onion skins ghost every mesh: stopped on keyframe 2 of 3 (the arm straight), the ghosts of keyframe 1 (the
// forearm turned 90 degrees, warm) and keyframe 3 (turned 30 degrees, cool) lie over the sky where glTF's formula
// puts those poses' forearms. (The joint rests at Rz(30) (1, 0, 0), not where the bind pose has the elbow, so the
// forearm turns about that point.)
TEST_F(SceneRenderTest, OnionSkinsGhostTheMeshes) {
  GltfBuilder b = skinned_arm();
  open(b);
  const std::size_t lower = *frame_index_of(editor_->scene(), std::string("lower"));
  auto set_bend = [&](double angle) {
    editor_->scene().rbt_nodes[lower]->set_rbt(RigTForm(Vec3(1, 0, 0), glm::angleAxis(angle, glm::dvec3(0, 0, 1))));
  };
  set_bend(M_PI / 2);
  run("key n\n");
  set_bend(0.0);
  run("key n\n");
  set_bend(M_PI / 6);
  run("key n\nkey <\nkey f\n");  // back on keyframe 2: straight
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const glm::dmat4 rz30{{c, s, 0, 0}, {-s, c, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  const glm::dmat4 rest = rz30 * glm::translate(glm::dmat4(1.0), glm::dvec3(1, 0, 0));
  auto forearm = [&](double angle, glm::dvec3 v) {  // G(lower) IBM(lower) v
    return glm::dvec3(rest * glm::mat4_cast(glm::angleAxis(angle, glm::dvec3(0, 0, 1))) * glm::inverse(rest) *
                      glm::dvec4(v, 1.0));
  };
  const glm::dvec3 up = forearm(M_PI / 2, {1.3, 0, 0}), tilted = forearm(M_PI / 6, {1.5, 0, 0});
  const std::array<int, 3> clear{srgb(kClearColour.r), srgb(kClearColour.g), srgb(kClearColour.b)};
  RgbaImage image = renderer_->render(editor_->frame_desc());
  EXPECT_EQ(pixel(image, screen_of(up)), clear);
  EXPECT_EQ(pixel(image, screen_of(tilted)), clear);
  run("key o\n");
  image = renderer_->render(editor_->frame_desc());
  const auto ghost_up = pixel(image, screen_of(up)), ghost_tilted = pixel(image, screen_of(tilted));
  EXPECT_NE(ghost_up, clear);
  EXPECT_NE(ghost_tilted, clear);
  EXPECT_GT(ghost_up[0], ghost_up[2]) << "the keyframe before is warm";
  EXPECT_GT(ghost_tilted[2], ghost_tilted[0]) << "the keyframe after is cool";
}

}  // namespace
}  // namespace kf::test
