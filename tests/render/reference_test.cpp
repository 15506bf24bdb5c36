// Captures against the course program's own renderings (tests/reference).
// The course draws the arcball's lines antialiased, so those views allow 3% of the pixels (the wireframe's
// share) to differ; everything else (sky, ground, robots, shading) is within 5/255.
#include "engine/image/compare.h"
#include "harness.h"

namespace kf::test {
namespace {

using ReferenceTest = VulkanTest;

void expect_matches(const RgbaImage& actual, const std::string& reference, double fraction) {
  const RgbaImage expected = read_png((source_dir() / "tests" / "reference" / reference).string());
  GoldenTolerance t;
  t.min_matching_fraction = fraction;
  const ImageDiff d = compare_images(expected, actual, t);
  EXPECT_TRUE(d.within(t)) << reference << ": " << d.mismatched_pixels << " pixels differ (max " << d.max_channel_diff
                           << ")";
}

TEST_F(ReferenceTest, DefaultViewMatchesTheCourseProgram) {
  make_editor();
  expect_matches(renderer_->render(editor_->frame_desc()), "course-default-view.png", 0.97);
}

TEST_F(ReferenceTest, SolidViewMatchesTheCourseProgram) {
  run("key f\n");
  expect_matches(renderer_->render(editor_->frame_desc()), "course-solid-view.png", 0.97);
}

TEST_F(ReferenceTest, Robot1ViewMatchesTheCourseProgram) {
  run("key v\n");
  expect_matches(renderer_->render(editor_->frame_desc()), "course-robot1-view.png", 0.999);
}

}  // namespace
}  // namespace kf::test
