#pragma once
// PNG (libpng) and JPEG (libjpeg-turbo) decoded from memory into 8-bit RGBA, for a glTF file's textures. Both are
// libraries that decades of malformed files have hardened; tinygltf's bundled stb_image is not used (fuzz_scene
// found a heap overflow in Debian's stb decoding a broken PNG).
#include <cstddef>
#include <string>

#include "engine/image/image.h"

namespace kf {

// A JPEG is read through at most this many scans (a progressive file has about 10; the rest would only keep the
// decoder busy), and its decoder's working memory is kept to kJpegBytesPerPixel a pixel of the image plus 64 MiB.
inline constexpr int kJpegMaxScans = 500;
inline constexpr std::size_t kJpegBytesPerPixel = 16;

// The image, or false with `error` set to one line ("not a PNG or JPEG image", "PNG: ...", "JPEG: ...").
// Images over `max_pixels` are refused before any pixel is decoded.
bool decode_png_or_jpeg(const unsigned char* bytes, std::size_t size, RgbaImage& out, std::string& error,
                        std::size_t max_pixels = std::size_t{1} << 26);

}  // namespace kf
