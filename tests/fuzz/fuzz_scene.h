#pragma once
// The scene reader's fuzz check (fuzz_scene.cpp; the corpus test replays it): a glTF file read as a scene of your
// own (engine/scene/gltf_scene.h). Whatever the input, it throws SceneFileError (one line naming the file) or gives
// a scene whose every index is in range (parents before children, vertex indices, joints, skins, materials, images)
// and whose draws collect without fault, for the scene and for a copy of it (Scene::clone) posed otherwise, and whose
// sky camera stands at a finite place. And it exports (tools/gltf/scene_export.h, as .gltf and .glb, with four
// keyframes that move every node) into a file that reads back as a scene of the same nodes, names, meshes, skins,
// materials and images.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/anim/scene_frame.h"
#include "engine/scene/gltf_scene.h"
#include "tools/gltf/scene_export.h"

namespace kf::fuzz {

// The export of `scene` (read from `bytes`) reads back: the same nodes in the same order with the same names, the
// same counts of primitives, instances, skins, materials and images.
inline void check_export(const std::string& bytes, const Scene& scene) {
  Animation anim;
  const Frame rest = frame_from_scene(scene.rbt_nodes);
  for (int k = 0; k < 4; ++k) {
    Frame f = rest;
    for (std::size_t i = 2; i < f.size(); ++i) {
      f[i].r = glm::normalize(f[i].r * Quat(1.0, 0.05 * k, 0.0, 0.0));
      f[i].t += Vec3(0.0, 0.01 * k, 0.0);
    }
    anim.keyframes.push_back(f);
  }
  const std::vector<std::string> names = scene.node_names();
  for (const bool glb : {false, true}) {
    const std::string out_path = glb ? "fuzz-nowhere/out.glb" : "fuzz-nowhere/out.gltf";
    std::vector<std::uint8_t> out;
    try {
      out = scene_gltf_bytes_from(bytes, scene, anim, 2, "fuzzed", glb, out_path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "the export failed: %s\n", e.what());
      std::abort();  // a file that opened exports
    }
    Scene back;
    try {
      back = parse_gltf_scene(std::string(out.begin(), out.end()), out_path);
    } catch (const SceneFileError& e) {
      std::fprintf(stderr, "the export does not read back: %s\n", e.what());
      std::abort();  // and reads back
    }
    const MeshSet& a = *scene.meshes;
    const MeshSet& b = *back.meshes;
    if (back.node_names() != names || back.parents != scene.parents || back.gltf_nodes != scene.gltf_nodes ||
        a.primitives.size() != b.primitives.size() || a.instances.size() != b.instances.size() ||
        a.skins.size() != b.skins.size() || a.materials.size() != b.materials.size() ||
        a.images.size() != b.images.size())
      std::abort();
  }
}

inline int check_scene(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  Scene scene;
  try {
    scene = parse_gltf_scene(bytes, "fuzz-nowhere/fuzz.gltf");
  } catch (const SceneFileError& e) {
    const std::string m = e.what();
    if (m.rfind("fuzz-nowhere/fuzz.gltf", 0) != 0 || m.find('\n') != std::string::npos) std::abort();
    return 0;
  }
  const std::size_t n = scene.rbt_nodes.size();
  if (n < 2 || scene.parents.size() != n || scene.gltf_nodes.size() != n || scene.eyes.empty()) std::abort();
  for (std::size_t i = 0; i < n; ++i) {
    if (scene.parents[i] >= static_cast<int>(i)) std::abort();  // parents come first in the frame
  }
  const MeshSet& set = *scene.meshes;
  for (const MeshPrimitive& p : set.primitives) {
    if (p.indices.size() % 3) std::abort();
    for (const std::uint32_t k : p.indices)
      if (k >= p.vertices.size()) std::abort();
    if (p.material >= static_cast<int>(set.materials.size())) std::abort();
  }
  for (const MeshMaterial& m : set.materials)
    if (m.image >= static_cast<int>(set.images.size())) std::abort();
  for (const MeshImage& image : set.images)
    if (image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
      std::abort();
  for (const MeshInstance& inst : set.instances) {
    if (inst.node >= n || inst.skin >= static_cast<int>(set.skins.size())) std::abort();
    const std::size_t joints = inst.skin >= 0 ? set.skins[static_cast<std::size_t>(inst.skin)].joints.size() : 1;
    for (const std::size_t p : inst.primitives) {
      if (p >= set.primitives.size()) std::abort();
      for (const MeshVertex& v : set.primitives[p].vertices)
        for (const std::uint32_t j : v.joints)
          if (j >= joints) std::abort();
    }
  }
  SceneDraws draws;
  collect_scene_draws(scene, draws);
  // A copy, every node turned a little: its own nodes, the same meshes, draws that collect as the scene's do.
  Scene copy = scene.clone();
  if (copy.rbt_nodes.size() != n || copy.meshes != scene.meshes) std::abort();
  for (std::size_t i = 2; i < n; ++i) {
    RigTForm r = copy.rbt_nodes[i]->rbt();
    r.r = glm::normalize(r.r * Quat(0.99, 0.1, 0.0, 0.0));
    copy.rbt_nodes[i]->set_rbt(r);
  }
  SceneDraws copied;
  collect_scene_draws(copy, copied);
  if (copied.meshes.size() != draws.meshes.size() || copied.items.size() != draws.items.size()) std::abort();
  const Vec3 sky = scene.sky->rbt().t;
  if (!std::isfinite(sky.x) || !std::isfinite(sky.y) || !std::isfinite(sky.z)) std::abort();
  if (draws.meshes.empty() != set.instances.empty() && !set.primitives.empty()) {
    bool any = false;
    for (const MeshInstance& inst : set.instances) any = any || !inst.primitives.empty();
    if (any) std::abort();
  }
  check_export(bytes, scene);
  return 0;
}

}  // namespace kf::fuzz
