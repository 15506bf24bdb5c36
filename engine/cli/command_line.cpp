#include "engine/cli/command_line.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <new>

#include "engine/cli/exit_status.h"
#include "engine/io/file_io.h"
#include "engine/render/device.h"
#include "engine/scene/gltf_scene.h"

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

std::optional<double> parse_number(std::string_view text, NumberRange range) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  const bool inside = range.open ? v > range.lo && v < range.hi : v >= range.lo && v <= range.hi;
  if (!inside) return std::nullopt;
  return v;
}

std::optional<long long> parse_whole_number(std::string_view text, long long lo, long long hi) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi) return std::nullopt;
  return v;
}

std::optional<DeviceChoice> parse_device_choice(std::string_view text) {
  if (text == "auto") return DeviceChoice{};
  if (text == "lavapipe") return DeviceChoice{DeviceChoice::Kind::cpu, 0};
  const auto n = parse_whole_number(text, 0, 1 << 20);
  if (!n) return std::nullopt;
  return DeviceChoice{DeviceChoice::Kind::index, static_cast<std::uint32_t>(*n)};
}

bool ArgCursor::next() {
  if (++i_ >= argc_) return false;
  arg_ = argv_[i_];
  if (arg_ == "--help" || arg_ == "-h") throw HelpAsked();
  return true;
}

std::string ArgCursor::value() {
  if (i_ + 1 >= argc_) usage_error(arg_ + " needs a value");
  return argv_[++i_];
}

double ArgCursor::number(NumberRange range, const std::string& expected) {
  const std::string v = value();
  const auto d = parse_number(v, range);
  if (!d) usage_error(arg_ + " " + v + ": expected " + expected);
  return *d;
}

long long ArgCursor::whole_number(long long lo, long long hi, const std::string& expected) {
  const std::string v = value();
  const auto n = parse_whole_number(v, lo, hi);
  if (!n) usage_error(arg_ + " " + v + ": expected " + expected);
  return *n;
}

ImageSize ArgCursor::image_size() {
  const std::string v = value();
  const auto size = parse_image_size(v);
  if (!size) usage_error(arg_ + " " + v + ": expected WxH with each side from 1 to " + std::to_string(kMaxImageSide));
  return *size;
}

DeviceChoice ArgCursor::device() {
  const std::string v = value();
  const auto choice = parse_device_choice(v);
  if (!choice) usage_error(arg_ + " " + v + ": expected auto, lavapipe or a device index");
  return *choice;
}

std::optional<std::string> ArgCursor::plain() {
  if (i_ + 1 >= argc_ || argv_[i_ + 1][0] == '-') return std::nullopt;
  return std::string(argv_[++i_]);
}

void ArgCursor::positional(std::initializer_list<std::string*> slots, const std::string& most) const {
  if (is_option()) unknown_option();
  for (std::string* slot : slots) {
    if (slot->empty()) {
      *slot = arg_;
      return;
    }
  }
  usage_error("more than " + most + ": " + arg_);
}

namespace {
const char* g_program = "keyframer";
}

const char* running_program() { return g_program; }

Ending ending_for(const std::exception& e) {
  if (const auto* device = dynamic_cast<const DeviceError*>(&e)) {
    if (device->device_lost()) {
      return {kExitNoVulkan, std::string("the Vulkan device was lost (") + e.what() + ")"};
    }
    return {kExitNoVulkan, std::string("Vulkan error: ") + e.what()};
  }
  if (dynamic_cast<const NoVulkanDevice*>(&e)) return {kExitNoVulkan, e.what()};
  if (dynamic_cast<const std::bad_alloc*>(&e)) return {kExitFailure, "out of memory"};
  if (dynamic_cast<const SceneFileError*>(&e)) return {kExitScript, e.what()};  // an input file it cannot use
  return {kExitFailure, e.what()};
}

int run_main(const Program& program, const std::function<int()>& body) {
  g_program = program.name;
  ignore_write_signals();  // a write limit or a closed pipe fails the write (one line), never the process
  try {
    return body();
  } catch (const HelpAsked&) {
    std::printf("%s\n", program.usage);
    return kExitOk;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s\n%s\n", program.name, e.what(), program.usage);
    return kExitUsage;
  } catch (const std::exception& e) {
    const Ending end = ending_for(e);
    std::fprintf(stderr, "%s: %s\n", program.name, end.line.c_str());
    return end.status;
  }
}

int report_validation(std::uint64_t errors, int status) {
  if (errors == 0) return status;
  std::fprintf(stderr, "%s: %llu Vulkan validation errors\n", running_program(),
               static_cast<unsigned long long>(errors));
  return status == kExitOk ? kExitValidation : status;
}

}  // namespace kf
