#pragma once
// What every program's command line shares: its name and usage (Program), one argument cursor, the image size
// (WxH) and its limit, whole numbers, and the --device choice. A wrong command line is a UsageError, which
// run_main (exit_status.h) turns into one line, the usage and exit status 2; nothing here exits by itself.
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "engine/render/device.h"
#include "engine/render/frame_renderer.h"

namespace kf {

// The largest width or height of an image any program makes (also capped by the device's limits).
inline constexpr int kMaxImageSide = 8192;

// One program: the name that begins each of its messages ("keyframer-render: ...") and its usage text.
struct Program {
  const char* name;
  const char* usage;
};

// A wrong command line: run_main prints "PROGRAM: what", then the usage, and returns kExitUsage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// --help or -h: run_main prints the usage on stdout and returns kExitOk.
class HelpAsked : public std::exception {
 public:
  const char* what() const noexcept override { return "--help"; }
};
[[noreturn]] inline void usage_error(const std::string& message) { throw UsageError(message); }

// "WxH" with each side a whole number from 1 to kMaxImageSide; nothing for anything else.
std::optional<ImageSize> parse_image_size(std::string_view text);
// A whole number from lo to hi, all of `text`; nothing for anything else.
std::optional<long long> parse_whole_number(std::string_view text, long long lo, long long hi);
// A finite decimal number ("0.5", "1e-6"), all of `text`, within [lo, hi] (or (lo, hi) where `open` asks);
// nothing for anything else.
struct NumberRange {
  double lo, hi;
  bool open = false;  // lo and hi themselves excluded
};
std::optional<double> parse_number(std::string_view text, NumberRange range);
// auto | lavapipe | a device index; nothing for anything else. The one parser of --device.
std::optional<DeviceChoice> parse_device_choice(std::string_view text);

// Walks a program's arguments one word at a time. --help and -h, wherever they stand as a word of their own,
// ask for the usage; an option's value is the word after it, and a missing one is a UsageError ("--out needs a
// value"); so is an option the program does not know (unknown_option).
class ArgCursor {
 public:
  ArgCursor(int argc, char** argv) : argc_(argc), argv_(argv) {}
  bool next();
  const std::string& arg() const { return arg_; }
  // Whether the word is an option (begins with '-'), which a program that does not know it refuses.
  bool is_option() const { return !arg_.empty() && arg_[0] == '-'; }
  [[noreturn]] void unknown_option() const { usage_error("unknown option " + arg_); }
  std::string value();
  // The option's value as a whole number from lo to hi; `expected` says what in the error line.
  long long whole_number(long long lo, long long hi, const std::string& expected);
  // The option's value as a number in `range` ("--tolerance 2: expected a number above 0 and below 1").
  double number(NumberRange range, const std::string& expected);
  ImageSize image_size();
  DeviceChoice device();
  // The next word when it is not an option (for an option that takes several values).
  std::optional<std::string> plain();
  // A word that no option took: an unknown option is refused, a plain word goes into the first empty slot, and one
  // past the last slot is refused as "more than `most`: WORD" (`most` as "one animation file", "two folders").
  void positional(std::initializer_list<std::string*> slots, const std::string& most) const;

 private:
  int argc_;
  char** argv_;
  int i_ = 0;
  std::string arg_;
};

}  // namespace kf
