#include "tools/gltf/gltf_export.h"

#include <cstring>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "engine/render/frame_renderer.h"
#include "engine/render/geometry.h"
#include "engine/runtime/playback_clock.h"
#include "engine/runtime/sampler.h"
#include "engine/runtime/segment_timing.h"
#include "engine/scene/robot_scene.h"

namespace kf {

namespace {

using nlohmann::json;

constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr int kFloat = 5126, kUnsignedInt = 5125;

class Builder {
 public:
  json doc;
  std::vector<std::uint8_t> bin;

  Builder() {
    doc["asset"] = {{"version", "2.0"}, {"generator", "Keyframer keyframer-gltf"}};
    for (const char* k : {"accessors", "bufferViews", "meshes", "materials", "nodes", "animations"})
      doc[k] = json::array();
  }

  // A buffer view over `bytes` appended at a 4-byte boundary; returns its index.
  int view(const void* bytes, std::size_t size, int target) {
    while (bin.size() % 4) bin.push_back(0);
    const std::size_t offset = bin.size();
    bin.resize(offset + size);
    std::memcpy(bin.data() + offset, bytes, size);
    json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
    if (target) v["target"] = target;
    doc["bufferViews"].push_back(v);
    return static_cast<int>(doc["bufferViews"].size()) - 1;
  }

  int accessor(int view_index, int component, std::size_t count, const char* type, json min = nullptr,
               json max = nullptr) {
    json a = {{"bufferView", view_index}, {"componentType", component}, {"count", count}, {"type", type}};
    if (!min.is_null()) a["min"] = min;
    if (!max.is_null()) a["max"] = max;
    doc["accessors"].push_back(a);
    return static_cast<int>(doc["accessors"].size()) - 1;
  }

  // Float vectors of `width` components; with bounds when asked (POSITION and animation inputs need them).
  int floats(const std::vector<float>& values, int width, const char* type, bool bounds, int target = 0) {
    const int v = view(values.data(), values.size() * sizeof(float), target);
    json min = nullptr, max = nullptr;
    if (bounds) {
      std::vector<float> lo(static_cast<std::size_t>(width), 1e30f), hi(static_cast<std::size_t>(width), -1e30f);
      for (std::size_t i = 0; i < values.size(); ++i) {
        lo[i % static_cast<std::size_t>(width)] = std::min(lo[i % static_cast<std::size_t>(width)], values[i]);
        hi[i % static_cast<std::size_t>(width)] = std::max(hi[i % static_cast<std::size_t>(width)], values[i]);
      }
      min = lo;
      max = hi;
    }
    return accessor(v, kFloat, values.size() / static_cast<std::size_t>(width), type, min, max);
  }

