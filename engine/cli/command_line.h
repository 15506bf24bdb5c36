#pragma once
// What the programs' command lines share: the image size (WxH) and its limit.
#include <optional>
#include <string_view>

#include "engine/render/frame_renderer.h"

namespace kf {

// The largest width or height of an image any program makes (also capped by the device's limits).
inline constexpr int kMaxImageSide = 8192;

// "WxH" with each side a whole number from 1 to kMaxImageSide; nothing for anything else.
std::optional<ImageSize> parse_image_size(std::string_view text);
// A whole number from lo to hi, all of `text`; nothing for anything else.
std::optional<long long> parse_whole_number(std::string_view text, long long lo, long long hi);

}  // namespace kf
