#include "engine/runtime/rig_sampler.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace kf {

namespace {

using Lanes = RigSampler::SegmentLanes;
using Pose = RigSampler::PoseLanes;
constexpr std::size_t kLanes = RigSampler::kLanes;

// The loops over a rig's nodes are written with no branch and no aliasing, so that the compiler vectorizes them;
// they are compiled twice (step_avx2 and step_baseline below), and neither uses a fused multiply-add, so each pose
// is slerp's and lerp's bit for bit either way.

// Every node's local pose at alpha in its segment, four nodes at a time.
[[gnu::always_inline]] inline void turn_lanes(const Lanes* __restrict segment, Pose* __restrict pose,
                                              std::size_t groups, double alpha) {
  const double beta = 1.0 - alpha;
  for (std::size_t g = 0; g < groups; ++g) {
    const Lanes& s = segment[g];
    Pose& p = pose[g];
    for (std::size_t l = 0; l < kLanes; ++l) {
      // lerp's (1 - alpha) c0 + alpha c1 (engine/math/rigtform.cpp), component by component; slerp's turn.
      p.tx[l] = beta * s.t0x[l] + alpha * s.t1x[l];
      p.ty[l] = beta * s.t0y[l] + alpha * s.t1y[l];
      p.tz[l] = beta * s.t0z[l] + alpha * s.t1z[l];
      const TurnedQuat q =
          turn_quat(s.dx[l], s.dy[l], s.dz[l], s.ds[l], s.dh[l], s.qw[l], s.qx[l], s.qy[l], s.qz[l], alpha);
      p.qw[l] = q.w, p.qx[l] = q.x, p.qy[l] = q.y, p.qz[l] = q.z;
    }
  }
}

// Every node's local matrix T R S (glTF's order; the rotation's columns, glm::mat3_cast's, times the file scale).
[[gnu::always_inline]] inline void local_matrices(const Lanes* __restrict segment, Pose* __restrict pose,
                                                  std::size_t groups) {
  for (std::size_t g = 0; g < groups; ++g) {
    const Lanes& s = segment[g];
    Pose& p = pose[g];
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double w = p.qw[l], x = p.qx[l], y = p.qy[l], z = p.qz[l];
      const double xx = x * x, yy = y * y, zz = z * z, xy = x * y, xz = x * z, yz = y * z;
      const double wx = w * x, wy = w * y, wz = w * z;
      p.m00[l] = (1.0 - 2.0 * (yy + zz)) * s.sx[l], p.m01[l] = 2.0 * (xy + wz) * s.sx[l],
      p.m02[l] = 2.0 * (xz - wy) * s.sx[l];
      p.m10[l] = 2.0 * (xy - wz) * s.sy[l], p.m11[l] = (1.0 - 2.0 * (xx + zz)) * s.sy[l],
      p.m12[l] = 2.0 * (yz + wx) * s.sy[l];
      p.m20[l] = 2.0 * (xz + wy) * s.sz[l], p.m21[l] = 2.0 * (yz - wx) * s.sz[l],
      p.m22[l] = (1.0 - 2.0 * (xx + yy)) * s.sz[l];
    }
  }
}

using Double4 = RigSampler::Column;
using Float4 = float __attribute__((vector_size(16)));

// World matrices, parents first: each the parent's times the local one, a column at a time (the local matrix's
// last row is 0 0 0 1), in doubles; each written once in floats.
[[gnu::always_inline]] inline void compose_worlds(const int* parents, const Pose* pose,
                                                  RigSampler::WorldColumns* __restrict worlds,
                                                  glm::mat4* __restrict out, std::size_t count) {
  for (std::size_t n = 0; n < count; ++n) {
    const Pose& p = pose[n / kLanes];
    const std::size_t l = n % kLanes;
    Double4* w = worlds[n].column;
    const int parent = parents[n];
    if (parent < 0) {
      w[0] = Double4{p.m00[l], p.m01[l], p.m02[l], 0.0};
      w[1] = Double4{p.m10[l], p.m11[l], p.m12[l], 0.0};
      w[2] = Double4{p.m20[l], p.m21[l], p.m22[l], 0.0};
      w[3] = Double4{p.tx[l], p.ty[l], p.tz[l], 1.0};
    } else {
      const Double4* a = worlds[static_cast<std::size_t>(parent)].column;
      w[0] = a[0] * p.m00[l] + a[1] * p.m01[l] + a[2] * p.m02[l];
      w[1] = a[0] * p.m10[l] + a[1] * p.m11[l] + a[2] * p.m12[l];
      w[2] = a[0] * p.m20[l] + a[1] * p.m21[l] + a[2] * p.m22[l];
      w[3] = a[0] * p.tx[l] + a[1] * p.ty[l] + a[2] * p.tz[l] + a[3];
    }
    for (int c = 0; c < 4; ++c) {
      const Float4 f = __builtin_convertvector(w[c], Float4);
      std::memcpy(&out[n][c], &f, sizeof f);
    }
  }
}

