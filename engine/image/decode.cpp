#include "engine/image/decode.h"

#include <jpeglib.h>
#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace kf {

namespace {

bool decode_png(const unsigned char* bytes, std::size_t size, RgbaImage& out, std::string& error,
                std::size_t max_pixels) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes, size)) {
    error = std::string("PNG: ") + png.message;
    return false;
  }
  if (png.width == 0 || png.height == 0 || std::size_t{png.width} * png.height > max_pixels) {
    png_image_free(&png);
    error = "PNG: " + std::to_string(png.width) + " x " + std::to_string(png.height) + " pixels is too large";
    return false;
  }
  png.format = PNG_FORMAT_RGBA;
  out.width = static_cast<int>(png.width);
  out.height = static_cast<int>(png.height);
  out.pixels.assign(PNG_IMAGE_SIZE(png), 0);
  if (!png_image_finish_read(&png, nullptr, out.pixels.data(), 0, nullptr)) {
    error = std::string("PNG: ") + png.message;
    png_image_free(&png);
    return false;
  }
  return true;
}

// libjpeg reports a fatal error by calling error_exit, which must not return: it jumps back to decode_jpeg.
struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf back;
  char message[JMSG_LENGTH_MAX];
};

[[noreturn]] void jpeg_fail(j_common_ptr info) {
  auto* e = reinterpret_cast<JpegError*>(info->err);
  (*info->err->format_message)(info, e->message);
  std::longjmp(e->back, 1);
}

void jpeg_quiet(j_common_ptr, int) {}  // warnings (a corrupt but decodable file) are not printed

// libjpeg decodes every scan a file holds, and a progressive file may repeat scans without end (each one a warning,
// not an error): a few kilobytes could keep the decoder busy for minutes. The progress monitor, called as each
// scan is read, ends the decode past kJpegMaxScans (libjpeg-turbo's own tools suggest this guard, `djpeg
// -maxscans`).
void jpeg_count_scans(j_common_ptr info) {
  auto* d = reinterpret_cast<j_decompress_ptr>(info);
  if (d->input_scan_number > kJpegMaxScans) {
    auto* e = reinterpret_cast<JpegError*>(info->err);
    std::snprintf(e->message, sizeof e->message, "more than %d scans", kJpegMaxScans);
    std::longjmp(e->back, 1);
  }
}

bool decode_jpeg(const unsigned char* bytes, std::size_t size, RgbaImage& out, std::string& error,
                 std::size_t max_pixels) {
  jpeg_decompress_struct info;
  JpegError err;
  info.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = jpeg_fail;
  err.mgr.emit_message = jpeg_quiet;
  err.message[0] = '\0';
  // Only C objects are made between here and the jump back: nothing is left undestroyed.
  if (setjmp(err.back)) {
    jpeg_destroy_decompress(&info);
    error = std::string("JPEG: ") + err.message;
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_progress_mgr progress{};
  progress.progress_monitor = jpeg_count_scans;
  info.progress = &progress;
  jpeg_mem_src(&info, bytes, static_cast<unsigned long>(size));
  jpeg_read_header(&info, TRUE);
  if (info.image_width == 0 || info.image_height == 0 ||
      std::size_t{info.image_width} * info.image_height > max_pixels) {
    std::snprintf(err.message, sizeof err.message, "%u x %u pixels is too large", info.image_width, info.image_height);
    std::longjmp(err.back, 1);
  }
  // The decoder's own memory (a progressive file's coefficients, 2 bytes each a pixel and component) kept to what an
  // image of this size needs: past it libjpeg fails ("Backing store not supported") rather than allocating.
  info.mem->max_memory_to_use = static_cast<long>(std::min<std::size_t>(
      kJpegBytesPerPixel * info.image_width * info.image_height + (64u << 20), std::size_t{1} << 40));
  info.out_color_space = JCS_EXT_RGBA;  // libjpeg-turbo: grey, YCbCr and RGB all come out as RGBA
  jpeg_start_decompress(&info);
  const std::size_t row = std::size_t{info.output_width} * 4;
  out.pixels.assign(row * info.output_height, 0);
  while (info.output_scanline < info.output_height) {
    JSAMPROW line = out.pixels.data() + row * info.output_scanline;
    jpeg_read_scanlines(&info, &line, 1);
  }
  out.width = static_cast<int>(info.output_width);
  out.height = static_cast<int>(info.output_height);
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return true;
}

}  // namespace

bool decode_png_or_jpeg(const unsigned char* bytes, std::size_t size, RgbaImage& out, std::string& error,
                        std::size_t max_pixels) {
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size >= 8 && std::memcmp(bytes, kPng, 8) == 0) return decode_png(bytes, size, out, error, max_pixels);
  if (size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF)
    return decode_jpeg(bytes, size, out, error, max_pixels);
  error = "not a PNG or JPEG image";
  return false;
}

}  // namespace kf
