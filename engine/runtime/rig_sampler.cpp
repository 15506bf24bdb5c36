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
  // slerp(q0, q1, a)'s work that does not depend on a (engine/math/rigtform.cpp), once for the segment.
  const std::span<const RigTForm> k0 = snapshot_->keyframe_rbts(i), k1 = snapshot_->keyframe_rbts(i + 1);
  for (std::size_t n = 0; n < parents_.size(); ++n) {
    const Quat& q0 = k0[n].r;
    const Quat& q1 = k1[n].r;
    t0x_[n] = k0[n].t.x, t0y_[n] = k0[n].t.y, t0z_[n] = k0[n].t.z;
    t1x_[n] = k1[n].t.x, t1y_[n] = k1[n].t.y, t1z_[n] = k1[n].t.z;
    qw_[n] = q0.w, qx_[n] = q0.x, qy_[n] = q0.y, qz_[n] = q0.z;
    double w = q1.w * q0.w + q1.x * q0.x + q1.y * q0.y + q1.z * q0.z;
    double x = -q1.w * q0.x + q1.x * q0.w - q1.y * q0.z + q1.z * q0.y;
    double y = -q1.w * q0.y + q1.x * q0.z + q1.y * q0.w - q1.z * q0.x;
    double z = -q1.w * q0.z - q1.x * q0.y + q1.y * q0.x + q1.z * q0.w;
    const double sign = std::copysign(1.0, w);
    w *= sign;
    x *= sign;
    y *= sign;
    z *= sign;
    const double s2 = x * x + y * y + z * z;
    dx_[n] = x, dy_[n] = y, dz_[n] = z;
    if (s2 == 0.0) {
      ds_[n] = 0.0;
      dh_[n] = 0.0;
      continue;
    }
    const double s = std::sqrt(s2);
    ds_[n] = s;
    dh_[n] = w < 0.7 ? std::acos(w) : std::asin(s);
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
      const double s = ds_[n];
      if (s == 0.0) {
        out.r = Quat(qw_[n], qx_[n], qy_[n], qz_[n]);
        continue;
      }
      double sn, cs;
      ::sincos(alpha * dh_[n], &sn, &cs);
      const double f = sn / s;
      const double pw = cs, px = dx_[n] * f, py = dy_[n] * f, pz = dz_[n] * f;
      const double w0 = qw_[n], x0 = qx_[n], y0 = qy_[n], z0 = qz_[n];
      out.r = Quat(pw * w0 - px * x0 - py * y0 - pz * z0, pw * x0 + px * w0 + py * z0 - pz * y0,
                   pw * y0 - px * z0 + py * w0 + pz * x0, pw * z0 + px * y0 - py * x0 + pz * w0);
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
