#pragma once
// What the programs' command lines share: the image size (WxH) and its limit.
#include <optional>
#include <string>
#include <string_view>

#include "engine/render/frame_renderer.h"

namespace kf {

// The largest width or height of an image any program makes (also capped by the device's limits).
inline constexpr int kMaxImageSide = 8192;

// "WxH" with each side a whole number from 1 to kMaxImageSide; nothing for anything else.
std::optional<ImageSize> parse_image_size(std::string_view text);
// A whole number from lo to hi, all of `text`; nothing for anything else.
std::optional<long long> parse_whole_number(std::string_view text, long long lo, long long hi);

// Walks a program's arguments one word at a time; an option's value is the word after it, and a missing one is
// the program's usage error ("--out needs a value"), which does not return.
class ArgCursor {
 public:
  using Usage = void (*)(const std::string& message);
  ArgCursor(int argc, char** argv, Usage usage) : argc_(argc), argv_(argv), usage_(usage) {}
  bool next() {
    if (++i_ >= argc_) return false;
    arg_ = argv_[i_];
    return true;
  }
  const std::string& arg() const { return arg_; }
  std::string value() {
    if (i_ + 1 >= argc_) {
      usage_(arg_ + " needs a value");  // exits
      return {};
    }
    return argv_[++i_];
  }
  // The next word when it is not an option (for an option that takes several values).
  std::optional<std::string> plain() {
    if (i_ + 1 >= argc_ || argv_[i_ + 1][0] == '-') return std::nullopt;
    return std::string(argv_[++i_]);
  }

 private:
  int argc_;
  char** argv_;
  Usage usage_;
  int i_ = 0;
  std::string arg_;
};

}  // namespace kf
