#include "engine/runtime/sampler.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace kf {

namespace {

// Four nodes' worth of one component each (structure of arrays, the width of an AVX2 register of doubles).
constexpr std::size_t kLanes = 4;

// A linear segment's set-up for four nodes: the translations at its two keyframes, the start rotation, slerp's
// delta d = cn(q1 conj(q0)) (its x, y, z, length and half angle).
struct SegmentLanes {
  double t0x[kLanes], t0y[kLanes], t0z[kLanes], t1x[kLanes], t1y[kLanes], t1z[kLanes];
  double qw[kLanes], qx[kLanes], qy[kLanes], qz[kLanes];
  double dx[kLanes], dy[kLanes], dz[kLanes], ds[kLanes], dh[kLanes];
};
// Four nodes' local poses.
struct PoseLanes {
  double tx[kLanes], ty[kLanes], tz[kLanes], qw[kLanes], qx[kLanes], qy[kLanes], qz[kLanes];
};
// Four nodes' local matrices' upper 3 x 3 (R S: column c row r in m<c><r>), and their file scales, set once.
struct MatrixLanes {
  double m00[kLanes], m01[kLanes], m02[kLanes], m10[kLanes], m11[kLanes], m12[kLanes];
  double m20[kLanes], m21[kLanes], m22[kLanes];
  double sx[kLanes], sy[kLanes], sz[kLanes];
};
// A world matrix in doubles, column by column, each column four doubles in one register (GCC's and Clang's vector
// extension; one AVX2 register, or two SSE2 ones). Aligned by hand: the type's own alignment is 16 where the
// compiler targets SSE2, and the AVX2 code assumes 32.
using Double4 = double __attribute__((vector_size(32)));
using Float4 = float __attribute__((vector_size(16)));
struct alignas(32) WorldColumns {
  Double4 column[4];
};

// The loops over a rig's nodes are written with no branch and no aliasing, so that the compiler vectorizes them;
// they are compiled twice (the _avx2 and _baseline functions below), and neither uses a fused multiply-add, so each
// pose is slerp's and lerp's bit for bit either way.

// Lane l's local pose in its segment at alpha: lerp's (1 - alpha) c0 + alpha c1 (engine/math/rigtform.cpp),
// component by component, and slerp's turn.
[[gnu::always_inline]] inline void turn_lane(const SegmentLanes& s, PoseLanes& p, std::size_t l, double alpha,
                                             double beta) {
  p.tx[l] = beta * s.t0x[l] + alpha * s.t1x[l];
  p.ty[l] = beta * s.t0y[l] + alpha * s.t1y[l];
  p.tz[l] = beta * s.t0z[l] + alpha * s.t1z[l];
  const TurnedQuat q =
      turn_quat(s.dx[l], s.dy[l], s.dz[l], s.ds[l], s.dh[l], s.qw[l], s.qx[l], s.qy[l], s.qz[l], alpha);
  p.qw[l] = q.w, p.qx[l] = q.x, p.qy[l] = q.y, p.qz[l] = q.z;
}

// Every lane at one alpha (a segment of the list).
[[gnu::always_inline]] inline void turn_lanes(const SegmentLanes* __restrict segment, PoseLanes* __restrict pose,
                                              std::size_t groups, double alpha) {
  const double beta = 1.0 - alpha;
  for (std::size_t g = 0; g < groups; ++g)
    for (std::size_t l = 0; l < kLanes; ++l) turn_lane(segment[g], pose[g], l, alpha, beta);
}

// Every lane at its own alpha (a list's channels, each at its own place between its own keys).
[[gnu::always_inline]] inline void turn_lanes_each(const SegmentLanes* __restrict segment,
                                                   const double* __restrict alphas, PoseLanes* __restrict pose,
                                                   std::size_t groups) {
  for (std::size_t g = 0; g < groups; ++g)
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double alpha = alphas[g * kLanes + l];
      turn_lane(segment[g], pose[g], l, alpha, 1.0 - alpha);
    }
}

