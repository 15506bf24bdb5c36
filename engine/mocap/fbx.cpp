#include "engine/mocap/fbx.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <map>

#include "engine/anim/animation_file.h"
#include "engine/scene/scene.h"

namespace kf {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw MotionFileError(path + ": " + what); }

Quat to_quat(const aiQuaternion& q) { return glm::normalize(Quat(q.w, q.x, q.y, q.z)); }
Vec3 to_vec(const aiVector3D& v) { return {v.x, v.y, v.z}; }

// A channel's value at `ticks`: the keys either side lerped (positions) or slerped (rotations); held outside.
template <typename Key, typename Value, typename Mix>
Value key_at(const Key* keys, unsigned count, double ticks, Value rest, Value (*convert)(const decltype(Key::mValue)&),
             Mix mix) {
  if (count == 0) return rest;
  if (ticks <= keys[0].mTime) return convert(keys[0].mValue);
  if (ticks >= keys[count - 1].mTime) return convert(keys[count - 1].mValue);
  const Key* hi = std::upper_bound(keys, keys + count, ticks, [](double t, const Key& k) { return t < k.mTime; });
  const Key* lo = hi - 1;
  const double a = (ticks - lo->mTime) / (hi->mTime - lo->mTime);
  return mix(convert(lo->mValue), convert(hi->mValue), a);
}

}  // namespace

