#pragma once
// A contact sheet: evenly spaced frames in a grid, each with its step number under it.
#include <cstdint>
#include <vector>

#include "engine/image/image.h"

namespace kf {

struct SheetTile {
  std::int64_t step;
  RgbaImage image;
};

// `count` evenly spaced steps from [first, end), always including the first and the last.
std::vector<std::int64_t> sheet_steps(std::int64_t first, std::int64_t end, int count);

RgbaImage make_contact_sheet(const std::vector<SheetTile>& tiles, int columns, int tile_width);

}  // namespace kf
