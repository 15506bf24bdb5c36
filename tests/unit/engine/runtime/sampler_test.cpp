// The one Sampler and LocalToWorld (engine/runtime/sampler.h): the snapshot's poses bit for bit whatever was sampled
// before (playback order, backwards, jumps, one-off samplers, lists with gaps), with AVX2 and without, and the world
// matrices of the tree.
#include <gtest/gtest.h>

#include <cstring>
#include <iostream>
#include <random>

#include "engine/anim/scene_frame.h"
#include "engine/runtime/sampler.h"
#include "engine/scene/gltf_scene.h"
#include "engine/scene/robot_scene.h"
#include "test_characters.h"

namespace kf::test {
namespace {

std::vector<Frame> turned_frames(const Scene& scene, int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 0.6);
  const Frame rest = frame_from_scene(scene.rbt_nodes);
  std::vector<Frame> frames;
  for (int k = 0; k < count; ++k) {
    Frame f = rest;
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (i % 5 == 3 && k % 2) continue;  // some nodes hold still in some segments (no turn: slerp's early out)
      f[i].r = glm::normalize(f[i].r * glm::normalize(Quat(1.0, n(rng), n(rng), n(rng))));
      f[i].t += Vec3(n(rng), n(rng), n(rng)) * 0.1;
    }
    frames.push_back(f);
  }
  return frames;
}

// The reference: the snapshot's own sampling (AnimationSnapshot::sample and sample_channels), not the Sampler's.
void expect_as_playback(const Scene& scene, Interpolation mode, Vectors vectors = Vectors::best, bool gaps = false) {
  std::vector<Frame> frames = turned_frames(scene, 7, 3);
  if (gaps) {  // every third node left out of keyframes 2 and 4
    for (const int j : {2, 4})
      for (std::size_t n = 0; n < frames[static_cast<std::size_t>(j)].size(); n += 3)
        frames[static_cast<std::size_t>(j)][n] = kNoKey;
  }
  std::vector<KeyTiming> timing(7);
  timing[2].steps = 17;
  timing[3].ease = Ease::in_out;
  timing[4].ease = Ease::bezier;
  timing[4].curve = {0.2, 1.4, 0.6, 0.6};
  const SegmentTiming t(7, timing, 40);
  const AnimationSnapshot snap(frames, mode, t, frame_from_scene(scene.rbt_nodes));
  ASSERT_EQ(snap.has_gaps(), gaps);
  Sampler sampler(snap, t, vectors);
  LocalToWorld worlds(rig_of(scene), vectors);
  Frame got(snap.nodes()), scrubbed(snap.nodes()), once(snap.nodes());
  std::vector<glm::mat4> world(snap.nodes());
  std::vector<WorldPlacement> placements;
  // Playback order, then backwards and a jump (the segment cache must follow), then past the end.
  std::vector<std::int64_t> steps;
  for (std::int64_t k = 0; k <= t.last_step(); ++k) steps.push_back(k);
  for (std::int64_t k = t.last_step(); k >= 0; k -= 7) steps.push_back(k);
  steps.insert(steps.end(), {3, t.last_step() - 2, 0, 5, 0, t.last_step() + 50, -5});  // 5 then 0: into a first key
  for (const std::int64_t k : steps) {
    const Frame want = frame_at_step(snap, t, k);
    sampler.sample_step(k, got);
    Sampler(snap, t, vectors).sample_step(k, once);  // a one-off sampler, as a single read makes
    for (std::size_t n = 0; n < want.size(); ++n) {  // bit for bit (memcmp: a zero's sign too)
      ASSERT_EQ(0, std::memcmp(&got[n], &want[n], sizeof(RigTForm))) << "step " << k << " node " << n;
      ASSERT_EQ(0, std::memcmp(&once[n], &want[n], sizeof(RigTForm))) << "step " << k << " node " << n;
    }
    worlds.run(got, world);
    std::vector<glm::mat4> from_lanes(snap.nodes());
    worlds.run(got, from_lanes, &sampler);  // read from the sampler's lanes where they hold the pose: the same bits
    ASSERT_EQ(0, std::memcmp(world.data(), from_lanes.data(), world.size() * sizeof(glm::mat4))) << "step " << k;
    world_placements(scene, want, placements);
    for (std::size_t n = 0; n < want.size(); ++n) {
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
          ASSERT_NEAR(world[n][c][r], placements[n].matrix[c][r], 2e-5 * (1.0 + std::abs(placements[n].matrix[c][r])))
              << "step " << k << " node " << n;
    }
  }
  // Scrubbing: the timeline position of every step, and positions between keyframes, as the snapshot gives them.
  for (std::int64_t k = 0; k <= t.last_step(); k += 3) {
    for (const double t_at : {t.t_at(k), t.t_at(k) + 0.37}) {
      Frame want(snap.nodes());
      snap.sample(t_at, want);
      if (gaps) snap.sample_channels(t.step_of(t_at), t, want);
      sampler.sample_t(t_at, scrubbed);
      ASSERT_EQ(0, std::memcmp(scrubbed.data(), want.data(), want.size() * sizeof(RigTForm))) << "t " << t_at;
    }
  }
}

