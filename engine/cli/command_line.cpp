#include "engine/cli/command_line.h"

#include <charconv>
#include <cstdio>
#include <exception>
#include <new>

#include "engine/cli/exit_status.h"
#include "engine/io/file_io.h"
#include "engine/render/vk_check.h"

namespace kf {

std::optional<ImageSize> parse_image_size(std::string_view text) {
  const auto x = text.find('x');
  if (x == std::string_view::npos) return std::nullopt;
  auto side = [](std::string_view s) -> std::optional<int> {
    int v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || v < 1 || v > kMaxImageSide) return std::nullopt;
    return v;
  };
  const auto w = side(text.substr(0, x)), h = side(text.substr(x + 1));
  if (!w || !h) return std::nullopt;
  return ImageSize{*w, *h};
}

std::optional<long long> parse_whole_number(std::string_view text, long long lo, long long hi) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi) return std::nullopt;
  return v;
}

int run_main(const char* program, const std::function<int()>& body) {
  ignore_file_size_signal();  // a write limit fails the write (one line), never the process
  try {
    return body();
  } catch (const NoVulkanDevice& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return kExitNoVulkan;
  } catch (const VulkanError& e) {
    std::fprintf(stderr, "%s: Vulkan error: %s\n", program, e.what());
    return kExitNoVulkan;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: out of memory\n", program);
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return kExitFailure;
  }
}

}  // namespace kf
