// The characters Keyframer builds in code (tools/characters/characters.h).
#include "tools/characters/characters.h"

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "engine/image/image.h"
#include "tools/gltf/gltf_builder.h"

namespace kf {

namespace {

using json = nlohmann::json;

int joint_index(const std::vector<Joint>& joints, const std::string& name) {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (name == joints[i].name) return static_cast<int>(i);
  return -1;
}

struct Mesh {
  std::vector<float> positions, normals, uvs, weights;
  std::vector<std::uint16_t> joints;
  std::vector<std::uint32_t> indices;

  std::uint32_t vertex(const glm::vec3& p, const glm::vec3& n, const glm::vec2& uv, const int (&j)[4],
                       const float (&w)[4]) {
    const auto index = static_cast<std::uint32_t>(positions.size() / 3);
    positions.insert(positions.end(), {p.x, p.y, p.z});
    normals.insert(normals.end(), {n.x, n.y, n.z});
    uvs.insert(uvs.end(), {uv.x, uv.y});
    for (int k = 0; k < 4; ++k) {
      joints.push_back(static_cast<std::uint16_t>(j[k]));
      weights.push_back(w[k]);
    }
    return index;
  }
};

// Two unit vectors perpendicular to `axis` and to each other.
void basis(const glm::vec3& axis, glm::vec3& u, glm::vec3& v) {
  const glm::vec3 helper = std::abs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  u = glm::normalize(glm::cross(axis, helper));
  v = glm::cross(axis, u);
}

// A tube of `sides` faces from a to b, radii r0 to r1, ends closed, skinned to `self`; the first and last fifth
// blend half way into `parent` and `child` (where there is one), so the joints bend smoothly.
void tube(Mesh& m, glm::vec3 a, glm::vec3 b, float r0, float r1, int self, int parent, int child, int sides,
          int rings) {
  const float fsides = static_cast<float>(sides), frings = static_cast<float>(rings);
  const glm::vec3 axis = glm::normalize(b - a);
  glm::vec3 u, v;
  basis(axis, u, v);
  std::vector<std::uint32_t> ring_start;
  auto weights_at = [&](float s, int(&j)[4], float(&w)[4]) {
    j[0] = self;
    w[0] = 1.0f;
    j[1] = j[2] = j[3] = 0;
    w[1] = w[2] = w[3] = 0.0f;
    if (s < 0.2f && parent >= 0) {
      const float share = 0.5f * (1.0f - s / 0.2f);
      j[1] = parent;
      w[1] = share;
      w[0] = 1.0f - share;
    } else if (s > 0.8f && child >= 0) {
      const float share = 0.5f * ((s - 0.8f) / 0.2f);
      j[1] = child;
      w[1] = share;
      w[0] = 1.0f - share;
    }
  };
  for (int r = 0; r <= rings; ++r) {
    const float s = static_cast<float>(r) / frings;
    const glm::vec3 c = a + (b - a) * s;
    const float radius = r0 + (r1 - r0) * s;
    int j[4];
    float w[4];
    weights_at(s, j, w);
    ring_start.push_back(static_cast<std::uint32_t>(m.positions.size() / 3));
    for (int k = 0; k <= sides; ++k) {
      const float angle = 6.2831853f * static_cast<float>(k) / fsides;
      const glm::vec3 n = std::cos(angle) * u + std::sin(angle) * v;
      m.vertex(c + radius * n, n, {static_cast<float>(k) / fsides, s}, j, w);
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int k = 0; k < sides; ++k) {
      const auto i0 = ring_start[static_cast<std::size_t>(r)] + static_cast<std::uint32_t>(k);
      const auto i1 = ring_start[static_cast<std::size_t>(r + 1)] + static_cast<std::uint32_t>(k);
      // Counter-clockwise seen from outside.
      m.indices.insert(m.indices.end(), {i0, static_cast<std::uint32_t>(i0 + 1), i1});
      m.indices.insert(m.indices.end(), {static_cast<std::uint32_t>(i0 + 1), static_cast<std::uint32_t>(i1 + 1), i1});
    }
  }
  // The two ends: a fan about a centre vertex.
  for (int end = 0; end < 2; ++end) {
    const float s = end ? 1.0f : 0.0f;
    const glm::vec3 c = end ? b : a;
    const float radius = end ? r1 : r0;
    const glm::vec3 n = end ? axis : -axis;
    int j[4];
    float w[4];
    weights_at(s, j, w);
    const std::uint32_t centre = m.vertex(c, n, {0.5f, s}, j, w);
    std::vector<std::uint32_t> rim;
    for (int k = 0; k <= sides; ++k) {
      const float angle = 6.2831853f * static_cast<float>(k) / fsides;
      rim.push_back(m.vertex(c + radius * (std::cos(angle) * u + std::sin(angle) * v), n,
                             {static_cast<float>(k) / fsides, s}, j, w));
    }
    for (int k = 0; k < sides; ++k) {
      const std::uint32_t p = rim[static_cast<std::size_t>(k)], q = rim[static_cast<std::size_t>(k + 1)];
      if (end) m.indices.insert(m.indices.end(), {centre, p, q});
      else m.indices.insert(m.indices.end(), {centre, q, p});
    }
  }
}

// A ball about c, skinned to `self`.
void ball(Mesh& m, glm::vec3 c, float radius, int self) {
  constexpr int slices = 14, stacks = 8;
  const int j[4] = {self, 0, 0, 0};
  const float w[4] = {1, 0, 0, 0};
  const auto first = static_cast<std::uint32_t>(m.positions.size() / 3);
  for (int i = 0; i <= stacks; ++i) {
    const float phi = 3.14159265f * static_cast<float>(i) / stacks;
    for (int k = 0; k <= slices; ++k) {
      const float theta = 6.2831853f * static_cast<float>(k) / slices;
      const glm::vec3 n(std::sin(phi) * std::sin(theta), std::cos(phi), std::sin(phi) * std::cos(theta));
      m.vertex(c + radius * n, n, {static_cast<float>(k) / slices, static_cast<float>(i) / stacks}, j, w);
    }
  }
  for (int i = 0; i < stacks; ++i) {
    for (int k = 0; k < slices; ++k) {
      const auto a = first + static_cast<std::uint32_t>(i * (slices + 1) + k);
      const auto b = static_cast<std::uint32_t>(a + slices + 1);
      m.indices.insert(m.indices.end(), {a, b, static_cast<std::uint32_t>(a + 1)});
      m.indices.insert(m.indices.end(), {static_cast<std::uint32_t>(a + 1), b, static_cast<std::uint32_t>(b + 1)});
    }
  }
}

// In frame order (depth first, children in this order).
const std::vector<Joint> kJoints = {
    {"hips", "", {0.0f, 1.0f, 0.0f}},
    {"spine", "hips", {0.0f, 1.2f, 0.0f}},
    {"neck", "spine", {0.0f, 1.5f, 0.0f}},
    {"head", "neck", {0.0f, 1.6f, 0.0f}},
    {"upper_arm.L", "spine", {0.2f, 1.45f, 0.0f}},
    {"forearm.L", "upper_arm.L", {0.48f, 1.45f, 0.0f}},
    {"hand.L", "forearm.L", {0.74f, 1.45f, 0.0f}},
    {"upper_arm.R", "spine", {-0.2f, 1.45f, 0.0f}},
    {"forearm.R", "upper_arm.R", {-0.48f, 1.45f, 0.0f}},
    {"hand.R", "forearm.R", {-0.74f, 1.45f, 0.0f}},
    {"thigh.L", "hips", {0.1f, 0.95f, 0.0f}},
    {"shin.L", "thigh.L", {0.1f, 0.52f, 0.0f}},
    {"foot.L", "shin.L", {0.1f, 0.08f, 0.0f}},
    {"thigh.R", "hips", {-0.1f, 0.95f, 0.0f}},
    {"shin.R", "thigh.R", {-0.1f, 0.52f, 0.0f}},
    {"foot.R", "shin.R", {-0.1f, 0.08f, 0.0f}},
};
int joint_index(const std::string& name) { return joint_index(kJoints, name); }

Mesh mannequin_body() {
  Mesh m;
  auto at = [](const std::string& name) { return kJoints[static_cast<std::size_t>(joint_index(name))].at; };
  auto J = [](const std::string& name) { return joint_index(name); };
  tube(m, at("hips") + glm::vec3(0, -0.08f, 0), at("spine"), 0.13f, 0.12f, J("hips"), -1, J("spine"), 10, 6);
  tube(m, at("spine"), at("neck"), 0.12f, 0.15f, J("spine"), J("hips"), J("neck"), 10, 6);
  tube(m, at("neck"), at("head"), 0.05f, 0.05f, J("neck"), J("spine"), J("head"), 10, 6);
  ball(m, at("head") + glm::vec3(0, 0.11f, 0), 0.12f, J("head"));
  for (const char* side : {"L", "R"}) {
    const std::string s = std::string(".") + side;
    auto A = [&](const char* n) { return at(n + s); };
    auto I = [&](const char* n) { return J(n + s); };
    const float x = side[0] == 'L' ? 1.0f : -1.0f;
    tube(m, A("upper_arm"), A("forearm"), 0.055f, 0.048f, I("upper_arm"), J("spine"), I("forearm"), 10, 6);
    tube(m, A("forearm"), A("hand"), 0.048f, 0.04f, I("forearm"), I("upper_arm"), I("hand"), 10, 6);
    tube(m, A("hand"), A("hand") + glm::vec3(0.14f * x, 0, 0), 0.04f, 0.03f, I("hand"), I("forearm"), -1, 10, 6);
    tube(m, A("thigh"), A("shin"), 0.075f, 0.06f, I("thigh"), J("hips"), I("shin"), 10, 6);
    tube(m, A("shin"), A("foot"), 0.06f, 0.045f, I("shin"), I("thigh"), I("foot"), 10, 6);
    tube(m, A("foot") + glm::vec3(0, -0.03f, -0.04f), A("foot") + glm::vec3(0, -0.03f, 0.16f), 0.045f, 0.035f,
         I("foot"), I("shin"), -1, 10, 6);
  }
  return m;
}

// 8 x 8 texels: warm and cool checks (sRGB), so a textured figure is told from a plain one at a glance.
RgbaImage texture() {
  RgbaImage image;
  image.width = image.height = 8;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const bool warm = ((x / 2) + (y / 2)) % 2 == 0;
      const std::uint8_t px[4] = {static_cast<std::uint8_t>(warm ? 235 : 120),
                                  static_cast<std::uint8_t>(warm ? 190 : 160),
                                  static_cast<std::uint8_t>(warm ? 140 : 210), 255};
      image.pixels.insert(image.pixels.end(), px, px + 4);
    }
  }
  return image;
}

