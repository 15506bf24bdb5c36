#pragma once
// Motion capture to an animation of a scene's nodes (docs/manual.md, "Motion capture"): a take retargeted onto
// the scene (engine/mocap/retarget.h), each driven node's per-step keys reduced within the tolerance
// (engine/mocap/key_reduction.h) unless asked not to, and the kept keys as an animation whose keyframes leave out
// the nodes without a key there (a keyframe wherever some node keeps one).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "engine/anim/animation_file.h"
#include "engine/mocap/key_reduction.h"
#include "engine/mocap/retarget.h"

namespace kf {

struct MocapImportOptions {
  RetargetOptions retarget;
  std::optional<KeyTolerance> tolerance;  // nothing: 0.5 degrees and 0.001 of the scene's bounding-sphere radius
  bool reduce = true;                     // false: every driven node keyed at every step
};

struct MocapImport {
  Animation animation;  // `rest` is the scene's pose
  std::size_t frames = 0, steps = 0;
  std::size_t keys_before = 0, keys_after = 0;  // driven nodes x steps; the keys kept
  KeyTolerance tolerance;                       // what was used
  KeyError error;                               // the largest difference left
  double height_ratio = 1.0;
  std::vector<std::string> notes;
};

// The default tolerance on `scene`: 0.5 degrees, and 0.001 r (r the bounding-sphere radius of the box around the
// scene at rest, as the sky camera is placed).
KeyTolerance default_key_tolerance(const Scene& scene);

// Throws MotionFileError naming `take_path`.
MocapImport import_motion(const MotionTake& take, const Scene& scene, const MocapImportOptions& options,
                          const std::string& take_path);

}  // namespace kf
