#include "engine/mocap/mocap_import.h"

#include <algorithm>
#include <cmath>

#include "engine/anim/scene_frame.h"
#include "engine/scene/gltf_scene.h"

namespace kf {

KeyTolerance default_key_tolerance(const Scene& scene) {
  glm::dvec3 lo, hi;
  scene_bounds(scene, lo, hi);
  double r = glm::length(hi - lo) / 2.0;
  if (!(r > 1e-9)) r = 1.0;
  return {glm::radians(0.5), 0.001 * r};
}

MocapImport import_motion(const MotionTake& take, const Scene& scene, const MocapImportOptions& options,
                          const std::string& take_path) {
  MocapImport out;
  Retargeted r = retarget(take, scene, options.retarget, take_path);
  out.notes = std::move(r.notes);
  out.frames = take.frames;
  out.steps = r.steps;
  out.height_ratio = r.height_ratio;
  out.tolerance = options.tolerance ? *options.tolerance : default_key_tolerance(scene);
  const std::size_t driven = r.nodes.size();
  out.keys_before = driven * r.steps;

  // Each driven node's channel, reduced.
  std::vector<std::vector<std::size_t>> kept(driven);
  std::vector<std::vector<RigTForm>> channels(driven);
  for (std::size_t i = 0; i < driven; ++i) {
    std::vector<RigTForm>& keys = channels[i];
    keys.reserve(r.steps);
    for (std::size_t k = 0; k < r.steps; ++k) keys.push_back(r.local(k, i));
    if (options.reduce) {
      kept[i] = reduce_keys(keys, out.tolerance);
      const KeyError e = reduction_error(keys, kept[i]);
      out.error.radians = std::max(out.error.radians, e.radians);
      out.error.length = std::max(out.error.length, e.length);
    } else {
      kept[i].resize(r.steps);
      for (std::size_t k = 0; k < r.steps; ++k) kept[i][k] = k;
    }
    out.keys_after += kept[i].size();
  }

  // A keyframe at every step some channel keeps; each node keyed there only where its channel keeps the step.
  std::vector<std::int64_t> steps;
  for (const auto& k : kept)
    for (const std::size_t s : k) steps.push_back(static_cast<std::int64_t>(s));
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  const Frame rest = frame_from_scene(scene.rbt_nodes);
  std::vector<Frame> keys(steps.size(), Frame(rest.size(), kNoKey));
  for (std::size_t i = 0; i < driven; ++i) {
    std::size_t at = 0;
    for (const std::size_t s : kept[i]) {
      while (steps[at] != static_cast<std::int64_t>(s)) ++at;
      keys[at][r.nodes[i]] = channels[i][s];
    }
  }
  out.animation = animation_at_steps(std::move(keys), steps, take_path);
  out.animation.rest = rest;
  return out;
}

}  // namespace kf
