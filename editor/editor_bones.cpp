// Bones ('b', docs/manual.md, "A scene of your own"): a line from each joint of a skin to each child joint and a
// dot at each joint, over the meshes in the arcball's green; with bones shown, a pick within 6 pixels of a dot
// picks that joint first.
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
}  // namespace

std::vector<std::size_t> Editor::bone_joints() const {
  std::set<std::size_t> joints;
  if (scene_.meshes) {
    for (const MeshSkin& skin : scene_.meshes->skins) joints.insert(skin.joints.begin(), skin.joints.end());
  }
  return {joints.begin(), joints.end()};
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
  ik_.bone_lines.clear();
  if (!ik_.show_bones) return;
  const std::vector<std::size_t> joints = bone_joints();
  const std::set<std::size_t> is_joint(joints.begin(), joints.end());
  const RigTForm eye = eye_world();
  const double fovy = frustum_fovy_degrees(width_, height_);
  for (const std::size_t j : joints) {
    const Vec3 at = draws_.placements[j].rigid.t;
    const int p = scene_.parents[j];
    if (p >= 0 && is_joint.count(static_cast<std::size_t>(p))) {
      ik_.bone_lines.push_back({glm::vec3(draws_.placements[static_cast<std::size_t>(p)].rigid.t), glm::vec3(at)});
    }
    // The dot: a small ring facing the eye, kDotPixels across on screen.
    const Vec3 in_eye = inv(eye).apply_to_point(at);
    if (in_eye.z >= 0.0) continue;
    const double r = kDotPixels * screen_to_eye_scale(in_eye.z, fovy, height_);
    std::vector<glm::vec3> ring;
    for (int k = 0; k <= kDotSegments; ++k) {
      const double a = 2.0 * M_PI * k / kDotSegments;
      ring.emplace_back(eye.apply_to_point(in_eye + Vec3(r * std::cos(a), r * std::sin(a), 0.0)));
      if (k % 2 == 0) ring.emplace_back(eye.apply_to_point(in_eye));  // spokes fill it
      ring.emplace_back(eye.apply_to_point(in_eye + Vec3(r * std::cos(a), r * std::sin(a), 0.0)));
    }
    ik_.bone_lines.push_back(std::move(ring));
  }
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
