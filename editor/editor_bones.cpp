// Bones ('b', docs/manual.md, "A scene of your own"): a line from each joint of a skin to each child joint and a
// dot at each joint, over the meshes in the arcball's green; with bones shown, a pick within 6 pixels of a dot
// picks that joint first.
#include <array>
#include <cmath>
#include <set>

#include "editor/editor.h"
#include "engine/math/arcball.h"
#include "engine/render/frame_renderer.h"

namespace kf {

namespace {
constexpr double kDotPixels = 3.0;   // a dot's radius on screen
constexpr double kPickPixels = 6.0;  // a click this close to a dot picks its joint
constexpr int kDotSegments = 12;
// A dot's line: for each of its kDotSegments + 1 ring points the point twice, and the centre after every other one.
constexpr std::size_t kRingPoints = 2 * (kDotSegments + 1) + kDotSegments / 2 + 1;
}  // namespace

void Editor::find_bone_joints() {
  std::set<std::size_t> joints;
  if (scene_.meshes) {
    for (const MeshSkin& skin : scene_.meshes->skins) joints.insert(skin.joints.begin(), skin.joints.end());
  }
  ik_.joints.assign(joints.begin(), joints.end());
  ik_.is_joint.assign(scene_.rbt_nodes.size(), 0);
  for (const std::size_t j : ik_.joints) ik_.is_joint.at(j) = 1;
}

void Editor::key_bones() {
  if (bone_joints().empty()) {
    ik_.show_bones = false;
    return say("b: this scene has no skin, so no bones to show");
  }
  ik_.show_bones = !ik_.show_bones;
  say(std::string("bones: ") + (ik_.show_bones ? "shown" : "hidden"));
}

void Editor::add_bones_overlay(FrameDesc& desc) {
  // Each frame refills the lines in place: a line's memory is kept for the next frame (a drag on a big rig draws
  // hundreds of them a frame).
  std::size_t used = 0;
  const auto next_line = [&]() -> std::vector<glm::vec3>& {
    if (used == ik_.bone_lines.size()) ik_.bone_lines.emplace_back();
    std::vector<glm::vec3>& line = ik_.bone_lines[used++];
    line.clear();
    return line;
  };
  if (ik_.show_bones) {
    // The dot's ring points on the unit circle (the same cosines and sines every frame, made once).
    static const std::array<std::array<double, 2>, kDotSegments + 1> circle = [] {
      std::array<std::array<double, 2>, kDotSegments + 1> c{};
      for (int k = 0; k <= kDotSegments; ++k) {
        const double a = 2.0 * M_PI * k / kDotSegments;
        c[static_cast<std::size_t>(k)] = {std::cos(a), std::sin(a)};
      }
      return c;
    }();
    const std::vector<std::size_t>& joints = bone_joints();
    const RigTForm eye = eye_world();
    const RigTForm to_eye = inv(eye);
    const double fovy = frustum_fovy_degrees(width_, height_);
    for (const std::size_t j : joints) {
      const Vec3 at = draws_.placements[j].rigid.t;
      const int p = scene_.parents[j];
      if (p >= 0 && ik_.is_joint[static_cast<std::size_t>(p)]) {
        std::vector<glm::vec3>& bone = next_line();
        bone.emplace_back(draws_.placements[static_cast<std::size_t>(p)].rigid.t);
        bone.emplace_back(at);
      }
      // The dot: a small ring facing the eye, kDotPixels across on screen.
      const Vec3 in_eye = to_eye.apply_to_point(at);
      if (in_eye.z >= 0.0) continue;
      const double r = kDotPixels * screen_to_eye_scale(in_eye.z, fovy, height_);
      std::vector<glm::vec3>& ring = next_line();
      // Each point written a component at a time from the doubles (a float3 made first and then copied is read
      // back before its stores land: the frame's slowest instruction on a big rig).
      ring.resize(kRingPoints);
      std::size_t i = 0;
      const auto put = [&](const Vec3& point) {
        glm::vec3& out = ring[i++];
        out.x = static_cast<float>(point.x);
        out.y = static_cast<float>(point.y);
        out.z = static_cast<float>(point.z);
      };
      const Vec3 centre = eye.apply_to_point(in_eye);
      for (int k = 0; k <= kDotSegments; ++k) {
        const auto& [c, s] = circle[static_cast<std::size_t>(k)];
        const Vec3 rim = eye.apply_to_point(in_eye + Vec3(r * c, r * s, 0.0));
        put(rim);
        if (k % 2 == 0) put(centre);  // spokes fill it
        put(rim);
      }
    }
  }
  ik_.bone_lines.resize(used);
  for (const std::vector<glm::vec3>& line : ik_.bone_lines) desc.lines.push_back({&line, kArcballColour, true});
}

SgRbtNode* Editor::bone_at(int x, int y) const {
  if (!ik_.show_bones) return nullptr;
  std::vector<WorldPlacement> placements;
  world_placements(scene_, placements);
  const RigTForm eye = eye_world();
  const double fovy = frustum_fovy_degrees(width_, height_);
  const glm::dvec2 click(x, height_ - 1 - y);  // y up, as eye_to_screen gives
  SgRbtNode* best = nullptr;
  double best_distance = kPickPixels;
  for (const std::size_t j : bone_joints()) {
    const auto at = eye_to_screen(inv(eye).apply_to_point(placements[j].rigid.t), fovy, width_, height_);
    if (!at) continue;
    const double d = glm::length(*at - click);
    if (d <= best_distance) {
      best_distance = d;
      best = scene_.rbt_nodes[j].get();
    }
  }
  return best;
}

}  // namespace kf
