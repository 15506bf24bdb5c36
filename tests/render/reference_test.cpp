// Captures against the course program's own renderings (tests/reference), pixel by pixel within 16/255.
// The default and solid views show the arcball; it is drawn with the current shader as the course draws it (lit
// edges, darker where they face away from the lights; plain under 'f'), so 99.5% of their pixels match. What
// differs is a line pixel here and there where the two rasterizers step a line differently. The robot1 view has
// no arcball: 99.9%.
#include "engine/image/compare.h"
#include "harness.h"

namespace kf::test {
namespace {

using ReferenceTest = VulkanTest;

void expect_matches(const RgbaImage& actual, const std::string& reference, double fraction) {
  const RgbaImage expected = read_png((source_dir() / "tests" / "reference" / reference).string());
  GoldenTolerance t;
  t.max_channel_diff = 16;
  t.min_matching_fraction = fraction;
  const ImageDiff d = compare_images(expected, actual, t);
  EXPECT_TRUE(d.within(t)) << reference << ": " << d.mismatched_pixels << " of " << d.total_pixels
                           << " pixels differ (max " << d.max_channel_diff << ")";
}

TEST_F(ReferenceTest, DefaultViewMatchesTheCourseProgram) {
  make_editor();
  expect_matches(renderer_->render(editor_->frame_desc()), "course-default-view.png", 0.995);
}

TEST_F(ReferenceTest, SolidViewMatchesTheCourseProgram) {
  run("key f\n");
  expect_matches(renderer_->render(editor_->frame_desc()), "course-solid-view.png", 0.995);
}

TEST_F(ReferenceTest, Robot1ViewMatchesTheCourseProgram) {
  run("key v\n");
  expect_matches(renderer_->render(editor_->frame_desc()), "course-robot1-view.png", 0.999);
}

}  // namespace
}  // namespace kf::test
