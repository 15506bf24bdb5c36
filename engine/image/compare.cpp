#include "engine/image/compare.h"

#include <algorithm>
#include <cstdlib>

namespace kf {

ImageDiff compare_images(const RgbaImage& expected, const RgbaImage& actual, const GoldenTolerance& tolerance) {
  ImageDiff d;
  d.same_size = expected.width == actual.width && expected.height == actual.height;
  if (!d.same_size) return d;
  d.total_pixels = static_cast<std::size_t>(expected.width) * static_cast<std::size_t>(expected.height);
  d.diff = expected;
  for (std::size_t i = 0; i < d.total_pixels; ++i) {
    int worst = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      worst = std::max(worst, std::abs(int{expected.pixels[i * 4 + c]} - int{actual.pixels[i * 4 + c]}));
    }
    d.max_channel_diff = std::max(d.max_channel_diff, worst);
    std::uint8_t* px = &d.diff.pixels[i * 4];
    if (worst > tolerance.max_channel_diff) {
      ++d.mismatched_pixels;
      px[0] = 255;
      px[1] = 0;
      px[2] = 0;
    } else {
      for (std::size_t c = 0; c < 3; ++c) px[c] = static_cast<std::uint8_t>(px[c] / 4);
    }
    px[3] = 255;
  }
  return d;
}

}  // namespace kf
