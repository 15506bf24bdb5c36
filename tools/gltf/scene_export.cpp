#include "tools/gltf/scene_export.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <sstream>
#include <stdexcept>

#include "engine/io/file_io.h"
#include "engine/runtime/animation_snapshot.h"
#include "engine/scene/gltf_accessor.h"
#include "engine/scene/gltf_nodes.h"
#include "tools/gltf/gltf_export.h"

namespace kf {

namespace {

// Appends `bytes` to buffer 0 as a view and an accessor of `count` elements; returns the accessor's index.
int append_accessor(tinygltf::Model& m, const std::vector<float>& values, std::size_t count, int type, bool bounds) {
  tinygltf::Buffer& buffer = m.buffers[0];
  while (buffer.data.size() % 4) buffer.data.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.data.size();
  view.byteLength = values.size() * sizeof(float);
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
  buffer.data.insert(buffer.data.end(), bytes, bytes + view.byteLength);
  m.bufferViews.push_back(view);
  tinygltf::Accessor a;
  a.bufferView = static_cast<int>(m.bufferViews.size()) - 1;
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.count = count;
  a.type = type;
  if (bounds) {  // key times: glTF requires their min and max
    a.minValues = {*std::min_element(values.begin(), values.end())};
    a.maxValues = {*std::max_element(values.begin(), values.end())};
  }
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size()) - 1;
}

// The loader's image callback for the export: nothing is decoded; the bytes of an image that a `data:` URI holds are
// kept (in `image`, moved into the buffer below), since tinygltf keeps no URI for it and nothing else would.
bool keep_data_uri_image(tinygltf::Image* image, int, std::string*, std::string*, int, int, const unsigned char* bytes,
                         int size, void*) {
  if (image->bufferView < 0 && image->uri.empty() && size > 0) image->image.assign(bytes, bytes + size);
  return true;
}

// A path as a glTF URI: characters outside RFC 3986's unreserved set and '/' percent-encoded.
std::string uri_of_path(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (const char c : path) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      out += c;
    } else {
      out += '%';
      out += hex[u >> 4];
      out += hex[u & 15];
    }
  }
  return out;
}

// A URI's percent-escapes decoded.
std::string path_of_uri(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// The file's images as the output needs them: a `data:` URI's bytes into buffer 0 as a view of their own (so a .glb
// holds them in its binary chunk, a .gltf in its embedded buffer); an external file's URI rewritten relative to the
// output's folder (when the output's path is known), so it still finds the file.
void keep_images(tinygltf::Model& m, const std::string& source, const std::string& output_path) {
  namespace fs = std::filesystem;
  for (tinygltf::Image& image : m.images) {
    if (image.bufferView < 0 && image.uri.empty() && !image.image.empty()) {
      tinygltf::Buffer& buffer = m.buffers[0];
      while (buffer.data.size() % 4) buffer.data.push_back(0);
      tinygltf::BufferView view;
      view.buffer = 0;
      view.byteOffset = buffer.data.size();
      view.byteLength = image.image.size();
      buffer.data.insert(buffer.data.end(), image.image.begin(), image.image.end());
      m.bufferViews.push_back(view);
      image.bufferView = static_cast<int>(m.bufferViews.size()) - 1;
      if (image.mimeType.empty())
        image.mimeType =
            image.image.size() >= 2 && image.image[0] == 0xFF && image.image[1] == 0xD8 ? "image/jpeg" : "image/png";
    } else if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0 && !output_path.empty()) {
      const fs::path file = fs::absolute(fs::path(source).parent_path() / path_of_uri(image.uri));
      const fs::path from = fs::absolute(fs::path(output_path)).parent_path();
      image.uri = uri_of_path(file.lexically_normal().lexically_relative(from.lexically_normal()).generic_string());
    }
    image.image.clear();  // nothing for tinygltf to encode: the view or the URI says where the image is
  }
}

// tinygltf writes a node, texture or scene with nothing in it as `null`, which no reader takes (an empty object
// `{}` is what glTF has; fuzz_scene found a file with an empty node exporting into one Keyframer could not read).
// Each is given a field that says what the empty object said: a node the identity's translation, a texture or a
// scene a name of its index.
void keep_empty_objects(tinygltf::Model& m) {
  for (tinygltf::Node& n : m.nodes) {
    if (n.name.empty() && n.children.empty() && n.translation.empty() && n.rotation.empty() && n.scale.empty() &&
        n.matrix.empty() && n.weights.empty() && n.mesh < 0 && n.skin < 0 && n.camera < 0 &&
        n.extras.Type() == tinygltf::NULL_TYPE && n.extensions.empty())
      n.translation = {0.0, 0.0, 0.0};
  }
  for (std::size_t i = 0; i < m.textures.size(); ++i) {
    tinygltf::Texture& t = m.textures[i];
    if (t.sampler < 0 && t.source < 0 && t.name.empty() && t.extras.Type() == tinygltf::NULL_TYPE &&
        t.extensions.empty())
      t.name = "texture " + std::to_string(i);
  }
  for (std::size_t i = 0; i < m.scenes.size(); ++i) {
    tinygltf::Scene& sc = m.scenes[i];
    if (sc.nodes.empty() && sc.name.empty() && sc.extras.Type() == tinygltf::NULL_TYPE && sc.extensions.empty())
      sc.name = "scene " + std::to_string(i);
  }
}

}  // namespace

