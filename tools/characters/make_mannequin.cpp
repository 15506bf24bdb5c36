// keyframer-mannequin OUT.glb: writes the character Keyframer ships (assets/characters/mannequin.glb), the same
// bytes every time (tests/cli regenerates it and compares). A figure of 16 joints with .L / .R names, standing in
// rest on y = 0 and facing +z, arms out along x; one mesh of tapered tubes (and a ball of a head) skinned to them
// with weights blended across each joint; a small checked texture; a camera node beside it.
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <string>
#include <vector>

#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "engine/image/image.h"
#include "engine/io/file_io.h"
#include "tools/gltf/gltf_builder.h"

namespace {

using namespace kf;
using json = nlohmann::json;

constexpr Program kProgram{"keyframer-mannequin", "usage: keyframer-mannequin OUT.glb"};

struct Joint {
  const char* name;
  const char* parent;  // nullptr: the skeleton's root
  glm::vec3 at;        // rest position, world
};

// In frame order (depth first, children in this order).
const Joint kJoints[] = {
    {"hips", nullptr, {0.0f, 1.0f, 0.0f}},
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
constexpr int kJointCount = sizeof(kJoints) / sizeof(kJoints[0]);

int joint_index(const std::string& name) {
  for (int i = 0; i < kJointCount; ++i)
    if (name == kJoints[i].name) return i;
  return -1;
}

struct Mesh {
  std::vector<float> positions, normals, uvs, weights;
  std::vector<std::uint16_t> joints, indices;

  std::uint16_t vertex(const glm::vec3& p, const glm::vec3& n, const glm::vec2& uv, const int (&j)[4],
                       const float (&w)[4]) {
    const auto index = static_cast<std::uint16_t>(positions.size() / 3);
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
void tube(Mesh& m, glm::vec3 a, glm::vec3 b, float r0, float r1, int self, int parent, int child) {
  constexpr int sides = 10, rings = 6;
  const glm::vec3 axis = glm::normalize(b - a);
  glm::vec3 u, v;
  basis(axis, u, v);
  std::vector<std::uint16_t> ring_start;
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
    const float s = static_cast<float>(r) / rings;
    const glm::vec3 c = a + (b - a) * s;
    const float radius = r0 + (r1 - r0) * s;
    int j[4];
    float w[4];
    weights_at(s, j, w);
    ring_start.push_back(static_cast<std::uint16_t>(m.positions.size() / 3));
    for (int k = 0; k <= sides; ++k) {
      const float angle = 6.2831853f * static_cast<float>(k) / sides;
      const glm::vec3 n = std::cos(angle) * u + std::sin(angle) * v;
      m.vertex(c + radius * n, n, {static_cast<float>(k) / sides, s}, j, w);
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int k = 0; k < sides; ++k) {
      const auto i0 = static_cast<std::uint16_t>(ring_start[static_cast<std::size_t>(r)] + k);
      const auto i1 = static_cast<std::uint16_t>(ring_start[static_cast<std::size_t>(r + 1)] + k);
      // Counter-clockwise seen from outside.
      m.indices.insert(m.indices.end(), {i0, static_cast<std::uint16_t>(i0 + 1), i1});
      m.indices.insert(m.indices.end(), {static_cast<std::uint16_t>(i0 + 1), static_cast<std::uint16_t>(i1 + 1), i1});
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
    const std::uint16_t centre = m.vertex(c, n, {0.5f, s}, j, w);
    std::vector<std::uint16_t> rim;
    for (int k = 0; k <= sides; ++k) {
      const float angle = 6.2831853f * static_cast<float>(k) / sides;
      rim.push_back(m.vertex(c + radius * (std::cos(angle) * u + std::sin(angle) * v), n,
                             {static_cast<float>(k) / sides, s}, j, w));
    }
    for (int k = 0; k < sides; ++k) {
      const std::uint16_t p = rim[static_cast<std::size_t>(k)], q = rim[static_cast<std::size_t>(k + 1)];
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
  const auto first = static_cast<std::uint16_t>(m.positions.size() / 3);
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
      const auto a = static_cast<std::uint16_t>(first + i * (slices + 1) + k);
      const auto b = static_cast<std::uint16_t>(a + slices + 1);
      m.indices.insert(m.indices.end(), {a, b, static_cast<std::uint16_t>(a + 1)});
      m.indices.insert(m.indices.end(), {static_cast<std::uint16_t>(a + 1), b, static_cast<std::uint16_t>(b + 1)});
    }
  }
}

Mesh body() {
  Mesh m;
  auto at = [](const char* name) { return kJoints[joint_index(name)].at; };
  auto J = [](const char* name) { return joint_index(name); };
  tube(m, at("hips") + glm::vec3(0, -0.08f, 0), at("spine"), 0.13f, 0.12f, J("hips"), -1, J("spine"));
  tube(m, at("spine"), at("neck"), 0.12f, 0.15f, J("spine"), J("hips"), J("neck"));
  tube(m, at("neck"), at("head"), 0.05f, 0.05f, J("neck"), J("spine"), J("head"));
  ball(m, at("head") + glm::vec3(0, 0.11f, 0), 0.12f, J("head"));
  for (const char* side : {"L", "R"}) {
    const std::string s = std::string(".") + side;
    auto A = [&](const char* n) { return at((n + s).c_str()); };
    auto I = [&](const char* n) { return J((n + s).c_str()); };
    const float x = side[0] == 'L' ? 1.0f : -1.0f;
    tube(m, A("upper_arm"), A("forearm"), 0.055f, 0.048f, I("upper_arm"), J("spine"), I("forearm"));
    tube(m, A("forearm"), A("hand"), 0.048f, 0.04f, I("forearm"), I("upper_arm"), I("hand"));
    tube(m, A("hand"), A("hand") + glm::vec3(0.14f * x, 0, 0), 0.04f, 0.03f, I("hand"), I("forearm"), -1);
    tube(m, A("thigh"), A("shin"), 0.075f, 0.06f, I("thigh"), J("hips"), I("shin"));
    tube(m, A("shin"), A("foot"), 0.06f, 0.045f, I("shin"), I("thigh"), I("foot"));
    tube(m, A("foot") + glm::vec3(0, -0.03f, -0.04f), A("foot") + glm::vec3(0, -0.03f, 0.16f), 0.045f, 0.035f,
         I("foot"), I("shin"), -1);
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

std::string mannequin_glb() {
  GltfBuilder b("Keyframer tools/characters/make_mannequin.cpp", false);
  const Mesh m = body();
  // Nodes: 0 the skeleton's root, 1 the body mesh, 2 .. 17 the joints, 18 the camera.
  std::vector<int> node_of(kJointCount);
  b.add("nodes", {{"name", "mannequin"}});
  b.add("nodes", {{"name", "body"}, {"mesh", 0}, {"skin", 0}});
  for (int i = 0; i < kJointCount; ++i) {
    const Joint& j = kJoints[i];
    const glm::vec3 parent_at = j.parent ? kJoints[joint_index(j.parent)].at : glm::vec3(0.0f);
    const glm::vec3 local = j.at - parent_at;
    node_of[static_cast<std::size_t>(i)] =
        b.add("nodes", {{"name", j.name}, {"translation", {local.x, local.y, local.z}}});
  }
  std::vector<int> roots_children;
  for (int i = 0; i < kJointCount; ++i) {
    if (!kJoints[i].parent) {
      roots_children.push_back(node_of[static_cast<std::size_t>(i)]);
      continue;
    }
    json& parent =
        b.doc()["nodes"][static_cast<std::size_t>(node_of[static_cast<std::size_t>(joint_index(kJoints[i].parent))])];
    if (!parent.contains("children")) parent["children"] = json::array();
    parent["children"].push_back(node_of[static_cast<std::size_t>(i)]);
  }
  b.doc()["nodes"][0]["children"] = roots_children;
  // A camera beside the figure, looking at it from its front left (a glTF camera looks down its -z).
  const glm::dquat look = glm::angleAxis(glm::radians(40.0), glm::dvec3(0, 1, 0));
  const int camera = b.add("nodes", {{"name", "front_camera"},
                                     {"camera", 0},
                                     {"translation", {1.45, 1.05, 1.75}},
                                     {"rotation", {look.x, look.y, look.z, look.w}}});
  b.add("cameras", {{"name", "front"},
                    {"type", "perspective"},
                    {"perspective", {{"yfov", 0.7}, {"znear", 0.1}, {"zfar", 50.0}, {"aspectRatio", 1.0}}}});

  constexpr int kFloat = 5126, kUshort = 5123;
  constexpr int kArray = 34962, kElements = 34963;
  auto accessor = [&](const std::vector<std::uint8_t>& bytes, std::size_t count, const char* type, int component,
                      int target, json extra = json::object()) {
    const int view = b.view(bytes, target);
    json a = {{"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}};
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
  const int indices =
      accessor(bytes_of(m.indices.data(), m.indices.size() * 2), m.indices.size(), "SCALAR", kUshort, kElements);
  // Inverse bind matrices: the joints rest unrotated, so each is a translation by minus the joint's position.
  std::vector<float> ibm;
  for (const Joint& j : kJoints) {
    const float mtx[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -j.at.x, -j.at.y, -j.at.z, 1};
    ibm.insert(ibm.end(), mtx, mtx + 16);
  }
  const int inverse_bind = accessor(bytes_of(ibm.data(), ibm.size() * 4), kJointCount, "MAT4", kFloat, 0);
  json skin_joints = json::array();
  for (const int node : node_of) skin_joints.push_back(node);
  b.add("skins", {{"name", "mannequin_skin"},
                  {"inverseBindMatrices", inverse_bind},
                  {"skeleton", node_of[0]},
                  {"joints", skin_joints}});
  const std::string png = encode_png(texture(), PngEncoding::small);
  const int image_view = b.view(bytes_of(png.data(), png.size()));
  b.add("images", {{"name", "checks"}, {"bufferView", image_view}, {"mimeType", "image/png"}});
  b.add("samplers", {{"magFilter", 9729}, {"minFilter", 9729}});
  b.add("textures", {{"sampler", 0}, {"source", 0}});
  b.add("materials", {{"name", "skin"},
                      {"pbrMetallicRoughness",
                       {{"baseColorFactor", {1.0, 0.92, 0.85, 1.0}},
                        {"baseColorTexture", {{"index", 0}}},
                        {"metallicFactor", 0.0},
                        {"roughnessFactor", 0.9}}}});
  b.add("meshes",
        {{"name", "body"},
         {"primitives",
          {{{"attributes",
             {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}},
            {"indices", indices},
            {"material", 0}}}}});
  // The skinned mesh's node is a root of its own: glTF says its parents' transforms would not move it.
  b.doc()["scenes"] = {{{"name", "mannequin"}, {"nodes", {0, 1, camera}}}};
  b.doc()["scene"] = 0;
  return b.glb();
}

int run(int argc, char** argv) {
  ArgCursor args(argc, argv);
  std::string out;
  while (args.next()) {
    if (args.is_option()) args.unknown_option();
    if (!out.empty()) usage_error("more than one output file");
    out = args.arg();
  }
  if (out.empty()) usage_error("no output file");
  write_file_atomically(out, mannequin_glb());
  std::printf("keyframer-mannequin: wrote %s\n", out.c_str());
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return kf::run_main(kProgram, [&] { return run(argc, argv); });
}
