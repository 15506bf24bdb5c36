#pragma once
// Batch rendering of playback steps: the same step gives the same pixels whichever range a run covers.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "engine/anim/animation_file.h"
#include "engine/anim/motion.h"
#include "engine/render/frame_renderer.h"
#include "engine/runtime/sampler.h"
#include "engine/runtime/segment_timing.h"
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

// What a render shows beyond the scene, as the editor shows it (docs/manual.md, "Seeing motion").
struct BatchOptions {
  bool onion = false;                    // --onion: ghosts of the two keyframes bounding the segment shown
  std::vector<std::size_t> trail_nodes;  // --trail NODE: frame indices whose trails are drawn over the range
  std::optional<int> loops;              // --loop N: the range N times in the file's mode (once taken as loop)
  const Scene* scene = nullptr;          // --scene: a scene of your own (copied); null: the robots
};

// The frame numbers a render covers. Without loops: the timeline steps of the file's range (0 .. C_{n-1} when it
// has none), each frame numbered by its step. With N loops: playback steps 0 .. N * T - 1 of the range.
StepRange render_frames(const Animation& anim, int steps_per_segment, std::optional<int> loops);

class BatchRenderer {
 public:
  BatchRenderer(FrameRenderer& renderer, const Animation& anim, int steps_per_segment, View view,
                BatchOptions options = {});
  BatchRenderer(const BatchRenderer&) = delete;
  BatchRenderer& operator=(const BatchRenderer&) = delete;
  std::int64_t total_steps() const;
  StepRange frames() const { return frames_; }
  // The timeline step that frame `frame` shows.
  std::int64_t timeline_step(std::int64_t frame) const;
  // Frame `frame` (no arcball, no HUD): the pose at its timeline step.
  RgbaImage render_step(std::int64_t frame);

 private:
  FrameRenderer& renderer_;
  Scene scene_;
  SegmentTiming timing_;
  AnimationSnapshot snap_;           // made with timing_ (its gaps filled in)
  Sampler sampler_{snap_, timing_};  // reads the two above: a BatchRenderer is never copied or moved
  Frame sampled_;                    // the pose every frame is sampled into
  View view_;
  BatchOptions options_;
  RangePlayback playback_;
  StepRange frames_;
  SceneDraws draws_;
  GhostPoser ghost_poser_;
  std::vector<DrawItem> ghosts_;
  std::vector<MeshDraw> mesh_ghosts_;
  std::vector<MotionTrail> trails_;
  std::vector<DrawItem> dots_;
};

// Renders every step of `range`, encoding PNGs to DIR/frame_NNNNN.png on worker threads while the GPU renders
// the next frames. `on_frame` (may be empty) sees each frame in step order, on the calling thread.
struct BatchOutput {
  std::string dir;
  unsigned encoder_threads = 0;  // 0: the hardware concurrency
  std::function<void(std::int64_t step, const RgbaImage&)> on_frame;
  std::function<void(std::int64_t done, std::int64_t total)> on_progress;
  // Each frame with its PNG's bytes once written, on the worker thread that encoded it (for a manifest).
  std::function<void(std::int64_t step, const RgbaImage&, const std::string& png)> on_written;
};
void render_range(BatchRenderer& batch, StepRange range, const BatchOutput& out);

std::string frame_file_name(std::int64_t step);

}  // namespace kf
