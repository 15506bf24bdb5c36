// keyframer-imgdiff EXPECTED.png ACTUAL.png [DIFF.png]: compares two images with the golden tolerance.
// Exit 0 within tolerance, 1 outside it, 2 on bad input.
#include <cstdio>
#include <exception>

#include "engine/image/compare.h"

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: keyframer-imgdiff EXPECTED.png ACTUAL.png [DIFF.png]\n");
    return 2;
  }
  try {
    const kf::RgbaImage expected = kf::read_png(argv[1]);
    const kf::RgbaImage actual = kf::read_png(argv[2]);
    const kf::GoldenTolerance tol;
    const kf::ImageDiff d = kf::compare_images(expected, actual, tol);
    if (!d.same_size) {
      std::printf("sizes differ: %dx%d vs %dx%d\n", expected.width, expected.height, actual.width, actual.height);
      return 1;
    }
    std::printf("max channel difference %d/255; %zu of %zu pixels (%.4f%%) differ by more than %d/255\n",
                d.max_channel_diff, d.mismatched_pixels, d.total_pixels,
                100.0 * static_cast<double>(d.mismatched_pixels) / static_cast<double>(d.total_pixels),
                tol.max_channel_diff);
    if (argc == 4) kf::write_png(argv[3], d.diff);
    return d.within(tol) ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "keyframer-imgdiff: %s\n", e.what());
    return 2;
  }
}