MotionTake read_fbx(const std::string& path, std::vector<std::string>* notes) {
  const std::string bytes = read_motion_bytes(path);
  Assimp::Importer importer;
  // A joint's pivots and pre- and post-rotations folded into its own transform: no `$AssimpFbx$` helper nodes.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_ANIMATIONS, true);
  // No post-processing: nothing resampled, renamed or re-rooted.
  const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), 0, "fbx");
  if (scene == nullptr || scene->mRootNode == nullptr)
    fail(path, std::string("not a readable FBX file: ") + cut_for_message(importer.GetErrorString()));
  if (scene->mNumAnimations == 0) fail(path, "no animation in the file");
  const aiAnimation& anim = *scene->mAnimations[0];

  MotionTake take;
  std::map<std::string, std::size_t> joint_of;
  // The node tree depth-first in file order, without recursion; the file's root node is folded into its children.
  struct Todo {
    const aiNode* node;
    int parent;
    aiMatrix4x4 above;  // the root's transform, for its children
  };
  std::vector<Todo> todo;
  for (unsigned i = scene->mRootNode->mNumChildren; i-- > 0;)
    todo.push_back({scene->mRootNode->mChildren[i], -1, scene->mRootNode->mTransformation});
  bool non_uniform = false;
  while (!todo.empty()) {
    const Todo t = todo.back();
    todo.pop_back();
    if (take.joints.size() >= kMaxMotionJoints) fail(path, "more than " + std::to_string(kMaxMotionJoints) + " nodes");
    aiVector3D s, p;
    aiQuaternion r;
    (t.above * t.node->mTransformation).Decompose(s, r, p);
    MotionJoint j;
    j.name = t.node->mName.C_Str();
    j.parent = t.parent;
    j.rest = RigTForm(to_vec(p), to_quat(r));
    const Vec3 scale = to_vec(s);
    j.scale = (scale.x + scale.y + scale.z) / 3.0;
    if (!uniform_scale(scale)) non_uniform = true;
    const int index = static_cast<int>(take.joints.size());
    if (!joint_of.emplace(j.name, take.joints.size()).second)
      fail(path, "two nodes are named '" + cut_for_message(j.name) + "' (joints are matched by name)");
    take.joints.push_back(std::move(j));
    for (unsigned i = t.node->mNumChildren; i-- > 0;) todo.push_back({t.node->mChildren[i], index, aiMatrix4x4()});
  }
  if (non_uniform && notes) notes->push_back("a node's scale is not uniform: its mean is used");

  // The frame grid: from the file's time 0 (or an earlier first key) to the last key, at the smallest gap between
  // key times; before its first key a channel holds it.
  std::vector<double> times;
  for (unsigned c = 0; c < anim.mNumChannels; ++c) {
    const aiNodeAnim& ch = *anim.mChannels[c];
    for (unsigned k = 0; k < ch.mNumPositionKeys; ++k) times.push_back(ch.mPositionKeys[k].mTime);
    for (unsigned k = 0; k < ch.mNumRotationKeys; ++k) times.push_back(ch.mRotationKeys[k].mTime);
  }
  for (const double t : times)
    if (!std::isfinite(t)) fail(path, "a key time is not a finite number");
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  if (times.empty()) fail(path, "animation '" + cut_for_message(anim.mName.C_Str()) + "' has no keys");
  double gap = 0;
  for (std::size_t i = 1; i < times.size(); ++i)
    gap = i == 1 ? times[1] - times[0] : std::min(gap, times[i] - times[i - 1]);
  const double ticks_per_second = anim.mTicksPerSecond > 0 ? anim.mTicksPerSecond : 25.0;
  const double origin = std::min(0.0, times.front());
  const double span = times.back() - origin;
  const double frames = gap > 0 ? std::round(span / gap) + 1 : 1;
  if (frames * static_cast<double>(take.joints.size()) > static_cast<double>(kMaxMotionNumbers))
    fail(path, "more than " + std::to_string(kMaxMotionNumbers) + " joint transforms");
  take.frames = static_cast<std::size_t>(frames);
  take.frame_time = gap > 0 ? gap / ticks_per_second : 1.0 / 60.0;
  if (!(take.frame_time > 0) || !std::isfinite(take.frame_time)) fail(path, "the key times give no frame time above 0");
  take.poses.resize(take.frames * take.joints.size());
  for (std::size_t f = 0; f < take.frames; ++f)
    for (std::size_t j = 0; j < take.joints.size(); ++j) take.poses[f * take.joints.size() + j] = take.joints[j].rest;
  bool scaled = false;
  for (unsigned c = 0; c < anim.mNumChannels; ++c) {
    const aiNodeAnim& ch = *anim.mChannels[c];
    const auto it = joint_of.find(ch.mNodeName.C_Str());
    if (it == joint_of.end()) {
      if (notes)
        notes->push_back(path + ": keys of '" + cut_for_message(ch.mNodeName.C_Str()) + "', a node the file lacks");
      continue;
    }
    for (unsigned k = 1; k < ch.mNumScalingKeys; ++k) {
      const aiVector3D d = ch.mScalingKeys[k].mValue - ch.mScalingKeys[0].mValue;
      if (d.Length() > 1e-5f) scaled = true;
    }
    const std::size_t j = it->second;
    const RigTForm rest = take.joints[j].rest;
    for (std::size_t f = 0; f < take.frames; ++f) {
      const double ticks = origin + static_cast<double>(f) * gap;
      RigTForm& pose = take.poses[f * take.joints.size() + j];
      pose.t = key_at(ch.mPositionKeys, ch.mNumPositionKeys, ticks, rest.t, to_vec,
                      [](const Vec3& a, const Vec3& b, double u) { return lerp(a, b, u); });
      pose.r = key_at(ch.mRotationKeys, ch.mNumRotationKeys, ticks, rest.r, to_quat,
                      [](const Quat& a, const Quat& b, double u) { return slerp(a, b, u); });
    }
  }
  // The root: the topmost joint whose translation moves (joints are in pre-order, so the first found).
  for (std::size_t j = 0; j < take.joints.size(); ++j) {
    bool moves = false;
    for (std::size_t f = 1; f < take.frames && !moves; ++f)
      moves = glm::length(take.local(f, j).t - take.local(0, j).t) > 1e-9 * (1.0 + glm::length(take.local(0, j).t));
    if (moves) {
      take.root = j;
      break;
    }
  }
  if (scaled && notes) notes->push_back("scale keys are not read (Keyframer keys rotation and translation)");
  if (notes && scene->mMetaData) {
    double unit = 0;
    float unit_f = 0;
    if (scene->mMetaData->Get("UnitScaleFactor", unit) ||
        (scene->mMetaData->Get("UnitScaleFactor", unit_f) && (unit = unit_f) > 0))
      notes->push_back("units: one file unit is " + format_double(unit) +
                       " cm (retargeting uses ratios of heights, so any unit serves)");
  }
  return take;
}

}  // namespace kf
