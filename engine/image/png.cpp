#include <png.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "engine/image/image.h"
#include "engine/io/file_io.h"

namespace kf {

std::string encode_png(const RgbaImage& image, PngEncoding encoding) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  // Fast: libpng's quick setting (no filters, a low zlib level): twice as fast, files about 1.6x larger.
  if (encoding == PngEncoding::fast) png.flags = PNG_IMAGE_FLAG_FAST;
  // Encoded once into a buffer of the largest size it can take (asking for the exact size first encodes twice).
  png_alloc_size_t bytes = PNG_IMAGE_PNG_SIZE_MAX(png);
  std::string encoded(bytes, '\0');
  if (!png_image_write_to_memory(&png, encoded.data(), &bytes, 0, image.pixels.data(), 0, nullptr)) {
    throw std::runtime_error(std::string("cannot encode PNG: ") + png.message);
  }
  encoded.resize(bytes);
  return encoded;
}

void write_encoded_png(const std::string& path, const std::string& encoded) {
  try {
    write_file_atomically(path, encoded);
  } catch (const FileError& e) {
    // "PATH: what" from the atomic write, said as a PNG that could not be written.
    const std::string what = e.what();
    throw FileError(path + ": cannot write PNG: " + what.substr(std::min(what.size(), path.size() + 2)));
  }
}

void write_png(const std::string& path, const RgbaImage& image) {
  // Encoded in memory, then written atomically: a full disk or a write limit leaves the old file as it was.
  std::string encoded;
  try {
    encoded = encode_png(image);
  } catch (const std::runtime_error& e) {
    throw FileError(path + ": " + e.what());
  }
  write_encoded_png(path, encoded);
}

RgbaImage read_png(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    throw std::runtime_error(path + ": cannot read PNG: " + png.message);
  }
  png.format = PNG_FORMAT_RGBA;
  RgbaImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.pixels.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr)) {
    png_image_free(&png);
    throw std::runtime_error(path + ": cannot decode PNG: " + png.message);
  }
  return image;
}

}  // namespace kf
