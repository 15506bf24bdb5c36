#pragma once
// Sampling a rig as a game runtime does (ozz's SamplingJob then LocalToModelJob): every node's local pose at a step
// and its world (model) matrix, into memory the caller owns, in playback order. What a linear segment's slerps
// share is computed once when playback enters the segment and kept, node by node in arrays of one component each
// (the delta rotation's axis part, length and half angle, the start rotation, both translations); a step then costs
// a sincos and a few products a node, and gives the poses AnimationSnapshot::sample gives, bit for bit. Catmull-Rom
// segments are sampled by the snapshot. Allocates nothing after construction.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/runtime/animation_snapshot.h"
#include "engine/runtime/segment_timing.h"
#include "engine/scene/scene.h"

namespace kf {

class RigSampler {
 public:
  // The snapshot, the timing and the scene (its parents and file scales) must outlive the sampler, unchanged; the
  // snapshot must be playable, of the timing's n and the scene's nodes.
  RigSampler(const AnimationSnapshot& snapshot, const SegmentTiming& timing, const Scene& scene);

  std::size_t nodes() const { return parents_.size(); }
  // The pose at step k (clamped as playback clamps it) into `local`, and each node's world matrix (T R S down the
  // tree) into `world`; both of nodes() elements.
  void sample_step(std::int64_t k, std::span<RigTForm> local, std::span<glm::mat4> world);

 private:
  void enter_segment(int i);

  const AnimationSnapshot* snapshot_;
  const SegmentTiming* timing_;
  std::vector<int> parents_;
  std::vector<Vec3> scales_;
  std::vector<unsigned char> scaled_;
  int timing_segment_ = 0;
  int cached_ = -2;  // the segment the arrays hold
  // Per node, for the cached segment: translations at its two keyframes, the start rotation, and the delta
  // d = cn(q1 conj(q0)) as slerp has it: its x, y, z, length and half angle (length 0: no turn).
  std::vector<double> t0x_, t0y_, t0z_, t1x_, t1y_, t1z_;
  std::vector<double> qw_, qx_, qy_, qz_;
  std::vector<double> dx_, dy_, dz_, ds_, dh_;
  std::vector<RigTForm> world_rigid_;     // scratch: world RBTs, parents first
  bool any_scale_ = false;                // a file scale somewhere: world matrices multiplied in full
  std::vector<glm::dmat4> world_matrix_;  // scratch for that
};

}  // namespace kf
