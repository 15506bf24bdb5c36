// keyframer-render's core: step ranges, byte-identical splits, the editor's capture at the same step.
#include <fstream>

#include "engine/image/compare.h"
#include "harness.h"
#include "tools/render/batch.h"
#include "tools/render/contact_sheet.h"

namespace kf::test {
namespace {

Animation wave() {
  return read_animation_file((source_dir() / "assets/animations/wave.json").string(), make_robot_scene().node_names());
}

std::string bytes_of(const fs::path& p) {
  std::string bytes(static_cast<std::size_t>(fs::file_size(p)), '\0');
  std::ifstream(p, std::ios::binary).read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return bytes;
}

TEST(FarmRange, PartsCoverEveryStepOnceInOrder) {
  for (std::int64_t total : {1, 2, 7, 29, 721, 1000}) {
    for (std::int64_t count : {1, 2, 3, 5, 8, 50}) {
      std::int64_t next = 0;
      for (std::int64_t i = 0; i < count; ++i) {
        const StepRange r = farm_range(total, i, count);
        EXPECT_EQ(r.first, std::min(next, total)) << total << " " << count << " " << i;
        EXPECT_LE(r.first, r.end);
        next = r.end;
      }
      EXPECT_EQ(next, total) << total << " " << count;
    }
  }
}

TEST(ContactSheet, EvenlySpacedStepsIncludeBothEnds) {
  EXPECT_EQ(sheet_steps(0, 721, 5), (std::vector<std::int64_t>{0, 180, 360, 540, 720}));
  EXPECT_EQ(sheet_steps(10, 13, 12), (std::vector<std::int64_t>{10, 11, 12}));
  EXPECT_EQ(sheet_steps(4, 5, 12), (std::vector<std::int64_t>{4}));
}

using BatchTest = VulkanTest;

TEST_F(BatchTest, TotalStepsRunFromZeroToTheLastInclusive) {
  BatchRenderer batch(*renderer_, wave(), 120, kSkyView);
  EXPECT_EQ(batch.total_steps(), 6 * 120 + 1);  // 9 keyframes: t from 0 to 6
}

TEST_F(BatchTest, ARangeRenderedWholeOrInTwoHalvesGivesTheSameBytes) {
  renderer_->resize({160, 120});
  BatchRenderer batch(*renderer_, wave(), 120, kSkyView);
  fs::create_directories(out_dir_ / "whole");
  fs::create_directories(out_dir_ / "halves");
  BatchOutput whole{(out_dir_ / "whole").string(), 2, {}, {}};
  render_range(batch, {200, 230}, whole);
  BatchOutput halves{(out_dir_ / "halves").string(), 1, {}, {}};
  render_range(batch, {215, 230}, halves);  // out of order on purpose
  render_range(batch, {200, 215}, halves);
  int files = 0;
  for (const auto& e : fs::directory_iterator(out_dir_ / "whole")) {
    ++files;
    const fs::path other = out_dir_ / "halves" / e.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_EQ(bytes_of(e.path()), bytes_of(other)) << e.path().filename();
  }
  EXPECT_EQ(files, 30);
  EXPECT_TRUE(fs::exists(out_dir_ / "whole" / "frame_00229.png"));
}

// --loop N: the file's range N times in its mode, frames numbered by playback step. The wave's keyframes 1 .. 3 at
// S = 120 are steps 120 .. 360 (T = 240).
TEST_F(BatchTest, ALoopedRenderRepeatsTheRangeAsTheEditorPlaysIt) {
  renderer_->resize({96, 72});
  Animation anim = wave();
  anim.range = KeyRange{1, 3};
  BatchRenderer once(*renderer_, anim, 120, kSkyView);
  EXPECT_EQ(once.frames().first, 120);  // without --loop: the range's steps, numbered by step
  EXPECT_EQ(once.frames().end, 361);
  anim.playback_mode = PlaybackMode::ping_pong;
  BatchOptions two;
  two.loops = 2;
  BatchRenderer ping(*renderer_, anim, 120, kSkyView, two);
  EXPECT_EQ(ping.frames().first, 0);
  EXPECT_EQ(ping.frames().end, 480);
  for (const std::int64_t k : {0, 37, 240}) {
    EXPECT_EQ(ping.render_step(240 + k).pixels, ping.render_step(240 - k).pixels) << k;  // T + k shows T - k
    EXPECT_EQ(ping.render_step(k).pixels, once.render_step(120 + k).pixels) << k;
  }
  anim.playback_mode = PlaybackMode::once;  // once, looped, is a loop
  BatchRenderer loop(*renderer_, anim, 120, kSkyView, two);
  EXPECT_EQ(loop.render_step(240 + 37).pixels, loop.render_step(37).pixels);
  EXPECT_EQ(loop.timeline_step(240 + 37), 120 + 37);
}

// --onion and --trail draw over the scene: the frame differs from the plain one where the ghosts and the trail are,
// and only there (the sky's corner pixel stays).
TEST_F(BatchTest, OnionSkinsAndTrailsDrawIntoTheFrame) {
  renderer_->resize({160, 120});
  BatchRenderer plain(*renderer_, wave(), 120, kSkyView);
  BatchOptions options;
  options.onion = true;
  BatchRenderer onion(*renderer_, wave(), 120, kSkyView, options);
  options.onion = false;
  options.trail_nodes = {*frame_index_of(make_robot_scene(), "robot1_lower_right_arm")};
  BatchRenderer trail(*renderer_, wave(), 120, kSkyView, options);
  const RgbaImage a = plain.render_step(300), b = onion.render_step(300), c = trail.render_step(300);
  const auto differing = [&](const RgbaImage& x) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4)
      n += a.pixels[i] != x.pixels[i] ? std::size_t{1} : std::size_t{0};
    return n;
  };
  EXPECT_GT(differing(b), 20u);
  EXPECT_GT(differing(c), 3u);
  EXPECT_EQ(std::vector<std::uint8_t>(b.pixels.begin(), b.pixels.begin() + 4),
            std::vector<std::uint8_t>(a.pixels.begin(), a.pixels.begin() + 4));
}