// Every node's local matrix T R S (glTF's order; the rotation's columns, glm::mat3_cast's, times the file scale).
[[gnu::always_inline]] inline void local_matrices(const PoseLanes* __restrict pose, MatrixLanes* __restrict m,
                                                  std::size_t groups) {
  for (std::size_t g = 0; g < groups; ++g) {
    const PoseLanes& p = pose[g];
    MatrixLanes& s = m[g];
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double w = p.qw[l], x = p.qx[l], y = p.qy[l], z = p.qz[l];
      const double xx = x * x, yy = y * y, zz = z * z, xy = x * y, xz = x * z, yz = y * z;
      const double wx = w * x, wy = w * y, wz = w * z;
      s.m00[l] = (1.0 - 2.0 * (yy + zz)) * s.sx[l], s.m01[l] = 2.0 * (xy + wz) * s.sx[l],
      s.m02[l] = 2.0 * (xz - wy) * s.sx[l];
      s.m10[l] = 2.0 * (xy - wz) * s.sy[l], s.m11[l] = (1.0 - 2.0 * (xx + zz)) * s.sy[l],
      s.m12[l] = 2.0 * (yz + wx) * s.sy[l];
      s.m20[l] = 2.0 * (xz + wy) * s.sz[l], s.m21[l] = 2.0 * (yz - wx) * s.sz[l],
      s.m22[l] = (1.0 - 2.0 * (xx + yy)) * s.sz[l];
    }
  }
}

// World matrices, parents first: each the parent's times the local one, a column at a time (the local matrix's
// last row is 0 0 0 1), in doubles; each written once in floats.
[[gnu::always_inline]] inline void compose_worlds(const int* parents, const PoseLanes* pose, const MatrixLanes* m,
                                                  WorldColumns* __restrict worlds, glm::mat4* __restrict out,
                                                  std::size_t count) {
  for (std::size_t n = 0; n < count; ++n) {
    const PoseLanes& p = pose[n / kLanes];
    const MatrixLanes& s = m[n / kLanes];
    const std::size_t l = n % kLanes;
    Double4* w = worlds[n].column;
    const int parent = parents[n];
    if (parent < 0) {
      w[0] = Double4{s.m00[l], s.m01[l], s.m02[l], 0.0};
      w[1] = Double4{s.m10[l], s.m11[l], s.m12[l], 0.0};
      w[2] = Double4{s.m20[l], s.m21[l], s.m22[l], 0.0};
      w[3] = Double4{p.tx[l], p.ty[l], p.tz[l], 1.0};
    } else {
      const Double4* a = worlds[static_cast<std::size_t>(parent)].column;
      w[0] = a[0] * s.m00[l] + a[1] * s.m01[l] + a[2] * s.m02[l];
      w[1] = a[0] * s.m10[l] + a[1] * s.m11[l] + a[2] * s.m12[l];
      w[2] = a[0] * s.m20[l] + a[1] * s.m21[l] + a[2] * s.m22[l];
      w[3] = a[0] * p.tx[l] + a[1] * p.ty[l] + a[2] * p.tz[l] + a[3];
    }
    for (int c = 0; c < 4; ++c) {
      const Float4 f = __builtin_convertvector(w[c], Float4);
      std::memcpy(&out[n][c], &f, sizeof f);
    }
  }
}

