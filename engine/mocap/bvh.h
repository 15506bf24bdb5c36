#pragma once
// BVH in (docs/formats.md, "BVH"): HIERARCHY (ROOT, JOINT and End Site with OFFSET and CHANNELS: any subset and
// order of Xposition Yposition Zposition Xrotation Yrotation Zrotation) and MOTION (Frames, Frame Time, one line
// of numbers a frame), read strictly line by line so that every error names its line. A joint's local transform
// in a frame: translation its OFFSET plus its position channels, rotation the product of its rotation channels'
// turns (degrees) in the order listed (for Zrotation Xrotation Yrotation, R = Rz Rx Ry).
#include <string>
#include <string_view>

#include "engine/mocap/motion_take.h"

namespace kf {

// `path` names the file in messages. Throws MotionFileError: "PATH:LINE: problem".
MotionTake parse_bvh(std::string_view text, const std::string& path);

}  // namespace kf
