#pragma once
// Small glTF scenes built in code for the tests of a scene of your own (docs/manual.md, "A scene of your own"):
// each is a GltfBuilder, so a test can change one field and see the reader refuse it.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "engine/image/image.h"
#include "tools/gltf/gltf_builder.h"

namespace kf::test {

using json = nlohmann::json;

inline std::vector<std::uint8_t> float_bytes(const std::vector<float>& v) {
  std::vector<std::uint8_t> b(v.size() * 4);
  std::memcpy(b.data(), v.data(), b.size());
  return b;
}
template <class T>
std::vector<std::uint8_t> int_bytes(const std::vector<T>& v) {
  std::vector<std::uint8_t> b(v.size() * sizeof(T));
  std::memcpy(b.data(), v.data(), b.size());
  return b;
}

// The JSON of a glTF file as bytes: a .glb's JSON chunk (by its magic), else the whole text.
inline json gltf_json(const std::string& bytes) {
  if (bytes.rfind("glTF", 0) != 0) return json::parse(bytes);
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  return json::parse(bytes.substr(20, length));
}
inline json gltf_json(const std::vector<std::uint8_t>& bytes) {
  return gltf_json(std::string(bytes.begin(), bytes.end()));
}

inline constexpr int kGlFloat = 5126, kGlUbyte = 5121, kGlUshort = 5123, kGlUint = 5125;

// An arm of two joints, "upper" (at the origin, turned 30 degrees about z at rest) and "lower" (1 along upper's x),
// skinned by a bar of 2 x 0.2 from x = 0 to 2 in the bind pose: vertices with x < 1 follow upper, x > 1 lower, and
// those at x = 1 half each. Nodes: 0 "arm" (the mesh, moved by (0.5, 0, 0) to show its own transform does not
// count), 1 "upper", 2 "lower". The inverse bind matrices are the inverses of the joints' rest world matrices.
inline GltfBuilder skinned_arm() {
  GltfBuilder b("keyframer tests", false);
  std::vector<float> pos, nrm;
  std::vector<std::uint16_t> joints;
  std::vector<float> weights;
  std::vector<std::uint16_t> idx;
  const float xs[] = {0.0f, 0.5f, 1.0f, 1.5f, 2.0f};
  for (int i = 0; i < 5; ++i) {
    for (const float y : {-0.1f, 0.1f}) {
      pos.insert(pos.end(), {xs[i], y, 0.0f});
      nrm.insert(nrm.end(), {0.0f, 0.0f, 1.0f});
      const float w_lower = xs[i] < 1.0f ? 0.0f : xs[i] > 1.0f ? 1.0f : 0.5f;
      joints.insert(joints.end(), {0, 1, 0, 0});
      weights.insert(weights.end(), {1.0f - w_lower, w_lower, 0.0f, 0.0f});
    }
  }
  for (std::uint16_t i = 0; i < 4; ++i) {
    const std::uint16_t a = static_cast<std::uint16_t>(2 * i);
    idx.insert(idx.end(), {a, static_cast<std::uint16_t>(a + 2), static_cast<std::uint16_t>(a + 1)});
    idx.insert(idx.end(), {static_cast<std::uint16_t>(a + 1), static_cast<std::uint16_t>(a + 2),
                           static_cast<std::uint16_t>(a + 3)});
  }
  auto accessor = [&](const std::vector<std::uint8_t>& bytes, std::size_t count, const char* type, int component,
                      json extra = json::object()) {
    json a = {{"bufferView", b.view(bytes)}, {"componentType", component}, {"count", count}, {"type", type}};
    a.update(extra);
    return b.add("accessors", a);
  };
  const int p = accessor(float_bytes(pos), 10, "VEC3", kGlFloat, {{"min", {0, -0.1, 0}}, {"max", {2, 0.1, 0}}});
  const int n = accessor(float_bytes(nrm), 10, "VEC3", kGlFloat);
  const int j = accessor(int_bytes(joints), 10, "VEC4", kGlUshort);
  const int w = accessor(float_bytes(weights), 10, "VEC4", kGlFloat);
  const int i = accessor(int_bytes(idx), idx.size(), "SCALAR", kGlUshort);
  // Rest worlds: upper = Rz(30); lower = Rz(30) T(1, 0, 0). Their inverses, column-major.
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const std::vector<float> ibm = {
      static_cast<float>(c),
      static_cast<float>(-s),
      0,
      0,
      static_cast<float>(s),
      static_cast<float>(c),
      0,
      0,
      0,
      0,
      1,
      0,
      0,
      0,
      0,
      1,  // inverse of Rz(30)
      static_cast<float>(c),
      static_cast<float>(-s),
      0,
      0,
      static_cast<float>(s),
      static_cast<float>(c),
      0,
      0,
      0,
      0,
      1,
      0,
      -1,
      0,
      0,
      1,  // inverse of Rz(30) T(1, 0, 0): T(-1, 0, 0) Rz(-30)
  };
  const int m = accessor(float_bytes(ibm), 2, "MAT4", kGlFloat);
  b.add("meshes",
        {{"name", "bar"},
         {"primitives",
          {{{"attributes", {{"POSITION", p}, {"NORMAL", n}, {"JOINTS_0", j}, {"WEIGHTS_0", w}}}, {"indices", i}}}}});
  b.add("skins", {{"joints", {1, 2}}, {"inverseBindMatrices", m}});
  b.add("nodes", {{"name", "arm"}, {"mesh", 0}, {"skin", 0}, {"translation", {0.5, 0, 0}}});
  b.add("nodes",
        {{"name", "upper"}, {"rotation", {0, 0, std::sin(M_PI / 12), std::cos(M_PI / 12)}}, {"children", {2}}});
  b.add("nodes", {{"name", "lower"}, {"translation", {1, 0, 0}}});
  b.doc()["scenes"] = {{{"nodes", {0, 1}}}};
  return b;
}

// A unit quad facing +z (x, y in [-1, 1]) with a `width` x `height` texture (2 x 2 unless given): red, green (the top
// half's halves), blue, white (the bottom half's), sampled by NEAREST filtering, and baseColorFactor (0.5, 1, 1, 1).
inline GltfBuilder textured_quad(int width = 2, int height = 2) {
  GltfBuilder b("keyframer tests", false);
  const std::vector<float> pos = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const std::vector<float> nrm = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const std::vector<float> uv = {0, 1, 1, 1, 1, 0, 0, 0};
  const std::vector<std::uint8_t> idx = {0, 1, 2, 0, 2, 3};
  auto accessor = [&](const std::vector<std::uint8_t>& bytes, std::size_t count, const char* type, int component,
                      json extra = json::object()) {
    json a = {{"bufferView", b.view(bytes)}, {"componentType", component}, {"count", count}, {"type", type}};
    a.update(extra);
    return b.add("accessors", a);
  };
  const int p = accessor(float_bytes(pos), 4, "VEC3", kGlFloat, {{"min", {-1, -1, 0}}, {"max", {1, 1, 0}}});
  const int n = accessor(float_bytes(nrm), 4, "VEC3", kGlFloat);
  const int t = accessor(float_bytes(uv), 4, "VEC2", kGlFloat);
  const int i = accessor(idx, 6, "SCALAR", kGlUbyte);
  RgbaImage image;
  image.width = width;
  image.height = height;
  const std::uint8_t corners[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* c = corners[2 * (y < height / 2 ? 0 : 1) + (x < width / 2 ? 0 : 1)];
      for (int k = 0; k < 4; ++k) image.pixels.push_back(c[k]);
    }
  const std::string png = encode_png(image);
  const int view = b.view(std::vector<std::uint8_t>(png.begin(), png.end()));
  b.add("images", {{"bufferView", view}, {"mimeType", "image/png"}});
  b.add("samplers", {{"magFilter", 9728}, {"minFilter", 9728}});
  b.add("textures", {{"source", 0}, {"sampler", 0}});
  b.add("materials",
        {{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 1, 1, 1}}, {"baseColorTexture", {{"index", 0}}}}}});
  b.add("meshes",
        {{"primitives",
          {{{"attributes", {{"POSITION", p}, {"NORMAL", n}, {"TEXCOORD_0", t}}}, {"indices", i}, {"material", 0}}}}});
  b.add("nodes", {{"name", "quad"}, {"mesh", 0}});
  b.doc()["scenes"] = {{{"nodes", {0}}}};
  return b;
}

}  // namespace kf::test
