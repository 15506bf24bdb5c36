#pragma once
// A glTF document built piece by piece, with nlohmann::json: nodes, accessors packed into one buffer, and the
// whole as .gltf text (buffer embedded or beside it) or a .glb container. Used by tools/characters (the mannequin)
// and by the tests that build their own glTF files.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/gltf/gltf_export.h"

namespace kf {

// A glTF document built channel by channel: nodes by name, accessors packed into one buffer.
class GltfBuilder {
 public:
  using json = nlohmann::json;
  // With one animation, named "test", that channel() adds to; `generator` names the program in "asset".
  explicit GltfBuilder(const std::string& generator = "keyframer tests", bool with_animation = true) {
    doc_ = {{"asset", {{"version", "2.0"}, {"generator", generator}}},
            {"nodes", json::array()},
            {"accessors", json::array()},
            {"bufferViews", json::array()}};
    if (with_animation)
      doc_["animations"] = json::array({{{"name", "test"}, {"samplers", json::array()}, {"channels", json::array()}}});
  }
  int node(const std::string& name, json extra = json::object()) {
    extra["name"] = name;
    doc_["nodes"].push_back(extra);
    return static_cast<int>(doc_["nodes"].size()) - 1;
  }
  // An accessor over bytes appended to the buffer (4-byte aligned), with an optional byte stride.
  int accessor(const std::vector<std::uint8_t>& bytes, std::size_t count, const char* type, int component_type,
               bool normalized = false, int stride = 0) {
    while (bin_.size() % 4) bin_.push_back(0);
    json view = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes.size()}};
    if (stride) view["byteStride"] = stride;
    bin_.insert(bin_.end(), bytes.begin(), bytes.end());
    doc_["bufferViews"].push_back(view);
    json a = {{"bufferView", doc_["bufferViews"].size() - 1},
              {"componentType", component_type},
              {"count", count},
              {"type", type}};
    if (normalized) a["normalized"] = true;
    doc_["accessors"].push_back(a);
    return static_cast<int>(doc_["accessors"].size()) - 1;
  }
  static std::vector<std::uint8_t> floats(const std::vector<float>& v) {
    std::vector<std::uint8_t> b(v.size() * 4);
    std::memcpy(b.data(), v.data(), b.size());
    return b;
  }
  int float_accessor(const std::vector<float>& v, const char* type, int components) {
    return accessor(floats(v), v.size() / static_cast<std::size_t>(components), type, 5126);
  }
  // A channel on `node` ("translation" / "rotation" (x y z w) / "scale") with its own sampler.
  void channel(int node, const std::string& path, const std::vector<float>& times, const std::vector<float>& values,
               const std::string& interpolation = "LINEAR") {
    const int components = path == "rotation" ? 4 : 3;
    const int in = float_accessor(times, "SCALAR", 1);
    const int out = float_accessor(values, components == 4 ? "VEC4" : "VEC3", components);
    channel_with(node, path, in, out, interpolation);
  }
  void channel_with(int node, const std::string& path, int input, int output,
                    const std::string& interpolation = "LINEAR") {
    json& a = doc_["animations"][0];
    a["samplers"].push_back({{"input", input}, {"output", output}, {"interpolation", interpolation}});
    a["channels"].push_back({{"sampler", a["samplers"].size() - 1}, {"target", {{"node", node}, {"path", path}}}});
  }
  // Raw bytes appended to the buffer (4-byte aligned) as a buffer view of their own; returns the view's index.
  int view(const std::vector<std::uint8_t>& bytes, int target = 0) {
    while (bin_.size() % 4) bin_.push_back(0);
    json v = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes.size()}};
    if (target) v["target"] = target;
    bin_.insert(bin_.end(), bytes.begin(), bytes.end());
    doc_["bufferViews"].push_back(v);
    return static_cast<int>(doc_["bufferViews"].size()) - 1;
  }
  // Appends `value` to the top-level array `key`, returning its index.
  int add(const char* key, json value) {
    if (!doc_.contains(key)) doc_[key] = json::array();
    doc_[key].push_back(std::move(value));
    return static_cast<int>(doc_[key].size()) - 1;
  }
  json& doc() { return doc_; }
  // .gltf text with the buffer embedded.
  std::string gltf() {
    json d = doc_;
    if (!bin_.empty())
      d["buffers"] = {{{"byteLength", bin_.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin_)}}};
    return d.dump();
  }
  // .gltf text with the buffer in `bin_name` beside it (written into `dir`).
  std::string gltf_external(const std::filesystem::path& dir, const std::string& bin_name) {
    std::ofstream(dir / bin_name, std::ios::binary)
        .write(reinterpret_cast<const char*>(bin_.data()), static_cast<std::streamsize>(bin_.size()));
    json d = doc_;
    d["buffers"] = {{{"byteLength", bin_.size()}, {"uri", bin_name}}};
    return d.dump();
  }
  std::string glb() {
    json d = doc_;
    std::vector<std::uint8_t> bin = bin_;
    while (bin.size() % 4) bin.push_back(0);
    d["buffers"] = {{{"byteLength", bin.size()}}};
    std::string j = d.dump();
    while (j.size() % 4) j += ' ';
    std::string out = "glTF";
    auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    u32(2);
    u32(static_cast<std::uint32_t>(12 + 8 + j.size() + 8 + bin.size()));
    u32(static_cast<std::uint32_t>(j.size()));
    u32(0x4E4F534A);
    out += j;
    u32(static_cast<std::uint32_t>(bin.size()));
    u32(0x004E4942);
    out.append(reinterpret_cast<const char*>(bin.data()), bin.size());
    return out;
  }

 private:
  json doc_;
  std::vector<std::uint8_t> bin_;
};

}  // namespace kf
