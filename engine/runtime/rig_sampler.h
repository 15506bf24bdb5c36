#pragma once
// Sampling a rig as a game runtime does (ozz's SamplingJob then LocalToModelJob): every node's local pose at a step
// and its world (model) matrix, into memory the caller owns, in playback order. What a linear segment's slerps
// share is computed once when playback enters the segment and kept, four nodes to a group in arrays of one
// component each (the delta rotation's axis part, length and half angle, the start rotation, both translations);
// a step then costs, per node, a polynomial sine and cosine (engine/math/sincos.h, which slerp uses too) and a few
// products, four nodes at a time in vector registers, and gives the poses AnimationSnapshot::sample gives, bit for
// bit. The world matrices are composed in doubles, a column to a register, and written once in floats.
// Catmull-Rom segments are sampled by the snapshot. Allocates nothing after construction.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/runtime/animation_snapshot.h"
#include "engine/runtime/segment_timing.h"

namespace kf {

// What sampling needs of a scene, built once from it (rig_of in engine/anim/scene_frame.h): each node's parent
// (the index of the node above it, -1 for none; parents come first) and its file scale (glTF's S; 1 for a robot).
struct Rig {
  std::vector<int> parents;
  std::vector<Vec3> scales;
};

class RigSampler {
 public:
  // Which vector instructions the loops over the nodes use: AVX2 where the processor has it, else what the build
  // targets (SSE2 on x86-64); or the latter always (the tests compare the two, the benchmarks show both).
  enum class Vectors { best, baseline };
  static bool avx2_available();

  // The snapshot and the timing must outlive the sampler, unchanged; the snapshot must be playable, of the
  // timing's n and the rig's nodes.
  RigSampler(const AnimationSnapshot& snapshot, const SegmentTiming& timing, const Rig& rig,
             Vectors vectors = Vectors::best);
  bool uses_avx2() const { return avx2_; }

  std::size_t nodes() const { return parents_.size(); }

  // Four nodes' worth of one component each (structure of arrays, the width of an AVX2 register of doubles): the
  // cached segment's set-up (translations at its two keyframes, the start rotation, slerp's delta d =
  // cn(q1 conj(q0)): its x, y, z, length and half angle), and a step's local pose.
  static constexpr std::size_t kLanes = 4;
  struct SegmentLanes {
    double t0x[kLanes], t0y[kLanes], t0z[kLanes], t1x[kLanes], t1y[kLanes], t1z[kLanes];
    double qw[kLanes], qx[kLanes], qy[kLanes], qz[kLanes];
    double dx[kLanes], dy[kLanes], dz[kLanes], ds[kLanes], dh[kLanes];
    double sx[kLanes], sy[kLanes], sz[kLanes];  // the file scale (glTF's S), set once
  };
  struct PoseLanes {
    double tx[kLanes], ty[kLanes], tz[kLanes], qw[kLanes], qx[kLanes], qy[kLanes], qz[kLanes];
    // The local matrix's upper 3 x 3 (R S), column c row r in m<c><r>.
    double m00[kLanes], m01[kLanes], m02[kLanes], m10[kLanes], m11[kLanes], m12[kLanes];
    double m20[kLanes], m21[kLanes], m22[kLanes];
  };
  // A world matrix in doubles, column by column, each column four doubles in one register (GCC's and Clang's
  // vector extension; one AVX2 register, or two SSE2 ones). Aligned by hand: the type's own alignment is 16 where
  // the compiler targets SSE2, and the AVX2 code assumes 32.
  using Column = double __attribute__((vector_size(32)));
  struct alignas(32) WorldColumns {
    Column column[4];
  };
  // The pose at step k (clamped as playback clamps it) into `local`, and each node's world matrix (T R S down the
  // tree) into `world`; both of nodes() elements.
  void sample_step(std::int64_t k, std::span<RigTForm> local, std::span<glm::mat4> world);

 private:
  void enter_segment(int i);

  const AnimationSnapshot* snapshot_;
  const SegmentTiming* timing_;
  std::vector<int> parents_;
  int timing_segment_ = 0;
  int cached_ = -2;                    // the segment segment_ holds
  std::vector<SegmentLanes> segment_;  // node n in lane n % kLanes of group n / kLanes
  std::vector<PoseLanes> pose_;
  std::vector<WorldColumns> worlds_;  // scratch: world matrices, parents first
  bool avx2_;
};

}  // namespace kf
