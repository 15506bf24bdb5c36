// Textures decoded from memory (engine/image/decode.h): a progressive JPEG and its guards.
#include "engine/image/decode.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <vector>

namespace kf {
namespace {

std::vector<unsigned char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// tests/data/orange8_progressive.jpg: 8 x 8 of sRGB #c04020 as a progressive JPEG of 10 scans (ImageMagick's
// `convert -size 8x8 xc:'#c04020' -quality 100 -interlace JPEG`). Its last scan (from its last SOS marker to the
// EOI) repeated: libjpeg reads a repeated scan with a warning and goes on, so a small file could hold scans without
// end. Up to kJpegMaxScans it decodes to the same pixels; one more is refused in one line.
TEST(Decode, AProgressiveJpegIsReadThroughAtMostItsScanLimit) {
  const std::vector<unsigned char> file = read_bytes(KEYFRAMER_TEST_DATA "/data/orange8_progressive.jpg");
  ASSERT_GT(file.size(), 100u);
  std::vector<std::size_t> scans;
  for (std::size_t i = 0; i + 1 < file.size(); ++i)
    if (file[i] == 0xFF && file[i + 1] == 0xDA) scans.push_back(i);
  ASSERT_EQ(scans.size(), 10u);
  ASSERT_EQ(file[file.size() - 2], 0xFF);
  ASSERT_EQ(file[file.size() - 1], 0xD9);
  const std::vector<unsigned char> last(file.begin() + static_cast<std::ptrdiff_t>(scans.back()), file.end() - 2);
  auto with_scans = [&](int total) {
    std::vector<unsigned char> out(file.begin(), file.end() - 2);
    for (int i = 10; i < total; ++i) out.insert(out.end(), last.begin(), last.end());
    out.push_back(0xFF);
    out.push_back(0xD9);
    return out;
  };
  for (const int total : {10, kJpegMaxScans}) {
    const std::vector<unsigned char> bytes = with_scans(total);
    RgbaImage image;
    std::string error;
    ASSERT_TRUE(decode_png_or_jpeg(bytes.data(), bytes.size(), image, error)) << total << " scans: " << error;
    ASSERT_EQ(image.width, 8);
    ASSERT_EQ(image.height, 8);
    EXPECT_NEAR(image.at(3, 4)[0], 0xc0, 2) << total;
    EXPECT_NEAR(image.at(3, 4)[1], 0x40, 2) << total;
    EXPECT_NEAR(image.at(3, 4)[2], 0x20, 2) << total;
  }
  const std::vector<unsigned char> bytes = with_scans(kJpegMaxScans + 1);
  RgbaImage image;
  std::string error;
  EXPECT_FALSE(decode_png_or_jpeg(bytes.data(), bytes.size(), image, error));
  EXPECT_EQ(error, "JPEG: more than 500 scans");
}

}  // namespace
}  // namespace kf
