#include "tools/render/batch.h"

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "engine/anim/scene_frame.h"
#include "engine/image/image.h"

namespace kf {

std::int64_t total_steps(const Animation& anim, int steps_per_segment) {
  return SegmentTiming(anim.keyframes.size(), anim.timing, steps_per_segment).last_step() + 1;
}

StepRange farm_range(std::int64_t total, std::int64_t index, std::int64_t count) {
  const std::int64_t chunk = (total + count - 1) / count;
  const std::int64_t first = std::min(total, index * chunk);
  return {first, std::min(total, first + chunk)};
}

std::string frame_file_name(std::int64_t step) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%05lld.png", static_cast<long long>(step));
  return buf;
}

namespace {

RangePlayback playback_of(const SegmentTiming& timing, const Animation& anim, std::optional<int> loops) {
  const PlaybackMode mode = loops && anim.playback_mode == PlaybackMode::once ? PlaybackMode::loop : anim.playback_mode;
  return RangePlayback(timing, effective_range(anim.range, timing.n()), loops ? mode : PlaybackMode::once);
}

StepRange frames_of(const RangePlayback& playback, std::optional<int> loops) {
  if (loops) return {0, playback.total() * *loops};
  return {playback.begin(), playback.end() + 1};
}

}  // namespace

StepRange render_frames(const Animation& anim, int steps_per_segment, std::optional<int> loops) {
  const SegmentTiming timing(anim.keyframes.size(), anim.timing, steps_per_segment);
  return frames_of(playback_of(timing, anim, loops), loops);
}

BatchRenderer::BatchRenderer(FrameRenderer& renderer, const Animation& anim, int steps_per_segment, View view,
                             BatchOptions options)
    : renderer_(renderer),
      scene_(options.scene ? options.scene->clone() : make_robot_scene()),
      timing_(anim.keyframes.size(), anim.timing, steps_per_segment),
      snap_(anim.keyframes, anim.interpolation, timing_, anim.rest),
      view_(view),
      options_(std::move(options)),
      playback_(playback_of(timing_, anim, options_.loops)),
      frames_(frames_of(playback_, options_.loops)),
      ghost_poser_(scene_) {
  if (!options_.trail_nodes.empty() && snap_.playable()) {
    trails_ = motion_trails(snap_, timing_, playback_.range(), options_.trail_nodes, scene_);
    append_trail_dots(trails_, dots_);
  }
}

std::int64_t BatchRenderer::total_steps() const { return timing_.last_step() + 1; }

std::int64_t BatchRenderer::timeline_step(std::int64_t frame) const {
  return options_.loops ? playback_.timeline_step(frame) : frame;
}

RgbaImage BatchRenderer::render_step(std::int64_t frame) {
  // t at step k as the editor's playback computes it (k / S exactly when no keyframe has its own timing).
  const std::int64_t step = timeline_step(frame);
  sampled_.resize(snap_.nodes());
  sampler_.sample_step(step, sampled_);
  frame_to_scene(sampled_, scene_.rbt_nodes);
  const SgRbtNode* eye = eye_node(scene_, view_);
  collect_scene_draws(scene_, draws_);
  FrameDesc desc;
  describe_draws(draws_, scene_, desc);
  desc.view = rigtform_to_matrix(inv(world_placement(scene_, *frame_index_of(scene_, eye)).rigid));
  if (options_.onion && snap_.playable()) {  // as the editor while playing: the segment's two keyframes
    const int j = timing_.segment_at(step);
    ghosts_.clear();
    mesh_ghosts_.clear();
    ghost_poser_.append(snap_.keyframe(j), kOnionPreviousTint, ghosts_, mesh_ghosts_, draws_.joint_matrices);
    ghost_poser_.append(snap_.keyframe(j + 1), kOnionNextTint, ghosts_, mesh_ghosts_, draws_.joint_matrices);
    desc.ghosts = &ghosts_;
    desc.mesh_ghosts = &mesh_ghosts_;
    desc.ghost_alpha = kGhostAlpha;
  }
  for (const MotionTrail& trail : trails_) desc.lines.push_back({&trail.points, kTrailColour});
  if (!dots_.empty()) desc.markers = &dots_;
  return renderer_.render(desc);
}

void render_range(BatchRenderer& batch, StepRange range, const BatchOutput& out) {
  unsigned threads = out.encoder_threads ? out.encoder_threads : std::max(1u, std::thread::hardware_concurrency());
  std::mutex m;
  std::condition_variable ready, room;
  std::deque<std::pair<std::int64_t, RgbaImage>> queue;
  bool finished = false;
  std::exception_ptr error;
  std::int64_t written = 0;
  const std::size_t max_queued = threads * 2;  // bounded: memory stays flat over long renders

  auto worker = [&] {
    for (;;) {
      std::pair<std::int64_t, RgbaImage> job;
      {
        std::unique_lock lock(m);
        ready.wait(lock, [&] { return !queue.empty() || finished; });
        if (queue.empty()) return;
        job = std::move(queue.front());
        queue.pop_front();
        room.notify_one();
      }
      try {
        const std::string png = encode_png(job.second, PngEncoding::fast);
        write_encoded_png(out.dir + "/" + frame_file_name(job.first), png);
        if (out.on_written) out.on_written(job.first, job.second, png);
      } catch (...) {
        std::lock_guard lock(m);
        if (!error) error = std::current_exception();
      }
      std::lock_guard lock(m);
      ++written;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned i = 0; i < threads; ++i) pool.emplace_back(worker);

  try {
    for (std::int64_t step = range.first; step < range.end; ++step) {
      RgbaImage image = batch.render_step(step);
      if (out.on_frame) out.on_frame(step, image);
      std::unique_lock lock(m);
      room.wait(lock, [&] { return queue.size() < max_queued || error; });
      if (error) break;
      queue.emplace_back(step, std::move(image));
      ready.notify_one();
      if (out.on_progress) out.on_progress(step - range.first + 1, range.size());
    }
  } catch (...) {
    std::lock_guard lock(m);
    if (!error) error = std::current_exception();
  }
  {
    std::lock_guard lock(m);
    finished = true;
  }
  ready.notify_all();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace kf
