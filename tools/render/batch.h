#pragma once
// Batch rendering of playback steps: the same step gives the same pixels whichever range a run covers.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "engine/anim/animation_file.h"
#include "engine/anim/timing.h"
#include "engine/render/frame_renderer.h"
#include "engine/scene/robot_scene.h"

namespace kf {

struct StepRange {
  std::int64_t first = 0;  // inclusive
  std::int64_t end = 0;    // exclusive
  std::int64_t size() const { return end - first; }
};

// Steps 0 .. last inclusive: `last` = C_{n-1}, the step that shows t = n - 1 ((n - 1) * S when no keyframe has
// its own steps).
std::int64_t total_steps(const Animation& anim, int steps_per_segment);

// The k-th of `count` equal parts of [0, total): the unit of work for a render farm.
StepRange farm_range(std::int64_t total, std::int64_t index, std::int64_t count);

class BatchRenderer {
 public:
  BatchRenderer(FrameRenderer& renderer, const Animation& anim, int steps_per_segment, View view);
  std::int64_t total_steps() const;
  // The frame of playback step k (no arcball, no HUD).
  RgbaImage render_step(std::int64_t step);

 private:
  FrameRenderer& renderer_;
  RobotScene scene_;
  AnimationSnapshot snap_;
  SegmentTiming timing_;
  View view_;
  std::vector<DrawItem> items_;
};

// Renders every step of `range`, encoding PNGs to DIR/frame_NNNNN.png on worker threads while the GPU renders
// the next frames. `on_frame` (may be empty) sees each frame in step order, on the calling thread.
struct BatchOutput {
  std::string dir;
  unsigned encoder_threads = 0;  // 0: the hardware concurrency
  std::function<void(std::int64_t step, const RgbaImage&)> on_frame;
  std::function<void(std::int64_t done, std::int64_t total)> on_progress;
};
void render_range(BatchRenderer& batch, StepRange range, const BatchOutput& out);

std::string frame_file_name(std::int64_t step);

}  // namespace kf