std::vector<std::uint8_t> scene_gltf_bytes(const Scene& scene, const Animation& anim, int steps_per_segment,
                                           const std::string& animation_name, bool binary_container,
                                           const std::string& output_path) {
  if (anim.keyframes.size() < 4) throw std::runtime_error("the animation needs at least 4 keyframes");
  return scene_gltf_bytes_from(read_file(scene.source), scene, anim, steps_per_segment, animation_name,
                               binary_container, output_path);
}

std::vector<std::uint8_t> scene_gltf_bytes_from(const std::string& bytes, const Scene& scene, const Animation& anim,
                                                int steps_per_segment, const std::string& animation_name,
                                                bool binary_container, const std::string& output_path) {
  if (anim.keyframes.size() < 4) throw std::runtime_error("the animation needs at least 4 keyframes");
  tinygltf::TinyGLTF gltf;
  gltf.SetImageLoader(keep_data_uri_image, nullptr);  // the file's images are written back as they are
  tinygltf::Model m;
  load_gltf<FileError>(gltf, m, bytes, scene.source);
  if (m.buffers.empty()) m.buffers.emplace_back();
  keep_images(m, scene.source, output_path);
  keep_empty_objects(m);

  const GltfSamples samples = gltf_samples(anim, steps_per_segment);
  GltfInputs inputs(samples, [&](const std::vector<float>& times) {
    return append_accessor(m, times, times.size(), TINYGLTF_TYPE_SCALAR, true);
  });
  tinygltf::Animation out;
  out.name = animation_name;
  for (std::size_t r = 0; r < scene.rbt_nodes.size(); ++r) {
    const int node = r < scene.gltf_nodes.size() ? scene.gltf_nodes[r] : -1;
    if (node < 0) continue;  // the sky camera and the ground are Keyframer's, not the file's
    tinygltf::Node& n = m.nodes[static_cast<std::size_t>(node)];
    // A skinned mesh's own transform moves nothing of its mesh (glTF 2.0, 3.7.3.3): no channel, unless nodes hang
    // below it (three.js's exporter puts the skeleton's root under the mesh), which it moves.
    if (n.skin >= 0 && n.children.empty()) continue;
    if (n.matrix.size() == 16) {  // an animated node has T R S, never a matrix (glTF 2.0, 3.7.2)
      glm::dmat4 mat;
      for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) mat[c][k] = n.matrix[static_cast<std::size_t>(4 * c + k)];
      const auto trs = decompose_trs(mat);
      n.matrix.clear();
      if (trs) {  // the reader refused any other
        n.translation = {trs->rbt.t.x, trs->rbt.t.y, trs->rbt.t.z};
        n.rotation = {trs->rbt.r.x, trs->rbt.r.y, trs->rbt.r.z, trs->rbt.r.w};
        n.scale = {trs->scale.x, trs->scale.y, trs->scale.z};
      }
    }
    const std::vector<std::size_t> at = samples_of_node(samples, r);
    if (at.empty()) continue;  // no keys: no channel
    const int input = inputs.of(at);
    const GltfChannelValues v = gltf_channel_values(samples.frames, r, at);
    for (const bool rotation : {false, true}) {
      tinygltf::AnimationSampler s;
      s.input = input;
      s.output = append_accessor(m, rotation ? v.q : v.t, at.size(), rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3,
                                 false);
      s.interpolation = "LINEAR";
      out.samplers.push_back(s);
      tinygltf::AnimationChannel c;
      c.sampler = static_cast<int>(out.samplers.size()) - 1;
      c.target_node = node;
      c.target_path = rotation ? "rotation" : "translation";
      out.channels.push_back(c);
    }
  }
  m.animations.erase(std::remove_if(m.animations.begin(), m.animations.end(),
                                    [&](const tinygltf::Animation& a) { return a.name == animation_name; }),
                     m.animations.end());
  m.animations.push_back(out);
  while (m.buffers[0].data.size() % 4) m.buffers[0].data.push_back(0);
  m.buffers[0].uri.clear();  // embedded (.gltf) or the BIN chunk (.glb)
  std::ostringstream stream;
  if (!gltf.WriteGltfSceneToStream(&m, stream, false, binary_container))
    throw FileError(scene.source + ": tinygltf could not write the scene back");
  const std::string text = stream.str();
  return {text.begin(), text.end()};
}

}  // namespace kf
