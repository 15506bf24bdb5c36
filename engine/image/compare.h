#pragma once
// Image comparison for goldens. The tolerance is data: at most `max_channel_diff` per channel on at least
// `min_matching_fraction` of the pixels (Filament's renderdiff habit).
#include "engine/image/image.h"

namespace kf {

struct GoldenTolerance {
  int max_channel_diff = 5;              // out of 255
  double min_matching_fraction = 0.999;  // 99.9% of the pixels
};

struct ImageDiff {
  bool same_size = false;
  int max_channel_diff = 0;
  std::size_t mismatched_pixels = 0;  // pixels with a channel off by more than the tolerance
  std::size_t total_pixels = 0;
  RgbaImage diff;  // mismatches in red over a dimmed copy of the expected image
  bool within(const GoldenTolerance& t) const {
    return same_size && static_cast<double>(total_pixels - mismatched_pixels) >=
                            t.min_matching_fraction * static_cast<double>(total_pixels);
  }
};

ImageDiff compare_images(const RgbaImage& expected, const RgbaImage& actual, const GoldenTolerance& tolerance);

}  // namespace kf