std::vector<std::uint8_t> bytes_of(const void* data, std::size_t size) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  return {p, p + size};
}

}  // namespace

namespace {

struct Look {
  std::string generator, root_name, mesh_name, skin_name, scene_name;
  bool textured = true;
  bool camera = true;
};

// A skinned character: the skeleton's root node (the joints without a parent under it), one mesh node skinned to
// every joint (a scene root of its own: glTF says its parents' transforms would not move it), a material (with the
// checked texture when asked) and a camera node beside it when asked.
std::string character_glb(const std::vector<Joint>& joints_in, const Mesh& m, const Look& look) {
  GltfBuilder b(look.generator, false);
  const std::size_t count = joints_in.size();
  // Nodes: 0 the skeleton's root, 1 the mesh, then the joints, then the camera.
  std::vector<int> node_of(count);
  b.add("nodes", {{"name", look.root_name}});
  b.add("nodes", {{"name", look.mesh_name}, {"mesh", 0}, {"skin", 0}});
  for (std::size_t i = 0; i < count; ++i) {
    const Joint& j = joints_in[i];
    const glm::vec3 parent_at =
        j.parent.empty() ? glm::vec3(0.0f) : joints_in[static_cast<std::size_t>(joint_index(joints_in, j.parent))].at;
    const glm::vec3 local = j.at - parent_at;
    node_of[i] = b.add("nodes", {{"name", j.name}, {"translation", {local.x, local.y, local.z}}});
  }
  std::vector<int> roots_children;
  for (std::size_t i = 0; i < count; ++i) {
    if (joints_in[i].parent.empty()) {
      roots_children.push_back(node_of[i]);
      continue;
    }
    json& parent = b.doc()["nodes"][static_cast<std::size_t>(
        node_of[static_cast<std::size_t>(joint_index(joints_in, joints_in[i].parent))])];
    if (!parent.contains("children")) parent["children"] = json::array();
    parent["children"].push_back(node_of[i]);
  }
  b.doc()["nodes"][0]["children"] = roots_children;
  int camera = -1;
  if (look.camera) {
    // A camera beside the figure, looking at it from its front left (a glTF camera looks down its -z).
    const glm::dquat turn = glm::angleAxis(glm::radians(40.0), glm::dvec3(0, 1, 0));
    camera = b.add("nodes", {{"name", "front_camera"},
                             {"camera", 0},
                             {"translation", {1.45, 1.05, 1.75}},
                             {"rotation", {turn.x, turn.y, turn.z, turn.w}}});
    b.add("cameras", {{"name", "front"},
                      {"type", "perspective"},
                      {"perspective", {{"yfov", 0.7}, {"znear", 0.1}, {"zfar", 50.0}, {"aspectRatio", 1.0}}}});
  }
  constexpr int kFloat = 5126, kUshort = 5123, kUint = 5125;
  constexpr int kArray = 34962, kElements = 34963;
  auto accessor = [&](const std::vector<std::uint8_t>& bytes, std::size_t n, const char* type, int component,
                      int target, json extra = json::object()) {
    const int view = b.view(bytes, target);
    json a = {{"bufferView", view}, {"componentType", component}, {"count", n}, {"type", type}};
    a.update(extra);
    return b.add("accessors", a);
  };
  const std::size_t n = m.positions.size() / 3;
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 p(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const int pos = accessor(bytes_of(m.positions.data(), m.positions.size() * 4), n, "VEC3", kFloat, kArray,
                           {{"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}});
  const int nrm = accessor(bytes_of(m.normals.data(), m.normals.size() * 4), n, "VEC3", kFloat, kArray);
  const int uv = accessor(bytes_of(m.uvs.data(), m.uvs.size() * 4), n, "VEC2", kFloat, kArray);
  const int joints = accessor(bytes_of(m.joints.data(), m.joints.size() * 2), n, "VEC4", kUshort, kArray);
  const int weights = accessor(bytes_of(m.weights.data(), m.weights.size() * 4), n, "VEC4", kFloat, kArray);
  int indices = 0;
  if (n <= 65536) {  // 16-bit indices where they fit
    std::vector<std::uint16_t> small(m.indices.begin(), m.indices.end());
    indices = accessor(bytes_of(small.data(), small.size() * 2), small.size(), "SCALAR", kUshort, kElements);
  } else {
    indices = accessor(bytes_of(m.indices.data(), m.indices.size() * 4), m.indices.size(), "SCALAR", kUint, kElements);
  }
  // Inverse bind matrices: the joints rest unrotated, so each is a translation by minus the joint's position.
  std::vector<float> ibm;
  for (const Joint& j : joints_in) {
    const float mtx[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -j.at.x, -j.at.y, -j.at.z, 1};
    ibm.insert(ibm.end(), mtx, mtx + 16);
  }
  const int inverse_bind = accessor(bytes_of(ibm.data(), ibm.size() * 4), count, "MAT4", kFloat, 0);
  json skin_joints = json::array();
  for (const int node : node_of) skin_joints.push_back(node);
  b.add("skins", {{"name", look.skin_name},
                  {"inverseBindMatrices", inverse_bind},
                  {"skeleton", node_of[0]},
                  {"joints", skin_joints}});
  json pbr = {{"baseColorFactor", {1.0, 0.92, 0.85, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.9}};
  if (look.textured) {
    const std::string png = encode_png(texture(), PngEncoding::small);
    const int image_view = b.view(bytes_of(png.data(), png.size()));
    b.add("images", {{"name", "checks"}, {"bufferView", image_view}, {"mimeType", "image/png"}});
    b.add("samplers", {{"magFilter", 9729}, {"minFilter", 9729}});
    b.add("textures", {{"sampler", 0}, {"source", 0}});
    pbr["baseColorTexture"] = {{"index", 0}};
  }
  b.add("materials", {{"name", "skin"}, {"pbrMetallicRoughness", pbr}});
  b.add("meshes",
        {{"name", look.mesh_name},
         {"primitives",
          {{{"attributes",
             {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}},
            {"indices", indices},
            {"material", 0}}}}});
  json roots = {0, 1};
  if (camera >= 0) roots.push_back(camera);
  b.doc()["scenes"] = {{{"name", look.scene_name}, {"nodes", roots}}};
  b.doc()["scene"] = 0;
  return b.glb();
}

}  // namespace

std::string mannequin_glb() {
  Look look;
  look.generator = "Keyframer tools/characters/make_mannequin.cpp";
  look.root_name = "mannequin";
  look.mesh_name = "body";
  look.skin_name = "mannequin_skin";
  look.scene_name = "mannequin";
  return character_glb(kJoints, mannequin_body(), look);
}

std::string generated_rig_glb(int joint_count, int sides, int rings, bool textured) {
  // A spine of a fifth of the joints up from the origin, then four limbs sharing the rest, out from its top
  // (left, right, forward, back), each joint 0.3 from its parent.
  std::vector<Joint> joints;
  const int spine = std::max(1, joint_count / 5);
  for (int i = 0; i < spine; ++i)
    joints.push_back({"spine" + std::to_string(i), i ? "spine" + std::to_string(i - 1) : "",
                      glm::vec3(0.0f, 0.3f * static_cast<float>(i), 0.0f)});
  const glm::vec3 dirs[4] = {{1, 0, 0}, {-1, 0, 0}, {0, 0, 1}, {0, 0, -1}};
  const glm::vec3 top = joints.back().at;
  for (int k = 0; spine + k < joint_count; ++k) {
    const int limb = k % 4, depth = k / 4;
    const std::string name = "limb" + std::to_string(limb) + "_" + std::to_string(depth);
    const std::string parent = depth ? "limb" + std::to_string(limb) + "_" + std::to_string(depth - 1)
                                     : joints[static_cast<std::size_t>(spine - 1)].name;
    joints.push_back({name, parent, top + dirs[limb] * (0.3f * static_cast<float>(depth + 1))});
  }
  Mesh m;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Joint& j = joints[i];
    const int parent = j.parent.empty() ? -1 : joint_index(joints, j.parent);
    // The tube from the joint toward its parent (the root's: downward).
    const glm::vec3 from = parent < 0 ? j.at - glm::vec3(0, 0.3f, 0) : joints[static_cast<std::size_t>(parent)].at;
    tube(m, from, j.at, 0.08f, 0.07f, static_cast<int>(i), parent, -1, sides, rings);
  }
  Look look;
  look.generator = "Keyframer tools/characters (a generated rig)";
  look.root_name = "rig";
  look.mesh_name = "rig_mesh";
  look.skin_name = "rig_skin";
  look.scene_name = "rig";
  look.textured = textured;
  look.camera = false;
  return character_glb(joints, m, look);
}

}  // namespace kf
