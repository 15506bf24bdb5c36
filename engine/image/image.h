#pragma once
// 8-bit RGBA images and PNG files.
#include <cstdint>
#include <string>
#include <vector>

namespace kf {

struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4, top row first
  const std::uint8_t* at(int x, int y) const {
    return &pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4];
  }
};

// Throws std::runtime_error naming the file on failure.
void write_png(const std::string& path, const RgbaImage& image);
// The same in two halves: the PNG's bytes (deterministic for the same pixels, libpng and setting), and writing
// them atomically. Both settings are lossless: `small` compresses as libpng does by default (captures,
// screenshots), `fast` trades size for speed (batch renders: docs in BENCHMARKS.md, "The batch frame").
enum class PngEncoding { small, fast };
std::string encode_png(const RgbaImage& image, PngEncoding encoding = PngEncoding::small);
void write_encoded_png(const std::string& path, const std::string& encoded);
RgbaImage read_png(const std::string& path);

}  // namespace kf
