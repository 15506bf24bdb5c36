#pragma once
// The one runtime sampler, shaped as a game runtime's (ozz-animation's SamplingJob and LocalToModelJob): playback,
// scrubbing, batch renders, the glTF export, keyframer-diff, motion trails and the benchmarks all sample through it.
//
// Sampler writes each node's local pose at a step into memory the caller owns. The snapshot (the keyframes) and the
// timing are read-only and shared; a Sampler is one reader's context (ozz's SamplingJob with its Context): it
// remembers the segment of the step it sampled last, so a step in playback order finds its segment in one compare,
// and it keeps what a linear segment's slerps share (the delta rotation's axis, length and half angle, both
// translations), computed once when a second step lands in the segment, so a step costs each node a polynomial
// sine and cosine and a few products, four nodes at a time in vector registers. Catmull-Rom segments, the last
// keyframe and a list's nodes with gaps (their own keys) are sampled by the snapshot. Every step gives the pose
// AnimationSnapshot gives, bit for bit, whatever was sampled before.
//
// LocalToWorld turns local poses into world matrices down a small rig (parents and file scales) built once from the
// scene: T R S in doubles, a column to a register, each written once in floats.
//
// Neither allocates after construction. Their lanes and vector types are in sampler.cpp.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/runtime/animation_snapshot.h"
#include "engine/runtime/frame.h"
#include "engine/runtime/segment_timing.h"

namespace kf {

// Which vector instructions the loops over the nodes use: AVX2 where the processor has it, else what the build
// targets (SSE2 on x86-64); or the latter always (the tests compare the two, the benchmarks show both).
enum class Vectors { best, baseline };
bool avx2_available();

class Sampler {
 public:
  // Both must outlive the sampler, unchanged; the snapshot must be playable and of the timing's n.
  Sampler(const AnimationSnapshot& snapshot, const SegmentTiming& timing, Vectors vectors = Vectors::best);
  ~Sampler();
  Sampler(Sampler&&) noexcept;
  Sampler& operator=(Sampler&&) noexcept;

  std::size_t nodes() const { return snapshot_->nodes(); }
  bool uses_avx2() const { return avx2_; }
  // The pose shown at step k (clamped to [0, C_{n-1}]) into `out`: out.size() == nodes(). A node that some
  // keyframe leaves out is sampled from its own keys (AnimationSnapshot::sample_channels).
  void sample_step(std::int64_t k, std::span<RigTForm> out);
  // The pose at timeline position t (a scrub), the same way: the channels at step timing.step_of(t).
  void sample_t(double t, std::span<RigTForm> out);

 private:
  friend class LocalToWorld;  // reads the lanes of the last sample (run's `from`)
  struct Lanes;               // sampler.cpp
  // The nodes every keyframe keys at t (in segment floor(t)), into out.
  void sample_full(double t, std::span<RigTForm> out);
  // The nodes with gaps at step k (a fraction between steps when scrubbing), from their own keys.
  void sample_channels(double k, std::span<RigTForm> out);
  void enter_segment(int i);

  const AnimationSnapshot* snapshot_;
  const SegmentTiming* timing_;
  bool avx2_;
  int segment_ = 0;                      // the timing's segment of the last step sampled
  int seen_ = -2;                        // the keyframe segment of the last sample
  int cached_ = -2;                      // the keyframe segment the lanes hold
  std::vector<std::size_t> lane_nodes_;  // the nodes in the lanes, node lane_nodes_[m] in lane m (empty: 0 .. n-1)
  std::unique_ptr<Lanes> lanes_;
  std::vector<std::uint32_t> cursors_;  // each channel's span of the last step (a list with gaps)
  bool lanes_hold_pose_ = false;        // the last sample's every node is in the pose lanes, node m in lane m
};

// The pose at step k into a new Frame (snapshot.frame_at(timing.t_at(k))), for tests and one-off reads. The keyframes
// of the guessed segment are asked for before the segment is resolved, so a random step waits for the timing
// tables and the keyframes together rather than one after the other.
Frame frame_at_step(const AnimationSnapshot& snapshot, const SegmentTiming& timing, std::int64_t k);

// What the world step needs of a scene, built once from it (rig_of in engine/anim/scene_frame.h): each node's
// parent (the index of the node above it, -1 for none; parents come first) and its file scale (glTF's S; 1 for a
// robot).
struct Rig {
  std::vector<int> parents;
  std::vector<Vec3> scales;
};

class LocalToWorld {
 public:
  explicit LocalToWorld(const Rig& rig, Vectors vectors = Vectors::best);
  ~LocalToWorld();
  LocalToWorld(LocalToWorld&&) noexcept;
  LocalToWorld& operator=(LocalToWorld&&) noexcept;

  std::size_t nodes() const { return parents_.size(); }
  bool uses_avx2() const { return avx2_; }
  // Each node's world matrix (T R S down the tree) from the local poses; both of nodes() elements. `from`, when
  // given, is the Sampler whose last sample wrote `local`: where it still holds those poses four nodes a lane, they
  // are read from there (the same values, without gathering them again).
  void run(std::span<const RigTForm> local, std::span<glm::mat4> world, const Sampler* from = nullptr);

 private:
  struct Lanes;  // sampler.cpp
  std::vector<int> parents_;
  bool avx2_;
  std::unique_ptr<Lanes> lanes_;
};

}  // namespace kf
