// keyframer-compare's core: folders of PNGs compared pairwise, the CI table, the HTML report, the golden check.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/io/file_io.h"
#include "tools/compare/compare_report.h"

namespace kf {
namespace {

namespace fs = std::filesystem;

RgbaImage gradient(int w, int h) {
  RgbaImage img;
  img.width = w;
  img.height = h;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      img.pixels.insert(img.pixels.end(),
                        {static_cast<std::uint8_t>(x * 8), static_cast<std::uint8_t>(y * 8), 90, 255});
    }
  }
  return img;
}

class CompareTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(KEYFRAMER_TEST_OUTPUT_DIR) / "CompareTest" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "expected");
    fs::create_directories(dir_ / "actual");
  }
  std::string at(const std::string& side, const std::string& name) const { return (dir_ / side / name).string(); }
  fs::path dir_;
};

TEST_F(CompareTest, PairsAreJudgedWithTheToleranceAndFailuresComeFirst) {
  const RgbaImage base = gradient(20, 10);
  write_png(at("expected", "same.png"), base);
  write_png(at("actual", "same.png"), base);
  RgbaImage close = base;  // every pixel 3/255 off: within 5/255
  for (std::size_t i = 0; i < close.pixels.size(); i += 4) close.pixels[i + 2] += 3;
  write_png(at("expected", "close.png"), base);
  write_png(at("actual", "close.png"), close);
  RgbaImage off = base;  // one pixel in 200 is 40/255 off: 0.5% > 0.1%
  off.pixels[2] = 130;
  write_png(at("expected", "off.png"), base);
  write_png(at("actual", "off.png"), off);
  write_png(at("expected", "only_expected.png"), base);
  write_png(at("expected", "size.png"), base);
  write_png(at("actual", "size.png"), gradient(10, 10));
  std::ofstream(at("actual", "broken.png")) << "not a png";
  write_png(at("expected", "broken.png"), base);

  const auto results = compare_folders((dir_ / "expected").string(), (dir_ / "actual").string(), {});
  ASSERT_EQ(results.size(), 6u);
  std::map<std::string, const PairResult*> by_name;
  for (const PairResult& r : results) by_name[r.name] = &r;
  EXPECT_STREQ(by_name["same.png"]->verdict(), "pass");
  EXPECT_STREQ(by_name["close.png"]->verdict(), "pass");
  EXPECT_EQ(by_name["close.png"]->max_channel_diff, 3);
  EXPECT_STREQ(by_name["off.png"]->verdict(), "fail");
  EXPECT_EQ(by_name["off.png"]->max_channel_diff, 40);
  EXPECT_EQ(by_name["off.png"]->off_pixels, 1u);
  EXPECT_EQ(by_name["only_expected.png"]->problem, "missing in the actual folder");
  EXPECT_NE(by_name["size.png"]->problem.find("sizes differ: 20x10 expected, 10x10 actual"), std::string::npos);
  EXPECT_STREQ(by_name["broken.png"]->verdict(), "error");
  for (std::size_t i = 0; i < 4; ++i) EXPECT_FALSE(results[i].pass) << results[i].name;  // failures first
  // A wider tolerance lets 'off' pass.
  GoldenTolerance wide;
  wide.max_channel_diff = 40;
  EXPECT_TRUE(compare_pair("off.png", at("expected", "off.png"), at("actual", "off.png"), wide).pass);

  const std::string table = summary_table(results, {});
  EXPECT_NE(table.find("fail     40/255      0.500%  off.png"), std::string::npos) << table;
  EXPECT_NE(table.find("2 of 6 images match (tolerance 5/255 on at least 99.9% of the pixels)"), std::string::npos)
      << table;

  const std::string index = write_report((dir_ / "report").string(), results, {}, "test");
  const std::string html = read_file(index);
  for (const PairResult& r : results) {
    const std::string row = "data-name=\"" + r.name + "\" data-verdict=\"" + r.verdict() + "\"";
    EXPECT_NE(html.find("<tr class=\"pair-row\" " + row), std::string::npos) << r.name;
    EXPECT_NE(html.find("<section class=\"pair\" id=\"pair-"), std::string::npos);
  }
  EXPECT_EQ(html.find("http"), std::string::npos);  // nothing from the network
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "report" / ".index.html.partial"));
}

TEST_F(CompareTest, AFailedGoldenCheckNamesItsReport) {
  const RgbaImage base = gradient(8, 8);
  write_png(at("expected", "g.png"), base);
  write_png(at("actual", "g.png"), base);
  EXPECT_EQ(check_golden(at("expected", "g.png"), at("actual", "g.png"), (dir_ / "r1").string()), std::nullopt);
  EXPECT_FALSE(fs::exists(dir_ / "r1"));
  RgbaImage off = base;
  off.pixels[0] = 0;
  off.pixels[1] = 255;
  write_png(at("actual", "g.png"), off);
  const auto failure = check_golden(at("expected", "g.png"), at("actual", "g.png"), (dir_ / "r2").string());
  ASSERT_TRUE(failure);
  EXPECT_NE(failure->find("g.png: 1 of 64 pixels differ by more than 5/255 (worst 255/255)"), std::string::npos)
      << *failure;
  EXPECT_NE(failure->find("report: " + (dir_ / "r2" / "index.html").string()), std::string::npos) << *failure;
  EXPECT_TRUE(fs::exists(dir_ / "r2" / "index.html"));
}

}  // namespace
}  // namespace kf
