// keyframer-imgdiff EXPECTED.png ACTUAL.png [DIFF.png]: compares two images with the golden tolerance.
// Exit 0 within tolerance, 1 outside it, 2 for a wrong command line or an image that cannot be read.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "engine/image/compare.h"

namespace {

using namespace kf;

constexpr Program kProgram{"keyframer-imgdiff", "usage: keyframer-imgdiff EXPECTED.png ACTUAL.png [DIFF.png]"};

int run(int argc, char** argv) {
  std::vector<std::string> files;
  ArgCursor args(argc, argv);
  while (args.next()) {
    if (args.is_option()) args.unknown_option();
    files.push_back(args.arg());
  }
  if (files.size() < 2 || files.size() > 3) usage_error("needs EXPECTED.png and ACTUAL.png (and optionally DIFF.png)");
  RgbaImage expected, actual;
  try {
    expected = read_png(files[0]);
    actual = read_png(files[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "keyframer-imgdiff: %s\n", e.what());
    return kExitUsage;
  }
  const GoldenTolerance tol;
  const ImageDiff d = compare_images(expected, actual, tol);
  if (!d.same_size) {
    std::printf("sizes differ: %dx%d vs %dx%d\n", expected.width, expected.height, actual.width, actual.height);
    return kExitScript;
  }
  std::printf("max channel difference %d/255; %zu of %zu pixels (%.4f%%) differ by more than %d/255\n",
              d.max_channel_diff, d.mismatched_pixels, d.total_pixels,
              100.0 * static_cast<double>(d.mismatched_pixels) / static_cast<double>(d.total_pixels),
              tol.max_channel_diff);
  if (files.size() == 3) write_png(files[2], d.diff);
  return d.within(tol) ? kExitOk : kExitScript;
}

}  // namespace

int main(int argc, char** argv) {
  return kf::run_main(kProgram, [&] { return run(argc, argv); });
}