TEST_F(BatchTest, ABatchFrameIsTheEditorsCaptureAtTheSameStep) {
  // The editor with the arcball hidden (a batch frame has none), playing the same file.
  make_editor((source_dir() / "assets/animations/wave.json").string());
  run("key a\nkey i\nkey y\ntick 77\ncapture editor.png\n");
  BatchRenderer batch(*renderer_, wave(), 120, kSkyView);
  const RgbaImage from_batch = batch.render_step(77);
  const RgbaImage from_editor = read_png((out_dir_ / "editor.png").string());
  ASSERT_EQ(from_batch.width, from_editor.width);
  EXPECT_EQ(from_batch.pixels, from_editor.pixels);
}

// The file a rendered range writes for step k holds step k: frame_00077.png of a range render equals the editor's
// capture after 77 playback steps, byte for byte (the range tests above only compare renders with each other).
TEST_F(BatchTest, ARangeFileHoldsTheEditorsCaptureAtItsStep) {
  make_editor((source_dir() / "assets/animations/wave.json").string());
  run("key a\nkey i\nkey y\ntick 77\ncapture editor.png\n");
  BatchRenderer batch(*renderer_, wave(), 120, kSkyView);
  fs::create_directories(out_dir_ / "range");
  render_range(batch, {75, 80}, BatchOutput{(out_dir_ / "range").string(), 2, {}, {}});
  // The same pixels (a batch frame's PNG is encoded for speed, a capture's for size: other bytes, both lossless).
  const auto pixels = [&](const std::string& f) { return read_png((out_dir_ / f).string()).pixels; };
  EXPECT_EQ(pixels("range/frame_00077.png"), pixels("editor.png"));
  EXPECT_NE(pixels("range/frame_00078.png"), pixels("editor.png"));
}

// A retimed, eased file renders at step k what the editor shows after k playback steps.
TEST_F(BatchTest, ARetimedFrameIsTheEditorsCaptureAtTheSameStep) {
  Animation anim = wave();
  anim.timing.resize(anim.keyframes.size());
  anim.timing[1] = {30, Ease::in};
  anim.timing[2] = {15, Ease::hold};
  write_animation_file((out_dir_ / "timed.json").string(), anim, make_robot_scene().node_names());
  make_editor("timed.json");
  run("key a\nkey i\nkey y\ntick 40\ncapture editor.png\n");
  BatchRenderer batch(*renderer_, anim, 120, kSkyView);
  EXPECT_EQ(batch.total_steps(), 30 + 15 + 4 * 120 + 1);  // six segments, two retimed
  EXPECT_EQ(batch.render_step(40).pixels, read_png((out_dir_ / "editor.png").string()).pixels);
}

TEST_F(BatchTest, RobotViewsFollowTheRobot) {
  renderer_->resize({128, 128});
  BatchRenderer sky(*renderer_, wave(), 120, kSkyView);
  BatchRenderer robot(*renderer_, wave(), 120, View{2});
  const ImageDiff d = compare_images(sky.render_step(0), robot.render_step(0), GoldenTolerance{});
  EXPECT_FALSE(d.within(GoldenTolerance{}));
}

}  // namespace
}  // namespace kf::test