// The turned lanes out to the nodes they hold.
// `nodes` null: lane m holds node m (a list without gaps).
[[gnu::always_inline]] inline void write_poses(const PoseLanes* pose, const std::size_t* nodes, std::size_t count,
                                               RigTForm* __restrict out) {
  if (nodes == nullptr) {
    for (std::size_t m = 0; m < count; ++m) {
      const PoseLanes& p = pose[m / kLanes];
      const std::size_t l = m % kLanes;
      out[m].t = Vec3(p.tx[l], p.ty[l], p.tz[l]);
      out[m].r = Quat(p.qw[l], p.qx[l], p.qy[l], p.qz[l]);
    }
    return;
  }
  for (std::size_t m = 0; m < count; ++m) {
    const PoseLanes& p = pose[m / kLanes];
    const std::size_t l = m % kLanes;
    out[nodes[m]] = RigTForm(Vec3(p.tx[l], p.ty[l], p.tz[l]), Quat(p.qw[l], p.qx[l], p.qy[l], p.qz[l]));
  }
}

// The local poses into the lanes (the world step's input).
[[gnu::always_inline]] inline void read_poses(const RigTForm* local, PoseLanes* __restrict pose, std::size_t count) {
  for (std::size_t n = 0; n < count; ++n) {
    PoseLanes& p = pose[n / kLanes];
    const std::size_t l = n % kLanes;
    p.tx[l] = local[n].t.x, p.ty[l] = local[n].t.y, p.tz[l] = local[n].t.z;
    p.qw[l] = local[n].r.w, p.qx[l] = local[n].r.x, p.qy[l] = local[n].r.y, p.qz[l] = local[n].r.z;
  }
}

struct TurnWork {
  const SegmentLanes* segment;
  PoseLanes* pose;
  std::size_t groups;
  double alpha;
  const std::size_t* nodes;
  std::size_t count;
  RigTForm* out;
};
[[gnu::always_inline]] inline void run_turn(const TurnWork& w) {
  turn_lanes(w.segment, w.pose, w.groups, w.alpha);
  write_poses(w.pose, w.nodes, w.count, w.out);
}
struct WorldWork {
  const RigTForm* local;  // null: the poses are in `pose` already
  const PoseLanes* pose;
  PoseLanes* gathered;  // where `local` is gathered into (`pose` then points to it)
  MatrixLanes* matrices;
  std::size_t groups;
  const int* parents;
  WorldColumns* worlds;
  glm::mat4* world;
  std::size_t count;
};
[[gnu::always_inline]] inline void run_world(const WorldWork& w) {
  if (w.local) read_poses(w.local, w.gathered, w.count);
  local_matrices(w.pose, w.matrices, w.groups);
  compose_worlds(w.parents, w.pose, w.matrices, w.worlds, w.world, w.count);
}
struct ChannelWork {
  const SegmentLanes* segment;
  const double* alphas;
  PoseLanes* pose;
  std::size_t groups;
};
[[gnu::always_inline]] inline void run_channels(const ChannelWork& w) {
  turn_lanes_each(w.segment, w.alphas, w.pose, w.groups);
}
void turn_baseline(const TurnWork& w) { run_turn(w); }  // what the build targets: SSE2 on x86-64
void channels_baseline(const ChannelWork& w) { run_channels(w); }
void world_baseline(const WorldWork& w) { run_world(w); }
#if defined(__x86_64__)
#define KF_SAMPLER_AVX2 1
[[gnu::target("avx2")]] void turn_avx2(const TurnWork& w) { run_turn(w); }
[[gnu::target("avx2")]] void channels_avx2(const ChannelWork& w) { run_channels(w); }
[[gnu::target("avx2")]] void world_avx2(const WorldWork& w) { run_world(w); }
#else  // never chosen: avx2_available() is false
void turn_avx2(const TurnWork& w) { run_turn(w); }
void channels_avx2(const ChannelWork& w) { run_channels(w); }
void world_avx2(const WorldWork& w) { run_world(w); }
#endif

std::size_t groups_of(std::size_t count) { return (count + kLanes - 1) / kLanes; }

