#pragma once
// Characters built in code, as glTF binaries (GLB): the mannequin Keyframer ships, and generated rigs for the
// benchmarks. The same arguments give the same bytes.
#include <string>

#include <glm/glm.hpp>

namespace kf {

struct Joint {
  std::string name;
  std::string parent;  // "": the skeleton's root
  glm::vec3 at;        // rest position, world
};

// assets/characters/mannequin.glb: 16 joints with .L / .R names standing in rest on y = 0, facing +z, arms out
// along x; one mesh of tapered tubes (and a ball of a head) skinned to them with weights blended across each joint;
// an 8 x 8 checked texture; a camera node, "front_camera", beside it.
std::string mannequin_glb();

// A rig of `joints` joints (a spine, then four limbs) and one skinned mesh of a tube per joint, each of `sides`
// faces around and `rings` along: 2 * sides * (rings + 1) triangles a joint. No camera; the mannequin's checked
// texture when `textured`.
std::string generated_rig_glb(int joints, int sides, int rings, bool textured = false);

}  // namespace kf
