#include "engine/mocap/motion_take.h"

#include <algorithm>
#include <cctype>
#include <limits>

#include "engine/mocap/bvh.h"
#include "engine/mocap/fbx.h"

namespace kf {

namespace {

std::string lower_extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

void MotionTake::sample(double seconds, std::vector<RigTForm>& out) const {
  const std::size_t n = joints.size();
  out.resize(n);
  const double f = std::clamp(seconds / frame_time, 0.0, static_cast<double>(frames - 1));
  const auto f0 = static_cast<std::size_t>(f);
  const std::size_t f1 = std::min(f0 + 1, frames - 1);
  const double a = f - static_cast<double>(f0);
  for (std::size_t j = 0; j < n; ++j) {
    const RigTForm& p = local(f0, j);
    if (a == 0.0 || f1 == f0) {
      out[j] = p;
      continue;
    }
    const RigTForm& q = local(f1, j);
    out[j] = RigTForm(lerp(p.t, q.t, a), slerp(p.r, q.r, a));
  }
}

void MotionTake::world(const std::vector<RigTForm>& local_rbts, std::vector<RigTForm>& out,
                       std::vector<double>* scales_out) const {
  out.resize(joints.size());
  std::vector<double> own;
  std::vector<double>& scales = scales_out ? *scales_out : own;
  scales.resize(joints.size());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const int p = joints[j].parent;
    if (p < 0) {
      out[j] = local_rbts[j];
      scales[j] = joints[j].scale;
      continue;
    }
    const RigTForm& w = out[static_cast<std::size_t>(p)];
    const double s = scales[static_cast<std::size_t>(p)];
    out[j] = RigTForm(w.t + w.r * (s * local_rbts[j].t), w.r * local_rbts[j].r);
    scales[j] = s * joints[j].scale;
  }
}

std::vector<RigTForm> MotionTake::rest() const {
  std::vector<RigTForm> out;
  out.reserve(joints.size());
  for (const MotionJoint& j : joints) out.push_back(j.rest);
  return out;
}

double MotionTake::lowest_rest_y() const {
  std::vector<RigTForm> w;
  std::vector<double> scales;
  world(rest(), w, &scales);
  double low = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    low = std::min(low, w[j].t.y);
    for (const Vec3& e : joints[j].end_sites) low = std::min(low, w[j].apply_to_point(scales[j] * e).y);
  }
  return low;
}

std::string read_motion_bytes(const std::string& path) {
  try {
    return read_file(path);
  } catch (const FileError& e) {
    throw MotionFileError(e.what());
  }
}

bool is_motion_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".bvh" || ext == ".fbx";
}

MotionTake read_motion_file(const std::string& path, std::vector<std::string>* notes) {
  if (lower_extension(path) == ".fbx") return read_fbx(path, notes);
  return parse_bvh(read_motion_bytes(path), path);
}

}  // namespace kf