  struct MeshAccessors {
    int position, normal, indices;
  };
  MeshAccessors mesh_data(const MeshData& m) {
    std::vector<float> pos, nrm;
    for (const Vertex& v : m.vertices) {
      pos.insert(pos.end(), v.position, v.position + 3);
      nrm.insert(nrm.end(), v.normal, v.normal + 3);
    }
    MeshAccessors a{};
    a.position = floats(pos, 3, "VEC3", true, kArrayBuffer);
    a.normal = floats(nrm, 3, "VEC3", false, kArrayBuffer);
    const int iv = view(m.indices.data(), m.indices.size() * sizeof(std::uint32_t), kElementArrayBuffer);
    a.indices = accessor(iv, kUnsignedInt, m.indices.size(), "SCALAR");
    return a;
  }
};

std::vector<double> vec(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
std::vector<double> quat_xyzw(const Quat& q) { return {q.x, q.y, q.z, q.w}; }

// The nodes of the scene graph, depth first; shape nodes become child nodes carrying a mesh.
struct NodeWriter {
  Builder& b;
  const Frame& pose;  // keyframe 0: the rest of the file's pose
  std::map<const SgRbtNode*, int> rbt_index;
  std::map<std::pair<ShapeKind, std::string>, int> meshes;
  std::map<std::string, int> materials;
  Builder::MeshAccessors cube, sphere, ground;
  std::size_t next_rbt = 0;

  static std::string colour_key(const glm::dvec3& c) {
    return std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b);
  }

  int material(const glm::dvec3& c) {
    auto [it, fresh] = materials.try_emplace(colour_key(c), static_cast<int>(materials.size()));
    if (fresh) {
      const char* name = c == kRobot1Colour   ? "red"
                         : c == kRobot2Colour ? "blue"
                         : c == kGroundColour ? "green"
                                              : "colour";
      b.doc["materials"].push_back(
          {{"name", name},
           {"pbrMetallicRoughness",
            {{"baseColorFactor", {c.r, c.g, c.b, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}}});
    }
    return it->second;
  }

  int mesh(ShapeKind kind, const glm::dvec3& colour) {
    const auto key = std::make_pair(kind, colour_key(colour));
    if (auto it = meshes.find(key); it != meshes.end()) return it->second;
    const Builder::MeshAccessors& a = kind == ShapeKind::cube ? cube : kind == ShapeKind::sphere ? sphere : ground;
    const char* shape = kind == ShapeKind::cube ? "cube" : kind == ShapeKind::sphere ? "sphere" : "ground";
    b.doc["meshes"].push_back(
        {{"name", std::string(shape) + "_" +
                      b.doc["materials"][static_cast<std::size_t>(material(colour))]["name"].get<std::string>()},
         {"primitives",
          {{{"attributes", {{"POSITION", a.position}, {"NORMAL", a.normal}}},
            {"indices", a.indices},
            {"material", material(colour)}}}}});
    const int index = static_cast<int>(b.doc["meshes"].size()) - 1;
    meshes[key] = index;
    return index;
  }

  int write(const SgNode& node) {
    const int index = static_cast<int>(b.doc["nodes"].size());
    b.doc["nodes"].push_back(json::object());
    json n = {{"name", node.name()}};
    if (const auto* shape = dynamic_cast<const SgShapeNode*>(&node)) {
      const glm::dmat4& a = shape->affine();  // translation * scale
      n["mesh"] = mesh(shape->shape(), shape->colour());
      n["translation"] = vec(glm::dvec3(a[3]));
      n["scale"] = std::vector<double>{a[0][0], a[1][1], a[2][2]};
    } else if (const auto* t = dynamic_cast<const SgTransformNode*>(&node)) {
      if (t->is_rbt_node()) {
        const RigTForm& r = pose[next_rbt++];
        rbt_index[static_cast<const SgRbtNode*>(t)] = index;
        n["translation"] = vec(r.t);
        n["rotation"] = quat_xyzw(r.r);
      }
      json children = json::array();
      for (const auto& child : t->children()) children.push_back(write(*child));
      if (!children.empty()) n["children"] = children;
    }
    b.doc["nodes"][static_cast<std::size_t>(index)] = n;
    return index;
  }
};

}  // namespace

GltfFile export_gltf(const Animation& anim, int steps_per_segment, bool embed_buffer) {
  const SegmentTiming timing(anim.keyframes.size(), anim.timing, steps_per_segment);
  const AnimationSnapshot snap(anim.keyframes, anim.interpolation, timing, anim.rest);
  if (!snap.playable()) throw std::runtime_error("the animation needs at least 4 keyframes");
  const Scene scene = make_robot_scene();

  Builder b;
  NodeWriter w{b, snap.keyframe(0), {}, {}, {}, {}, {}, {}, 0};
  w.cube = b.mesh_data(make_cube());
  w.sphere = b.mesh_data(make_sphere(kSphereSlices, kSphereStacks));
  w.ground = b.mesh_data(make_ground_plane());
  json roots = json::array();
  for (const auto& child : scene.root->children()) roots.push_back(w.write(*child));
  b.doc["scenes"] = {{{"name", "keyframer"}, {"nodes", roots}}};
  b.doc["scene"] = 0;
  // The sky camera: a glTF camera looks down its node's -z, as ours does; its projection is the editor's for
  // the default 512 x 512 window.
  const Projection pr = projection_for(512, 512);
  b.doc["cameras"] = {{{"name", "sky_camera"},
                       {"type", "perspective"},
                       {"perspective",
                        {{"yfov", glm::radians(pr.fovy_degrees)},
                         {"znear", pr.near_plane},
                         {"zfar", pr.far_plane},
                         {"aspectRatio", pr.aspect}}}}};
  b.doc["nodes"][static_cast<std::size_t>(w.rbt_index.at(scene.sky.get()))]["camera"] = 0;

  const GltfSamples samples = gltf_samples(anim, steps_per_segment);
  const std::vector<Frame>& frames = samples.frames;
  GltfInputs inputs(samples, [&](const std::vector<float>& input) { return b.floats(input, 1, "SCALAR", true); });
  json samplers = json::array(), channels = json::array();
  for (std::size_t r = 0; r < scene.rbt_nodes.size(); ++r) {
    const std::vector<std::size_t> at = samples_of_node(samples, r);
    if (at.empty()) continue;  // no keys: no channel
    const int input_accessor = inputs.of(at);
    const GltfChannelValues v = gltf_channel_values(frames, r, at);
    const int node = w.rbt_index.at(scene.rbt_nodes[r].get());
    const int ts = static_cast<int>(samplers.size());
    samplers.push_back(
        {{"input", input_accessor}, {"output", b.floats(v.t, 3, "VEC3", false)}, {"interpolation", "LINEAR"}});
    samplers.push_back(
        {{"input", input_accessor}, {"output", b.floats(v.q, 4, "VEC4", false)}, {"interpolation", "LINEAR"}});
    channels.push_back({{"sampler", ts}, {"target", {{"node", node}, {"path", "translation"}}}});
    channels.push_back({{"sampler", ts + 1}, {"target", {{"node", node}, {"path", "rotation"}}}});
  }
  b.doc["animations"].push_back({{"name", "playback"}, {"samplers", samplers}, {"channels", channels}});
  while (b.bin.size() % 4) b.bin.push_back(0);
  json buffer = {{"byteLength", b.bin.size()}};
  if (embed_buffer) buffer["uri"] = "data:application/octet-stream;base64," + base64(b.bin);
  b.doc["buffers"] = {buffer};
  return {b.doc.dump(), std::move(b.bin)};
}

GltfSamples gltf_samples(const Animation& anim, int steps_per_segment) {
  // Samples: keyframe j at C_j / 60 s for linear playback (glTF's LINEAR is lerp and slerp, as ours); a segment
  // that eases, and every segment of a Catmull-Rom animation, is baked into a sample at every playback step.
  const SegmentTiming timing(anim.keyframes.size(), anim.timing, steps_per_segment);
  const AnimationSnapshot snap(anim.keyframes, anim.interpolation, timing, anim.rest);
  GltfSamples out;
  std::vector<double>& times = out.times;
  std::vector<Frame>& frames = out.frames;
  const double fps = PlaybackClock::kStepsPerSecond;
  const bool curve = anim.interpolation != Interpolation::linear;
  Sampler sampler(snap, timing);
  if (snap.has_gaps()) {
    // Each node's own sample steps, and every step any node samples, in order.
    std::vector<std::vector<std::int64_t>> own(snap.nodes());
    std::vector<std::int64_t> all;
    for (std::size_t node = 0; node < snap.nodes(); ++node) {
      std::vector<int> keys;
      for (int j = 0; j < timing.n(); ++j) {
        if (snap.has_key(j, node)) keys.push_back(j);
      }
      for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
        const std::int64_t from = timing.keyframe_step(keys[i]), to = timing.keyframe_step(keys[i + 1]);
        // Between two keys a channel lerps and slerps as glTF's LINEAR does unless its first key's ease bends it.
        const bool bent = curve || timing.segment_ease(keys[i]) != Ease::linear;
        for (std::int64_t k = from; k < (bent ? to : from + 1); ++k) own[node].push_back(k);
      }
      if (!keys.empty()) own[node].push_back(timing.keyframe_step(keys.back()));
      all.insert(all.end(), own[node].begin(), own[node].end());
    }
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    for (const std::int64_t k : all) {
      times.push_back(static_cast<double>(k) / fps);
      frames.emplace_back(snap.nodes());
      sampler.sample_step(k, frames.back());
    }
    for (const std::vector<std::int64_t>& steps : own) {
      std::vector<std::size_t>& at = out.node_samples.emplace_back();
      for (const std::int64_t k : steps) {
        at.push_back(static_cast<std::size_t>(std::lower_bound(all.begin(), all.end(), k) - all.begin()));
      }
    }
    return out;
  }
  for (int j = 0; j + 1 < timing.n(); ++j) {
    const std::int64_t from = timing.keyframe_step(j);
    if (!curve && timing.segment_ease(j) == Ease::linear) {
      times.push_back(static_cast<double>(from) / fps);
      frames.push_back(snap.keyframe(j));
      continue;
    }
    for (std::int64_t k = from; k < timing.keyframe_step(j + 1); ++k) {
      times.push_back(static_cast<double>(k) / fps);
      frames.emplace_back(snap.nodes());
      sampler.sample_step(k, frames.back());
    }
  }
  times.push_back(static_cast<double>(timing.last_step()) / fps);
  frames.push_back(snap.keyframe(snap.n() - 1));
  return out;
}

int GltfInputs::of(const std::vector<std::size_t>& at) {
  if (const auto it = made_.find(at); it != made_.end()) return it->second;
  std::vector<float> times;
  for (const std::size_t i : at) times.push_back(static_cast<float>(samples_.times.at(i)));
  return made_[at] = make_(times);
}

std::vector<std::size_t> samples_of_node(const GltfSamples& samples, std::size_t node) {
  if (!samples.node_samples.empty()) return samples.node_samples.at(node);
  std::vector<std::size_t> all(samples.frames.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

GltfChannelValues gltf_channel_values(const std::vector<Frame>& frames, std::size_t node,
                                      const std::vector<std::size_t>& at) {
  GltfChannelValues v;
  Quat previous(1, 0, 0, 0);
  for (std::size_t k = 0; k < at.size(); ++k) {
    const RigTForm& rbt = frames.at(at[k])[node];
    Quat rot = rbt.r;
    if (k > 0 && glm::dot(rot, previous) < 0) rot = -rot;  // neighbours on one hemisphere: any slerp is ours
    previous = rot;
    v.t.insert(v.t.end(), {static_cast<float>(rbt.t.x), static_cast<float>(rbt.t.y), static_cast<float>(rbt.t.z)});
    v.q.insert(v.q.end(), {static_cast<float>(rot.x), static_cast<float>(rot.y), static_cast<float>(rot.z),
                           static_cast<float>(rot.w)});
  }
  return v;
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = (std::uint32_t{bytes[i]} << 16) |
                            (i + 1 < bytes.size() ? std::uint32_t{bytes[i + 1]} << 8 : 0u) |
                            (i + 2 < bytes.size() ? std::uint32_t{bytes[i + 2]} : 0u);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

std::vector<std::uint8_t> gltf_file_bytes(const Animation& anim, int steps_per_segment, bool binary_container) {
  GltfFile f = export_gltf(anim, steps_per_segment, !binary_container);
  if (!binary_container) return {f.json.begin(), f.json.end()};
  std::string j = f.json;
  while (j.size() % 4) j += ' ';
  std::vector<std::uint8_t> out;
  auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  const auto total = static_cast<std::uint32_t>(12 + 8 + j.size() + 8 + f.binary.size());
  u32(0x46546C67);  // "glTF"
  u32(2);
  u32(total);
  u32(static_cast<std::uint32_t>(j.size()));
  u32(0x4E4F534A);  // "JSON"
  out.insert(out.end(), j.begin(), j.end());
  u32(static_cast<std::uint32_t>(f.binary.size()));
  u32(0x004E4942);  // "BIN\0"
  out.insert(out.end(), f.binary.begin(), f.binary.end());
  return out;
}

}  // namespace kf