TEST(Sampler, TheRobotsPoseAsTheSnapshotBitForBitWithTheirWorldMatrices) {
  expect_as_playback(make_robot_scene(), Interpolation::linear);
}

TEST(Sampler, CatmullRomSegmentsToo) { expect_as_playback(make_robot_scene(), Interpolation::catmull_rom); }

// A list that leaves nodes out: the nodes every keyframe keys go through the lanes, the others their own keys.
TEST(Sampler, AListWithGapsToo) {
  expect_as_playback(make_robot_scene(), Interpolation::linear, Vectors::best, true);
  expect_as_playback(make_robot_scene(), Interpolation::catmull_rom, Vectors::best, true);
}

// The loops compiled for what the build targets (SSE2 on x86-64), which a processor without AVX2 runs: the same
// poses and matrices as the snapshot, and the same bits as the AVX2 loops where this processor has them.
TEST(Sampler, TheBaselineLoopsToo) {
  expect_as_playback(make_robot_scene(), Interpolation::linear, Vectors::baseline);
  expect_as_playback(make_robot_scene(), Interpolation::catmull_rom, Vectors::baseline);
  expect_as_playback(make_robot_scene(), Interpolation::linear, Vectors::baseline, true);
}

TEST(Sampler, AVX2AndBaselineGiveTheSameBits) {
  const Scene scene = make_robot_scene();
  const AnimationSnapshot snap(turned_frames(scene, 5, 8));
  const SegmentTiming t(5, {}, 30);
  Sampler best(snap, t), baseline(snap, t, Vectors::baseline);
  LocalToWorld best_world(rig_of(scene)), baseline_world(rig_of(scene), Vectors::baseline);
  EXPECT_FALSE(baseline.uses_avx2());
  EXPECT_FALSE(baseline_world.uses_avx2());
  EXPECT_EQ(best.uses_avx2(), avx2_available());
  if (!best.uses_avx2()) std::cout << "this processor has no AVX2: both samplers run the baseline loops\n";
  Frame a(snap.nodes()), b(snap.nodes());
  std::vector<glm::mat4> wa(snap.nodes()), wb(snap.nodes());
  for (std::int64_t k = 0; k <= t.last_step(); ++k) {
    best.sample_step(k, a);
    baseline.sample_step(k, b);
    ASSERT_EQ(a, b) << "step " << k;
    best_world.run(a, wa);
    baseline_world.run(b, wb);
    ASSERT_EQ(0, std::memcmp(wa.data(), wb.data(), wa.size() * sizeof(glm::mat4))) << "step " << k;
  }
}

TEST(LocalToWorld, AScaledSceneMultipliesItsMatricesDownTheTree) {
  GltfBuilder b = textured_quad();
  b.doc()["nodes"][0]["translation"] = {1, 0, 0};
  b.add("nodes", {{"name", "holder"}, {"scale", {2, 1, 0.5}}, {"children", {0}}});
  b.doc()["scenes"] = {{{"nodes", {1}}}};
  expect_as_playback(parse_gltf_scene(b.gltf(), "scaled.gltf"), Interpolation::linear);
}

}  // namespace
}  // namespace kf::test