// Lane l of `s`: slerp's half that does not depend on alpha (engine/math/rigtform.h), and both translations.
void set_lane(SegmentLanes& s, std::size_t l, const RigTForm& k0, const RigTForm& k1) {
  const Quat& q0 = k0.r;
  s.t0x[l] = k0.t.x, s.t0y[l] = k0.t.y, s.t0z[l] = k0.t.z;
  s.t1x[l] = k1.t.x, s.t1y[l] = k1.t.y, s.t1z[l] = k1.t.z;
  s.qw[l] = q0.w, s.qx[l] = q0.x, s.qy[l] = q0.y, s.qz[l] = q0.z;
  const SlerpDelta d = slerp_delta(q0, k1.r);
  s.dx[l] = d.x, s.dy[l] = d.y, s.dz[l] = d.z, s.ds[l] = d.s, s.dh[l] = d.half_angle;
}

}  // namespace

bool avx2_available() {
#if defined(KF_SAMPLER_AVX2)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

struct Sampler::Lanes {
  std::vector<SegmentLanes> segment;  // lane node m in lane m % kLanes of group m / kLanes
  std::vector<PoseLanes> pose;
  // A list with gaps in linear mode (empty otherwise): channel c in lane c, set up for the span of its keys that
  // its last step fell in, with that step's alpha; channel_moves[c] is 0 where the channel held a value instead.
  std::vector<SegmentLanes> channel_segment;
  std::vector<PoseLanes> channel_pose;
  std::vector<double> channel_alpha;
  std::vector<std::uint8_t> channel_moves;
  // Each channel's node, and its span's steps [at0, at1) and the keyframe whose ease it has (a channel that held a
  // value: an empty span), so a step in the same span needs nothing of the snapshot.
  std::vector<std::size_t> channel_node;
  std::vector<double> channel_from, channel_at0, channel_at1;  // from: at0, or just above it in a first span
  std::vector<int> channel_key;
};

Sampler::Sampler(const AnimationSnapshot& snapshot, const SegmentTiming& timing, Vectors vectors)
    : snapshot_(&snapshot), timing_(&timing), avx2_(vectors == Vectors::best && avx2_available()) {
  if (snapshot.has_gaps()) {
    lane_nodes_ = snapshot.full_nodes();
  } else {
    lane_nodes_.resize(snapshot.nodes());
    for (std::size_t n = 0; n < lane_nodes_.size(); ++n) lane_nodes_[n] = n;
  }
  lanes_ = std::make_unique<Lanes>();
  lanes_->segment.assign(groups_of(lane_nodes_.size()), SegmentLanes{});  // lanes past the last node stay zero
  lanes_->pose.assign(lanes_->segment.size(), PoseLanes{});
  const std::size_t channels = snapshot.channel_count();
  if (channels > 0 && snapshot.mode() == Interpolation::linear) {
    lanes_->channel_segment.assign(groups_of(channels), SegmentLanes{});
    lanes_->channel_pose.assign(groups_of(channels), PoseLanes{});
    lanes_->channel_alpha.assign(groups_of(channels) * kLanes, 0.0);
    lanes_->channel_moves.assign(channels, 0);
    for (std::size_t c = 0; c < channels; ++c) lanes_->channel_node.push_back(snapshot.channel_node(c));
    lanes_->channel_from.assign(channels, 0.0);
    lanes_->channel_at0.assign(channels, 0.0);
    lanes_->channel_at1.assign(channels, 0.0);
    lanes_->channel_key.assign(channels, 0);
  }
}

Sampler::~Sampler() = default;
Sampler::Sampler(Sampler&&) noexcept = default;
Sampler& Sampler::operator=(Sampler&&) noexcept = default;

void Sampler::enter_segment(int i) {
  // slerp's half that does not depend on alpha (engine/math/rigtform.h), once for the segment.
  const std::span<const RigTForm> k0 = snapshot_->keyframe_rbts(i), k1 = snapshot_->keyframe_rbts(i + 1);
  // The keyframes' blocks hold lane node m at m.
  for (std::size_t m = 0; m < lane_nodes_.size(); ++m) set_lane(lanes_->segment[m / kLanes], m % kLanes, k0[m], k1[m]);
  cached_ = i;
}

void Sampler::sample_full(double t, std::span<RigTForm> out) {
  if (out.size() != snapshot_->nodes()) throw std::logic_error("sample: the output is not one RBT per node");
  if (!snapshot_->playable()) throw std::logic_error("sample: fewer than 4 keyframes");
  // t, its keyframe and alpha exactly as AnimationSnapshot::sample finds them.
  if (!(t > 0.0)) t = 0.0;
  if (t > snapshot_->last_t()) t = snapshot_->last_t();
  const double base = std::floor(t);
  const int i = static_cast<int>(base);
  const double alpha = t - base;
  // A linear segment from its set-up, kept from the second step that lands in it on (a one-off sample costs what
  // the snapshot's costs); the rest, and a first step, from the snapshot.
  const bool lanes =
      i != snapshot_->n() - 1 && snapshot_->mode() == Interpolation::linear && (i == cached_ || i == seen_);
  seen_ = i;
  lanes_hold_pose_ = lanes && !snapshot_->has_gaps();
  if (!lanes) {
    if (snapshot_->has_gaps()) {
      snapshot_->sample_full_nodes(t, out);
    } else {
      snapshot_->sample(t, out);
    }
    return;
  }
  if (i != cached_) enter_segment(i);
  const TurnWork work{lanes_->segment.data(),
                      lanes_->pose.data(),
                      lanes_->segment.size(),
                      alpha,
                      snapshot_->has_gaps() ? lane_nodes_.data() : nullptr,
                      lane_nodes_.size(),
                      out.data()};
  (avx2_ ? turn_avx2 : turn_baseline)(work);
}

void Sampler::sample_step(std::int64_t k, std::span<RigTForm> out) {
  // A step away from the last one (a scrub, a random read): ask for the guessed segment's keyframes before the
  // timing tables are searched, so the two waits for memory overlap.
  if (!timing_->holds(k, segment_) && !timing_->holds(k, segment_ + 1)) {
    snapshot_->prefetch_segment(timing_->segment_hint(k));
  }
  sample_full(timing_->t_at(k, segment_), out);
  // Each node with gaps from its own keys, its span remembered.
  if (snapshot_->has_gaps()) sample_channels(static_cast<double>(k), out);
}

void Sampler::sample_t(double t, std::span<RigTForm> out) {
  sample_full(t, out);
  if (snapshot_->has_gaps()) sample_channels(timing_->step_of(t), out);
}

void Sampler::sample_channels(double k, std::span<RigTForm> out) {
  if (lanes_->channel_node.empty()) return snapshot_->sample_channels(k, *timing_, out, &cursors_);  // Catmull-Rom
  // Linear: each channel's place found in order (its cursor), its span's set-up kept while it stays in it, and all
  // the channels that move turned four at a time: lerp and slerp's bits, as the snapshot's sample_channels gives.
  Lanes& ln = *lanes_;
  const std::size_t channels = ln.channel_node.size();
  if (cursors_.size() != channels) cursors_.assign(channels, 0);
  for (std::size_t c = 0; c < channels; ++c) {
    const double at0 = ln.channel_at0[c], at1 = ln.channel_at1[c];
    if (ln.channel_from[c] <= k && k < at1) {  // the span of the step before: alpha as channel_at finds it
      ln.channel_alpha[c] = timing_->ease_at(ln.channel_key[c], (k - at0) / (at1 - at0));
      ln.channel_moves[c] = 1;
      continue;
    }
    const AnimationSnapshot::ChannelAt at = snapshot_->channel_at(c, k, *timing_, &cursors_[c]);
    if (at.hold) {
      out[ln.channel_node[c]] = *at.hold;
      ln.channel_moves[c] = 0;
      ln.channel_from[c] = ln.channel_at1[c] = 0.0;  // no span
      continue;
    }
    set_lane(ln.channel_segment[c / kLanes], c % kLanes, *at.c0, *at.c1);  // a span it was not in at the last step
    ln.channel_from[c] = at.first ? std::nextafter(at.at0, at.at1) : at.at0;
    ln.channel_at0[c] = at.at0;
    ln.channel_at1[c] = at.at1;
    ln.channel_key[c] = at.key;
    ln.channel_alpha[c] = at.e;
    ln.channel_moves[c] = 1;
  }
  const ChannelWork work{ln.channel_segment.data(), ln.channel_alpha.data(), ln.channel_pose.data(),
                         ln.channel_segment.size()};
  (avx2_ ? channels_avx2 : channels_baseline)(work);
  for (std::size_t c = 0; c < channels; ++c) {
    if (!ln.channel_moves[c]) continue;
    const PoseLanes& p = ln.channel_pose[c / kLanes];
    const std::size_t l = c % kLanes;
    out[ln.channel_node[c]] = RigTForm(Vec3(p.tx[l], p.ty[l], p.tz[l]), Quat(p.qw[l], p.qx[l], p.qy[l], p.qz[l]));
  }
}

Frame frame_at_step(const AnimationSnapshot& snapshot, const SegmentTiming& timing, std::int64_t k) {
  snapshot.prefetch_segment(timing.segment_hint(k));
  Frame out(snapshot.nodes());
  if (!snapshot.has_gaps()) {
    snapshot.sample(timing.t_at(k), out);
    return out;
  }
  snapshot.sample_full_nodes(timing.t_at(k), out);
  snapshot.sample_channels(static_cast<double>(k), timing, out);
  return out;
}

struct LocalToWorld::Lanes {
  std::vector<PoseLanes> pose;
  std::vector<MatrixLanes> matrices;
  std::vector<WorldColumns> worlds;  // scratch: world matrices, parents first
};

LocalToWorld::LocalToWorld(const Rig& rig, Vectors vectors)
    : parents_(rig.parents), avx2_(vectors == Vectors::best && avx2_available()), lanes_(std::make_unique<Lanes>()) {
  if (rig.scales.size() != rig.parents.size()) throw std::logic_error("LocalToWorld: a scale per node");
  const std::size_t n = parents_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (parents_[i] >= static_cast<int>(i)) throw std::logic_error("LocalToWorld: parents come first");
  }
  lanes_->pose.assign(groups_of(n), PoseLanes{});  // lanes past the last node stay zero
  lanes_->matrices.assign(groups_of(n), MatrixLanes{});
  lanes_->worlds.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& scale = rig.scales[i];
    MatrixLanes& m = lanes_->matrices[i / kLanes];
    m.sx[i % kLanes] = scale.x, m.sy[i % kLanes] = scale.y, m.sz[i % kLanes] = scale.z;
  }
}

LocalToWorld::~LocalToWorld() = default;
LocalToWorld::LocalToWorld(LocalToWorld&&) noexcept = default;
LocalToWorld& LocalToWorld::operator=(LocalToWorld&&) noexcept = default;

void LocalToWorld::run(std::span<const RigTForm> local, std::span<glm::mat4> world, const Sampler* from) {
  const std::size_t count = parents_.size();
  if (local.size() != count || world.size() != count) throw std::logic_error("LocalToWorld: not one slot per node");
  const bool in_lanes = from && from->lanes_hold_pose_ && from->nodes() == count;
  const WorldWork work{in_lanes ? nullptr : local.data(),
                       in_lanes ? from->lanes_->pose.data() : lanes_->pose.data(),
                       lanes_->pose.data(),
                       lanes_->matrices.data(),
                       lanes_->pose.size(),
                       parents_.data(),
                       lanes_->worlds.data(),
                       world.data(),
                       count};
  (avx2_ ? world_avx2 : world_baseline)(work);
}

}  // namespace kf
