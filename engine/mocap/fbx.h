#pragma once
// FBX in (docs/formats.md, "FBX"), through assimp: the file's node tree as joints (by name, depth-first, helper
// nodes of FBX pivots folded into their joint), each node's transform at rest from the file, and the first
// animation's rotation and translation keys evaluated at each frame of its frame grid (the smallest gap between
// its key times; keys that lie on that grid come back as they are).
#include <string>

#include "engine/mocap/motion_take.h"

namespace kf {

// Throws MotionFileError: "PATH: problem". `notes`, when given, gets one line each for what is not read (scale
// keys) and the file's unit.
MotionTake read_fbx(const std::string& path, std::vector<std::string>* notes = nullptr);

}  // namespace kf
