#include "engine/runtime/rig_sampler.h"

#include <cmath>
#include <stdexcept>

namespace kf {

RigSampler::RigSampler(const AnimationSnapshot& snapshot, const SegmentTiming& timing, const Scene& scene)
    : snapshot_(&snapshot), timing_(&timing), parents_(scene.parents) {
  if (!snapshot.playable() || snapshot.nodes() != scene.rbt_nodes.size())
    throw std::logic_error("RigSampler: the snapshot is not a playable animation of the scene");
  const std::size_t n = parents_.size();
  for (const auto& node : scene.rbt_nodes) {
    scales_.push_back(node->scale());
    scaled_.push_back(node->scale() != Vec3(1.0) ? 1 : 0);
    any_scale_ = any_scale_ || scaled_.back();
  }
  if (any_scale_) world_matrix_.resize(n);
  for (std::vector<double>* v :
       {&t0x_, &t0y_, &t0z_, &t1x_, &t1y_, &t1z_, &qw_, &qx_, &qy_, &qz_, &dx_, &dy_, &dz_, &ds_, &dh_})
    v->assign(n, 0.0);
  world_rigid_.resize(n);
}

void RigSampler::enter_segment(int i) {
  // slerp's half that does not depend on alpha (engine/math/rigtform.h), once for the segment.
  const std::span<const RigTForm> k0 = snapshot_->keyframe_rbts(i), k1 = snapshot_->keyframe_rbts(i + 1);
  for (std::size_t n = 0; n < parents_.size(); ++n) {
    const Quat& q0 = k0[n].r;
    t0x_[n] = k0[n].t.x, t0y_[n] = k0[n].t.y, t0z_[n] = k0[n].t.z;
    t1x_[n] = k1[n].t.x, t1y_[n] = k1[n].t.y, t1z_[n] = k1[n].t.z;
    qw_[n] = q0.w, qx_[n] = q0.x, qy_[n] = q0.y, qz_[n] = q0.z;
    const SlerpDelta d = slerp_delta(q0, k1[n].r);
    dx_[n] = d.x, dy_[n] = d.y, dz_[n] = d.z, ds_[n] = d.s, dh_[n] = d.half_angle;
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
  if (i == snapshot_->n() - 1 || snapshot_->mode() != Interpolation::linear) {
    snapshot_->sample(t, local);
  } else {
    if (i != cached_) enter_segment(i);
    const double beta = 1.0 - alpha;
    for (std::size_t n = 0; n < count; ++n) {
      RigTForm& out = local[n];
      out.t =
          Vec3(beta * t0x_[n] + alpha * t1x_[n], beta * t0y_[n] + alpha * t1y_[n], beta * t0z_[n] + alpha * t1z_[n]);
      out.r = slerp_turn({dx_[n], dy_[n], dz_[n], ds_[n], dh_[n]}, Quat(qw_[n], qx_[n], qy_[n], qz_[n]), alpha);
    }
  }
  // World matrices, parents first. Without file scales: the rigid worlds composed in doubles, each matrix
  // written once in floats. With any: T R S matrices multiplied down the tree, as glTF has it.
  if (any_scale_) {
    for (std::size_t n = 0; n < count; ++n) {
      const int p = parents_[n];
      glm::dmat4 m = rigtform_to_matrix(local[n]);
      if (scaled_[n])
        m = m * glm::dmat4(glm::dvec4(scales_[n].x, 0, 0, 0), glm::dvec4(0, scales_[n].y, 0, 0),
                           glm::dvec4(0, 0, scales_[n].z, 0), glm::dvec4(0, 0, 0, 1));
      world_matrix_[n] = p < 0 ? m : world_matrix_[static_cast<std::size_t>(p)] * m;
      world[n] = glm::mat4(world_matrix_[n]);
    }
    return;
  }
  for (std::size_t n = 0; n < count; ++n) {
    const int p = parents_[n];
    RigTForm& w = world_rigid_[n];
    w = p < 0 ? local[n] : world_rigid_[static_cast<std::size_t>(p)] * local[n];
    const Quat& q = w.r;
    const double xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
    const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
    const double wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
    glm::mat4& m = world[n];
    m[0] = glm::vec4(static_cast<float>(1.0 - 2.0 * (yy + zz)), static_cast<float>(2.0 * (xy + wz)),
                     static_cast<float>(2.0 * (xz - wy)), 0.0f);
    m[1] = glm::vec4(static_cast<float>(2.0 * (xy - wz)), static_cast<float>(1.0 - 2.0 * (xx + zz)),
                     static_cast<float>(2.0 * (yz + wx)), 0.0f);
    m[2] = glm::vec4(static_cast<float>(2.0 * (xz + wy)), static_cast<float>(2.0 * (yz - wx)),
                     static_cast<float>(1.0 - 2.0 * (xx + yy)), 0.0f);
    m[3] = glm::vec4(static_cast<float>(w.t.x), static_cast<float>(w.t.y), static_cast<float>(w.t.z), 1.0f);
  }
}

}  // namespace kf