// A step's work after the pose is known or before it is turned: the lanes, the tree and where the matrices go.
struct StepWork {
  const Lanes* segment;
  Pose* pose;
  std::size_t groups;
  const int* parents;
  RigSampler::WorldColumns* worlds;
  glm::mat4* world;
  std::size_t count;
  bool turn;  // the linear segment's poses from its set-up (else the pose lanes hold the snapshot's)
  double alpha;
};
[[gnu::always_inline]] inline void run_step(const StepWork& w) {
  if (w.turn) turn_lanes(w.segment, w.pose, w.groups, w.alpha);
  local_matrices(w.segment, w.pose, w.groups);
  compose_worlds(w.parents, w.pose, w.worlds, w.world, w.count);
}
void step_baseline(const StepWork& w) { run_step(w); }  // what the build targets: SSE2 on x86-64
#if defined(__x86_64__)
#define KF_RIG_AVX2 1
[[gnu::target("avx2")]] void step_avx2(const StepWork& w) { run_step(w); }
#endif

}  // namespace

bool RigSampler::avx2_available() {
#if defined(KF_RIG_AVX2)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

RigSampler::RigSampler(const AnimationSnapshot& snapshot, const SegmentTiming& timing, const Rig& rig, Vectors vectors)
    : snapshot_(&snapshot),
      timing_(&timing),
      parents_(rig.parents),
      avx2_(vectors == Vectors::best && avx2_available()) {
  if (!snapshot.playable() || snapshot.nodes() != rig.parents.size() || rig.scales.size() != rig.parents.size())
    throw std::logic_error("RigSampler: the snapshot is not a playable animation of the rig");
  const std::size_t n = parents_.size();
  segment_.assign((n + kLanes - 1) / kLanes, SegmentLanes{});  // lanes past the last node stay zero
  pose_.assign(segment_.size(), PoseLanes{});
  worlds_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& scale = rig.scales[i];
    SegmentLanes& s = segment_[i / kLanes];
    s.sx[i % kLanes] = scale.x, s.sy[i % kLanes] = scale.y, s.sz[i % kLanes] = scale.z;
  }
}

void RigSampler::enter_segment(int i) {
  // slerp's half that does not depend on alpha (engine/math/rigtform.h), once for the segment.
  const std::span<const RigTForm> k0 = snapshot_->keyframe_rbts(i), k1 = snapshot_->keyframe_rbts(i + 1);
  for (std::size_t n = 0; n < parents_.size(); ++n) {
    SegmentLanes& s = segment_[n / kLanes];
    const std::size_t l = n % kLanes;
    const Quat& q0 = k0[n].r;
    s.t0x[l] = k0[n].t.x, s.t0y[l] = k0[n].t.y, s.t0z[l] = k0[n].t.z;
    s.t1x[l] = k1[n].t.x, s.t1y[l] = k1[n].t.y, s.t1z[l] = k1[n].t.z;
    s.qw[l] = q0.w, s.qx[l] = q0.x, s.qy[l] = q0.y, s.qz[l] = q0.z;
    const SlerpDelta d = slerp_delta(q0, k1[n].r);
    s.dx[l] = d.x, s.dy[l] = d.y, s.dz[l] = d.z, s.ds[l] = d.s, s.dh[l] = d.half_angle;
  }
  cached_ = i;
}

void RigSampler::sample_step(std::int64_t k, std::span<RigTForm> local, std::span<glm::mat4> world) {
  const std::size_t count = parents_.size();
  if (local.size() != count || world.size() != count) throw std::logic_error("RigSampler: not one slot per node");
  // t, its keyframe and alpha exactly as AnimationSnapshot::sample finds them.
  double t = timing_->t_at(k, timing_segment_);
  if (!(t > 0.0)) t = 0.0;
  if (t > snapshot_->last_t()) t = snapshot_->last_t();
  const double base = std::floor(t);
  const int i = static_cast<int>(base);
  const double alpha = t - base;
  const bool turned = i != snapshot_->n() - 1 && snapshot_->mode() == Interpolation::linear;
  if (!turned) {
    snapshot_->sample(t, local);
    for (std::size_t n = 0; n < count; ++n) {
      PoseLanes& p = pose_[n / kLanes];
      const std::size_t l = n % kLanes;
      p.tx[l] = local[n].t.x, p.ty[l] = local[n].t.y, p.tz[l] = local[n].t.z;
      p.qw[l] = local[n].r.w, p.qx[l] = local[n].r.x, p.qy[l] = local[n].r.y, p.qz[l] = local[n].r.z;
    }
  } else {
    if (i != cached_) enter_segment(i);
  }
  const StepWork work{segment_.data(), pose_.data(),   segment_.size(),
                      parents_.data(), worlds_.data(), world.data(),
                      count,           turned,         alpha};
#if defined(KF_RIG_AVX2)
  if (avx2_) {
    step_avx2(work);
  } else {
    step_baseline(work);
  }
#else
  step_baseline(work);
#endif
  if (turned) {
    for (std::size_t n = 0; n < count; ++n) {
      const PoseLanes& p = pose_[n / kLanes];
      const std::size_t l = n % kLanes;
      local[n] = RigTForm(Vec3(p.tx[l], p.ty[l], p.tz[l]), Quat(p.qw[l], p.qx[l], p.qy[l], p.qz[l]));
    }
  }
}

}  // namespace kf
