#include "tools/render/contact_sheet.h"

#include <algorithm>
#include <string>

namespace kf {

namespace {

// 3 x 5 pixel digits, one row per entry, bits from the left.
constexpr std::uint8_t kDigits[10][5] = {
    {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7}, {5, 5, 7, 1, 1},
    {7, 4, 7, 1, 7}, {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1}, {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7},
};
constexpr int kScale = 3;
constexpr int kLabelHeight = 5 * kScale + 8;

void put(RgbaImage& img, int x, int y, std::uint8_t v) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  auto* p =
      &img.pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) *
                  4];
  p[0] = p[1] = p[2] = v;
  p[3] = 255;
}

void draw_number(RgbaImage& img, std::int64_t n, int cx, int y) {
  const std::string s = std::to_string(n);
  const int w = static_cast<int>(s.size()) * 4 * kScale - kScale;
  int x = cx - w / 2;
  for (char c : s) {
    const auto& glyph = kDigits[c - '0'];
    for (int row = 0; row < 5; ++row) {
      for (int col = 0; col < 3; ++col) {
        if (!(glyph[row] & (4 >> col))) continue;
        for (int dy = 0; dy < kScale; ++dy) {
          for (int dx = 0; dx < kScale; ++dx) put(img, x + col * kScale + dx, y + row * kScale + dy, 20);
        }
      }
    }
    x += 4 * kScale;
  }
}

// Nearest-neighbour scale of `src` into a w x h block at (ox, oy).
void blit_scaled(RgbaImage& dst, const RgbaImage& src, int ox, int oy, int w, int h) {
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* s = src.at(x * src.width / w, y * src.height / h);
      auto* d = &dst.pixels[(static_cast<std::size_t>(oy + y) * static_cast<std::size_t>(dst.width) +
                             static_cast<std::size_t>(ox + x)) *
                            4];
      std::copy(s, s + 4, d);
    }
  }
}

}  // namespace

std::vector<std::int64_t> sheet_steps(std::int64_t first, std::int64_t end, int count) {
  std::vector<std::int64_t> steps;
  const std::int64_t n = end - first;
  if (n <= 0 || count <= 0) return steps;
  if (count == 1 || n == 1) return {first};
  for (int i = 0; i < count; ++i) {
    const std::int64_t s = first + (n - 1) * i / (count - 1);
    if (steps.empty() || steps.back() != s) steps.push_back(s);
  }
  return steps;
}

RgbaImage make_contact_sheet(const std::vector<SheetTile>& tiles, int columns, int tile_width) {
  RgbaImage sheet;
  if (tiles.empty()) return sheet;
  const RgbaImage& first = tiles.front().image;
  const int tile_height = tile_width * first.height / first.width;
  const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
  const int gap = 6;
  sheet.width = columns * (tile_width + gap) + gap;
  sheet.height = rows * (tile_height + kLabelHeight + gap) + gap;
  sheet.pixels.assign(static_cast<std::size_t>(sheet.width) * static_cast<std::size_t>(sheet.height) * 4, 245);
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const int c = static_cast<int>(i) % columns, r = static_cast<int>(i) / columns;
    const int x = gap + c * (tile_width + gap), y = gap + r * (tile_height + kLabelHeight + gap);
    blit_scaled(sheet, tiles[i].image, x, y, tile_width, tile_height);
    draw_number(sheet, tiles[i].step, x + tile_width / 2, y + tile_height + 4);
  }
  return sheet;
}

}  // namespace kf
