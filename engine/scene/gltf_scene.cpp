#include "engine/scene/gltf_scene.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <map>
#include <set>

#include "engine/image/decode.h"
#include "engine/scene/gltf_accessor.h"
#include "engine/scene/gltf_nodes.h"
#include "engine/scene/robot_scene.h"

namespace kf {

namespace {

using Accessor = GltfAccessor<SceneFileError>;

[[noreturn]] void fail(const std::string& where, const std::string& what) { gltf_fail<SceneFileError>(where, what); }

std::string named(const char* kind, const std::string& name, std::size_t index) {
  std::string s = kind;
  if (!name.empty()) s += " " + quote_input(name, 40);
  s += " (" + std::string(kind) + " " + std::to_string(index) + ")";
  return s;
}

template <class T>
const T& element(const std::vector<T>& list, int index, const std::string& where, const char* what) {
  if (index < 0 || static_cast<std::size_t>(index) >= list.size())
    fail(where, std::string("no ") + what + " " + std::to_string(index));
  return list[static_cast<std::size_t>(index)];
}

std::uint64_t next_serial() {
  static std::atomic<std::uint64_t> serial{0};
  return ++serial;
}

Trs node_trs(const tinygltf::Node& n, const std::string& where) {
  if (n.matrix.size() == 16) {
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[static_cast<std::size_t>(4 * c + r)];
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!std::isfinite(m[c][r])) fail(where, "its matrix holds a number that is not finite");
    const auto trs = decompose_trs(m);
    if (!trs) fail(where, "its matrix is not T R S (a shear or a reflection): Keyframer cannot pose it");
    return *trs;
  }
  Trs out;
  auto finite = [&](const std::vector<double>& v) {
    for (const double x : v)
      if (!std::isfinite(x)) fail(where, "a translation, rotation or scale that is not finite");
  };
  finite(n.translation);
  finite(n.rotation);
  finite(n.scale);
  if (n.translation.size() == 3) out.rbt.t = Vec3(n.translation[0], n.translation[1], n.translation[2]);
  if (n.rotation.size() == 4) {
    const Quat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    const double len = glm::length(q);
    if (!(len > 1e-12)) fail(where, "a zero-length rotation");
    out.rbt.r = q / len;
  }
  if (n.scale.size() == 3) {
    out.scale = Vec3(n.scale[0], n.scale[1], n.scale[2]);
    // Two negative components make no reflection (the determinant is positive): R S is R turned half a turn about
    // the third axis, with the scale's magnitudes, and that is what is kept. One or three negative: a reflection.
    int negative = 0, other = -1;
    for (int i = 0; i < 3; ++i) {
      if (out.scale[i] < 0) ++negative;
      else other = i;
    }
    if (negative == 2) {
      const Quat half(0, other == 0 ? 1 : 0, other == 1 ? 1 : 0, other == 2 ? 1 : 0);  // w, x, y, z
      out.rbt.r = glm::normalize(out.rbt.r * half);
      out.scale = glm::abs(out.scale);
    }
    // A zero factor flattens what is below (all three: hides it, as animators hide a part); it is kept as it is,
    // its other factors' magnitudes with it (a flattened thing has no handedness to keep).
    if (out.scale.x == 0 || out.scale.y == 0 || out.scale.z == 0) out.scale = glm::abs(out.scale);
    if (!(out.scale.x >= 0 && out.scale.y >= 0 && out.scale.z >= 0))
      fail(where, "a scale with one or three negative factors (a reflection): Keyframer cannot pose it");
  }
  return out;
}

// Reads a mesh's primitives into the set; returns their indices.
class MeshReader {
 public:
  MeshReader(const tinygltf::Model& m, const std::string& path, MeshSet& set, const SceneBudget& budget)
      : m_(m), path_(path), set_(set), budget_(budget) {}

  const std::vector<std::size_t>& mesh(int index, const std::string& node_where) {
    if (auto it = done_.find(index); it != done_.end()) return it->second;
    const tinygltf::Mesh& mesh = element(m_.meshes, index, node_where, "mesh");
    const std::string where = path_ + ": " + named("mesh", mesh.name, static_cast<std::size_t>(index));
    std::vector<std::size_t> out;
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      out.push_back(set_.primitives.size());
      set_.primitives.push_back(primitive(mesh.primitives[p], where + ", primitive " + std::to_string(p)));
    }
    return done_[index] = std::move(out);
  }

 private:
  MeshPrimitive primitive(const tinygltf::Primitive& p, const std::string& where) {
    static const char* kModes[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                   "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
    const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      const std::string name = mode >= 0 && mode < 7 ? kModes[mode] : "unknown";
      fail(where, "mode " + std::to_string(mode) + " (" + name + "): only triangles (lists, strips, fans) are drawn");
    }
    if (!p.targets.empty())
      fail(where, std::to_string(p.targets.size()) + " morph targets: not drawn (Keyframer poses nodes, not morphs)");
    auto attribute = [&](const char* name) -> int {
      const auto it = p.attributes.find(name);
      return it == p.attributes.end() ? -1 : it->second;
    };
    if (attribute("POSITION") < 0) fail(where, "no POSITION");
    const Accessor pos(m_, attribute("POSITION"), where + " POSITION");
    if (pos.components() != 3 || pos.component_type() != TINYGLTF_COMPONENT_TYPE_FLOAT)
      fail(where + " POSITION", "positions must be float VEC3");
    const std::size_t n = pos.count();
    count_vertices(n, where);
    auto same_count = [&](const Accessor& a, const char* name, int components) {
      if (a.count() != n)
        fail(where + " " + name, std::to_string(a.count()) + " elements for " + std::to_string(n) + " positions");
      if (a.components() != components)
        fail(where + " " + name,
             "needs " + std::to_string(components) + " components, found " + std::to_string(a.components()));
    };
    MeshPrimitive out;
    out.material = p.material;
    if (p.material >= static_cast<int>(m_.materials.size())) fail(where, "no material " + std::to_string(p.material));
    out.vertices.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      MeshVertex& v = out.vertices[i];
      v = MeshVertex{};
      for (int c = 0; c < 3; ++c) v.position[c] = static_cast<float>(pos.at(i, c));
      v.weights[0] = 1.0f;
    }
    const bool has_normals = attribute("NORMAL") >= 0;
    if (has_normals) {
      const Accessor a(m_, attribute("NORMAL"), where + " NORMAL");
      same_count(a, "NORMAL", 3);
      for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) out.vertices[i].normal[c] = static_cast<float>(a.at(i, c));
    }
    if (attribute("TEXCOORD_0") >= 0) {
      const Accessor a(m_, attribute("TEXCOORD_0"), where + " TEXCOORD_0");
      same_count(a, "TEXCOORD_0", 2);
      if (a.component_type() != TINYGLTF_COMPONENT_TYPE_FLOAT && !a.normalized())
        fail(where + " TEXCOORD_0", "texture coordinates must be floats or normalised integers");
      for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 2; ++c) out.vertices[i].uv[c] = static_cast<float>(a.at(i, c));
    }
    if (attribute("JOINTS_0") >= 0 && attribute("WEIGHTS_0") >= 0) {
      const Accessor j(m_, attribute("JOINTS_0"), where + " JOINTS_0");
      same_count(j, "JOINTS_0", 4);
      if (j.component_type() != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
          j.component_type() != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
        fail(where + " JOINTS_0", "joints must be unsigned 8 or 16 bit");
      const Accessor w(m_, attribute("WEIGHTS_0"), where + " WEIGHTS_0");
      same_count(w, "WEIGHTS_0", 4);
      if (w.component_type() != TINYGLTF_COMPONENT_TYPE_FLOAT && !w.normalized())
        fail(where + " WEIGHTS_0", "weights must be floats or normalised 8 or 16 bit integers");
      for (std::size_t i = 0; i < n; ++i) {
        MeshVertex& v = out.vertices[i];
        float best = -1.0f;
        for (int c = 0; c < 4; ++c) {
          v.joints[c] = static_cast<std::uint32_t>(j.at(i, c));
          v.weights[c] = static_cast<float>(w.at(i, c));
        }
        for (int c = 0; c < 4; ++c) {  // the largest weight; the lowest joint index on a tie
          if (v.weights[c] > best || (v.weights[c] == best && v.joints[c] < v.pick_joint)) {
            best = v.weights[c];
            v.pick_joint = v.joints[c];
          }
        }
      }
    }
    // Four joints a vertex are drawn; a fifth and on (JOINTS_1 / WEIGHTS_1 with any weight) would be drawn wrong, so
    // the file is refused in one line instead (all-zero extra weights change nothing and are ignored).
    if (attribute("WEIGHTS_1") >= 0) {
      const Accessor w(m_, attribute("WEIGHTS_1"), where + " WEIGHTS_1");
      for (std::size_t i = 0; i < w.count(); ++i) {
        for (int c = 0; c < w.components(); ++c) {
          if (w.at(i, c) != 0.0) {
            fail(where + " WEIGHTS_1",
                 "vertex " + std::to_string(i) + " has more than four joints (Keyframer skins with four a vertex)");
          }
        }
      }
    }
    if (p.indices >= 0) {
      const Accessor a(m_, p.indices, where + " indices");
      if (a.components() != 1 || (a.component_type() != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                  a.component_type() != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                  a.component_type() != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        fail(where + " indices", "indices must be unsigned 8, 16 or 32 bit scalars");
      count_indices(a.count(), where);
      out.indices.resize(a.count());
      for (std::size_t i = 0; i < a.count(); ++i) {
        const double k = a.at(i, 0);
        if (k >= static_cast<double>(n))
          fail(where + " indices",
               "index " + std::to_string(static_cast<std::uint64_t>(k)) + " of " + std::to_string(n) + " vertices");
        out.indices[i] = static_cast<std::uint32_t>(k);
      }
    } else {
      out.indices.resize(n);
      for (std::size_t i = 0; i < n; ++i) out.indices[i] = static_cast<std::uint32_t>(i);
    }
    if (mode != TINYGLTF_MODE_TRIANGLES) {
      if (out.indices.size() > 2) count_indices(3 * (out.indices.size() - 2) - out.indices.size(), where);
      out.indices = triangle_list(out.indices, mode == TINYGLTF_MODE_TRIANGLE_FAN);
    }
    if (out.indices.size() % 3 != 0)
      fail(where, std::to_string(out.indices.size()) + " indices: not a whole number of triangles");
    if (!has_normals) {
      if (out.indices.size() > out.vertices.size()) count_vertices(out.indices.size() - out.vertices.size(), where);
      flat_normals(out);
    }
    return out;
  }

  // The scene's vertices and indices in all, as drawn (strips and fans as lists, a primitive without normals one
  // vertex an index), within the budgets; each mesh counts once however many nodes draw it.
  void count_vertices(std::size_t n, const std::string& where) {
    vertices_ += n;
    if (vertices_ > budget_.vertices)
      fail(where, "the meshes hold more than " + std::to_string(budget_.vertices) +
                      " vertices in all (as drawn): more than Keyframer draws");
  }
  void count_indices(std::size_t n, const std::string& where) {
    indices_ += n;
    if (indices_ > budget_.indices)
      fail(where, "the meshes hold more than " + std::to_string(budget_.indices) +
                      " indices in all (as drawn): more than Keyframer draws");
  }

  // A strip's or a fan's triangles as a list, by glTF 2.0's formulas (3.7.2.1): strip triangle i is
  // (v_i, v_{i + 1 + i % 2}, v_{i + 2 - i % 2}), fan triangle i is (v_{i + 1}, v_{i + 2}, v_0).
  static std::vector<std::uint32_t> triangle_list(const std::vector<std::uint32_t>& v, bool fan) {
    std::vector<std::uint32_t> out;
    if (v.size() < 3) return out;
    out.reserve(3 * (v.size() - 2));
    for (std::size_t i = 0; i + 2 < v.size(); ++i) {
      if (fan) out.insert(out.end(), {v[i + 1], v[i + 2], v[0]});
      else out.insert(out.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
    }
    return out;
  }

  // No NORMAL: each triangle gets its own three vertices with its face's normal.
  static void flat_normals(MeshPrimitive& p) {
    std::vector<MeshVertex> flat;
    flat.reserve(p.indices.size());
    for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
      MeshVertex a = p.vertices[p.indices[t]], b = p.vertices[p.indices[t + 1]], c = p.vertices[p.indices[t + 2]];
      const glm::vec3 pa = glm::make_vec3(a.position), pb = glm::make_vec3(b.position), pc = glm::make_vec3(c.position);
      glm::vec3 nrm = glm::cross(pb - pa, pc - pa);
      const float len = glm::length(nrm);
      nrm = len > 0 ? nrm / len : glm::vec3(0, 1, 0);
      for (MeshVertex* v : {&a, &b, &c}) {
        for (int k = 0; k < 3; ++k) v->normal[k] = nrm[k];
        flat.push_back(*v);
      }
    }
    p.vertices = std::move(flat);
    for (std::size_t i = 0; i < p.indices.size(); ++i) p.indices[i] = static_cast<std::uint32_t>(i);
  }

  const tinygltf::Model& m_;
  const std::string& path_;
  MeshSet& set_;
  std::map<int, std::vector<std::size_t>> done_;
  const SceneBudget& budget_;
  std::size_t vertices_ = 0, indices_ = 0;
};

glm::dmat4 accessor_matrix(const Accessor& a, std::size_t i) {
  glm::dmat4 m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = a.at(i, 4 * c + r);
  return m;
}

// PNG or JPEG bytes into `image` as 8-bit RGBA.
bool decode_into(tinygltf::Image& image, const unsigned char* bytes, std::size_t size, std::string& error) {
  RgbaImage decoded;
  if (!decode_png_or_jpeg(bytes, size, decoded, error)) return false;
  image.width = decoded.width;
  image.height = decoded.height;
  image.component = 4;
  image.bits = 8;
  image.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image.image = std::move(decoded.pixels);
  return true;
}

// An image in a buffer view, decoded here with the view's bounds checked (decode_gltf_image left it to us).
void decode_from_buffer_view(const tinygltf::Model& model, tinygltf::Image& image, const std::string& where) {
  const tinygltf::BufferView& view = checked_buffer_view<SceneFileError>(model, image.bufferView, where);
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  std::string error;
  if (!decode_into(image, data.data() + view.byteOffset, view.byteLength, error)) fail(where, error);
}

// tinygltf's image callback: PNG and JPEG decoded by engine/image/decode.h (libpng, libjpeg-turbo), never by
// tinygltf's bundled stb_image (fuzz_scene found Debian's stb reading past a broken PNG). A failure is tinygltf's
// error "image N: what", which fails the load in one line.
// Only images that a drawn material uses are decoded (after the load, decoded_image): the callback keeps the bytes
// of an image a data: URI or an external file holds, still encoded (width 0 says so).
bool decode_gltf_image(tinygltf::Image* image, int index, std::string* err, std::string*, int, int,
                       const unsigned char* bytes, int size, void*) {
  // tinygltf hands over an image in a buffer view without checking the view against its buffer: a broken file's
  // bytes would be read past the buffer's end. Those are decoded after the load, bounds checked.
  if (image->bufferView >= 0) return true;
  if (size <= 0) {
    if (err) *err += "image " + std::to_string(index) + ": no bytes\n";
    return false;
  }
  image->image.assign(bytes, bytes + size);
  image->width = 0;
  return true;
}

MeshImage decoded_image(const tinygltf::Model& model, tinygltf::Image& image, const std::string& where) {
  if (image.bufferView >= 0 && image.image.empty()) decode_from_buffer_view(model, image, where);
  if (image.bufferView < 0 && image.width == 0 && !image.image.empty()) {
    const std::vector<unsigned char> encoded = std::move(image.image);
    std::string error;
    if (!decode_into(image, encoded.data(), encoded.size(), error)) fail(where, error);
  }
  // Every decoded image is 8-bit RGBA (decode_into); an external file that could not be read has no pixels.
  if (image.image.empty() || image.width <= 0 || image.height <= 0)
    fail(where, "no pixels (the image could not be decoded)");
  MeshImage out;
  out.width = image.width;
  out.height = image.height;
  out.rgba = std::move(image.image);
  return out;
}

}  // namespace

// Where everything is in the rest pose: every skinned vertex as posed, every other mesh's vertices, and the node
// origins when there is no mesh.
void scene_bounds(const Scene& scene, glm::dvec3& lo, glm::dvec3& hi) {
  lo = glm::dvec3(std::numeric_limits<double>::infinity());
  hi = -lo;
  std::vector<WorldPlacement> placements;
  world_placements(scene, placements);
  auto add = [&](const glm::dvec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  };
  static const MeshSet kNoMeshes;
  const MeshSet& set = scene.meshes ? *scene.meshes : kNoMeshes;
  for (const MeshInstance& inst : set.instances) {
    std::vector<glm::dmat4> joints;
    if (inst.skin >= 0) {
      const MeshSkin& skin = set.skins[static_cast<std::size_t>(inst.skin)];
      for (std::size_t j = 0; j < skin.joints.size(); ++j)
        joints.push_back(placements[skin.joints[j]].matrix * skin.inverse_bind[j]);
    } else {
      joints.push_back(placements[inst.node].matrix);
    }
    for (const std::size_t p : inst.primitives) {
      for (const MeshVertex& v : set.primitives[p].vertices) {
        glm::dmat4 m(0.0);
        for (int k = 0; k < 4; ++k) m += static_cast<double>(v.weights[k]) * joints[v.joints[k]];
        add(glm::dvec3(m * glm::dvec4(v.position[0], v.position[1], v.position[2], 1.0)));
      }
    }
  }
  if (!std::isfinite(lo.x)) {
    for (std::size_t i = 2; i < placements.size(); ++i) add(glm::dvec3(placements[i].matrix[3]));
  }
  if (!std::isfinite(lo.x)) lo = hi = glm::dvec3(0.0);
}

namespace {

// The stages of reading a scene: the file (tinygltf, and the extensions it requires), the default scene's node
// order, the scene graph of those nodes, the meshes' materials, images and skins, each mesh node's instance, then
// the sky camera and the ground placed around it all, and the eyes.
void load_scene_model(tinygltf::Model& model, std::string_view bytes, const std::string& path) {
  if (bytes.size() > kMaxSceneBytes) fail(path, "larger than Keyframer reads (1 GiB)");  // with its external files
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(decode_gltf_image, nullptr);
  load_gltf<SceneFileError>(loader, model, bytes, path);
  if (!model.extensionsRequired.empty()) {
    std::string names;
    for (const std::string& e : model.extensionsRequired) names += (names.empty() ? "" : ", ") + cut_for_message(e, 40);
    fail(path, "requires " + names + ", which Keyframer does not draw");
  }
}

std::vector<OrderedNode> scene_order(const tinygltf::Model& model, const std::string& path) {
  if (model.scenes.empty()) fail(path, "no scene in the file");
  const int scene_index = model.defaultScene >= 0 ? model.defaultScene : 0;
  const tinygltf::Scene& gscene = element(model.scenes, scene_index, path, "scene");

  std::vector<std::vector<int>> children;
  for (const tinygltf::Node& n : model.nodes) children.push_back(n.children);
  std::vector<OrderedNode> order;
  try {
    order = preorder_nodes(children, gscene.nodes);
  } catch (const std::invalid_argument& e) {
    fail(path, e.what());
  }

  return order;
}

// The sky, the ground and the nodes in `order` under the root; returns each glTF node's frame index.
std::map<int, std::size_t> build_node_tree(const tinygltf::Model& model, const std::vector<OrderedNode>& order,
                                           const std::string& path, Scene& scene) {
  scene.source = path;
  scene.root = std::make_shared<SgTransformNode>("root");
  scene.sky = std::make_shared<SgRbtNode>("sky", RigTForm());
  scene.ground = std::make_shared<SgRbtNode>("ground", RigTForm());
  scene.root->add_child(scene.sky);
  scene.root->add_child(scene.ground);
  std::set<std::string> taken{"sky", "ground"};
  std::vector<std::shared_ptr<SgRbtNode>> nodes;  // by place in `order`
  std::map<int, std::size_t> frame_of;            // glTF index -> frame index
  for (std::size_t i = 0; i < order.size(); ++i) {
    const int gi = order[i].gltf_index;
    const tinygltf::Node& gn = model.nodes[static_cast<std::size_t>(gi)];
    const std::string name = gltf_frame_name(gn.name, gi, taken);
    const Trs trs = node_trs(gn, path + ": " + named("node", gn.name, static_cast<std::size_t>(gi)));
    auto node = std::make_shared<SgRbtNode>(name, trs.rbt);
    node->set_scale(trs.scale);
    (order[i].parent < 0 ? *scene.root
                         : static_cast<SgTransformNode&>(*nodes[static_cast<std::size_t>(order[i].parent)]))
        .add_child(node);
    nodes.push_back(node);
    frame_of[gi] = i + 2;
  }
  scene.rbt_nodes = {scene.sky, scene.ground};
  scene.rbt_nodes.insert(scene.rbt_nodes.end(), nodes.begin(), nodes.end());
  scene.parents = {-1, -1};
  for (const OrderedNode& o : order) scene.parents.push_back(o.parent < 0 ? -1 : o.parent + 2);
  scene.gltf_nodes = {-1, -1};
  for (const OrderedNode& o : order) scene.gltf_nodes.push_back(o.gltf_index);

  return frame_of;
}

void read_materials(const tinygltf::Model& model, const std::string& path, MeshSet& set) {
  for (std::size_t i = 0; i < model.materials.size(); ++i) {
    const tinygltf::Material& mat = model.materials[i];
    const std::string where = path + ": " + named("material", mat.name, i);
    MeshMaterial out;
    const auto& f = mat.pbrMetallicRoughness.baseColorFactor;
    if (f.size() == 4) out.colour = glm::vec4(f[0], f[1], f[2], f[3]);
    const int tex = mat.pbrMetallicRoughness.baseColorTexture.index;
    if (tex >= 0) {
      if (mat.pbrMetallicRoughness.baseColorTexture.texCoord != 0)
        fail(where, "its base colour texture uses TEXCOORD_" +
                        std::to_string(mat.pbrMetallicRoughness.baseColorTexture.texCoord) + " (TEXCOORD_0 is read)");
      const tinygltf::Texture& texture = element(model.textures, tex, where, "texture");
      out.image = texture.source;
      element(model.images, out.image, where, "image");
      if (texture.sampler >= 0)
        out.nearest =
            element(model.samplers, texture.sampler, where, "sampler").magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST;
    }
    set.materials.push_back(out);
  }
}

// The skins that the default scene's mesh nodes use; any other (a skin of another scene, whose joints this one lacks)
// is left empty, never read.
void read_skins(const tinygltf::Model& model, const std::vector<OrderedNode>& order, const std::string& path,
                const std::map<int, std::size_t>& frame_of, MeshSet& set) {
  std::vector<bool> used(model.skins.size(), false);
  for (const OrderedNode& o : order) {
    const int skin = model.nodes[static_cast<std::size_t>(o.gltf_index)].skin;
    if (skin >= 0 && static_cast<std::size_t>(skin) < used.size() &&
        model.nodes[static_cast<std::size_t>(o.gltf_index)].mesh >= 0)
      used[static_cast<std::size_t>(skin)] = true;
  }
  for (std::size_t s = 0; s < model.skins.size(); ++s) {
    const tinygltf::Skin& skin = model.skins[s];
    const std::string where = path + ": " + named("skin", skin.name, s);
    MeshSkin out;
    if (!used[s]) {
      set.skins.push_back(std::move(out));
      continue;
    }
    for (const int j : skin.joints) {
      const auto it = frame_of.find(j);
      if (it == frame_of.end()) fail(where, "joint node " + std::to_string(j) + " is not in the scene");
      out.joints.push_back(it->second);
    }
    if (skin.inverseBindMatrices >= 0) {
      const Accessor a(model, skin.inverseBindMatrices, where + " inverseBindMatrices");
      if (a.components() != 16 || a.count() != out.joints.size())
        fail(where + " inverseBindMatrices",
             "needs one float MAT4 per joint (" + std::to_string(out.joints.size()) + ")");
      for (std::size_t j = 0; j < a.count(); ++j) out.inverse_bind.push_back(accessor_matrix(a, j));
    } else {
      out.inverse_bind.assign(out.joints.size(), glm::dmat4(1.0));
    }
    set.skins.push_back(std::move(out));
  }
}

// One instance for each node with a mesh, its joints checked against its skin; the joint matrices a frame computes
// (each skinned instance's joints, 1 for another) within the budget.
void read_mesh_instances(const tinygltf::Model& model, const std::vector<OrderedNode>& order, const std::string& path,
                         MeshSet& set, const SceneBudget& budget) {
  MeshReader meshes(model, path, set, budget);
  // A mesh that a skinned node draws keeps its joints for it; a node that draws it without a skin gets a rigid copy.
  std::set<int> skinned_meshes;
  for (const OrderedNode& o : order) {
    const tinygltf::Node& gn = model.nodes[static_cast<std::size_t>(o.gltf_index)];
    if (gn.mesh >= 0 && gn.skin >= 0) skinned_meshes.insert(gn.mesh);
  }
  std::map<int, std::vector<std::size_t>> rigid_copies;
  std::size_t joint_matrices = 0;  // a frame's, within the budget
  for (std::size_t i = 0; i < order.size(); ++i) {
    const int gi = order[i].gltf_index;
    const tinygltf::Node& gn = model.nodes[static_cast<std::size_t>(gi)];
    if (gn.mesh < 0) continue;
    const std::string where = path + ": " + named("node", gn.name, static_cast<std::size_t>(gi));
    MeshInstance inst;
    inst.node = i + 2;
    inst.primitives = meshes.mesh(gn.mesh, where);
    // The largest joint a vertex names, checked against this node's skin (a mesh may be shared by several nodes).
    std::uint32_t max_joint = 0;
    for (const std::size_t p : inst.primitives) {
      for (const MeshVertex& v : set.primitives[p].vertices)
        max_joint = std::max({max_joint, v.joints[0], v.joints[1], v.joints[2], v.joints[3]});
    }
    if (gn.skin >= 0) {
      const MeshSkin& skin = element(set.skins, gn.skin, where, "skin");
      if (max_joint >= skin.joints.size())
        fail(where, "a vertex names joint " + std::to_string(max_joint) + " of a skin with " +
                        std::to_string(skin.joints.size()));
      inst.skin = gn.skin;
    } else if (max_joint > 0) {
      // Joints without a skin: drawn rigidly with its node (every vertex through matrix 0), in place, or in a copy
      // where a skinned node draws the same mesh (made once a mesh).
      if (skinned_meshes.count(gn.mesh) != 0) {
        auto [it, fresh] = rigid_copies.try_emplace(gn.mesh);
        if (fresh) {
          for (const std::size_t p : inst.primitives) {
            it->second.push_back(set.primitives.size());
            set.primitives.push_back(set.primitives[p]);
          }
        }
        inst.primitives = it->second;
      }
      for (const std::size_t p : inst.primitives)
        for (MeshVertex& v : set.primitives[p].vertices) {
          std::fill(v.joints, v.joints + 4, 0u);
          v.weights[0] = 1.0f;
          v.weights[1] = v.weights[2] = v.weights[3] = 0.0f;
          v.pick_joint = 0;
        }
    }
    joint_matrices += inst.skin >= 0 ? set.skins[static_cast<std::size_t>(inst.skin)].joints.size() : 1;
    if (joint_matrices > budget.joint_matrices)
      fail(path, "more than " + std::to_string(budget.joint_matrices) +
                     " joint matrices a frame (skinned instances x their joints): more than Keyframer draws");
    set.instances.push_back(std::move(inst));
  }
}

void place_sky_and_ground(Scene& scene) {
  // The sky camera sees the whole scene; the ground lies under it.
  glm::dvec3 lo, hi;
  scene_bounds(scene, lo, hi);
  const glm::dvec3 c = (lo + hi) / 2.0;
  double r = glm::length(hi - lo) / 2.0;
  if (!(r > 1e-9)) r = 1.0;
  scene.sky->set_rbt(RigTForm(c + glm::dvec3(0, 0, r / std::sin(glm::radians(30.0)))));
  const double g = std::max(1.0, r / 5.0);
  scene.ground->add_child(
      std::make_shared<SgShapeNode>("ground_shape", ShapeKind::ground, kGroundColour,
                                    glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(c.x, lo.y, c.z)),
                                               glm::dvec3(kGroundHalfSize * g, 1.0, kGroundHalfSize * g))));
}

void collect_eyes(const tinygltf::Model& model, const std::map<int, std::size_t>& frame_of, Scene& scene) {
  scene.eyes = {scene.sky.get()};
  for (std::size_t gi = 0; gi < model.nodes.size(); ++gi) {
    if (model.nodes[gi].camera < 0) continue;
    const auto it = frame_of.find(static_cast<int>(gi));
    if (it != frame_of.end()) scene.eyes.push_back(scene.rbt_nodes[it->second].get());
  }
}

// The images a drawn material uses, decoded (every other one left empty: it is never sampled), their pixels in all
// within the budget.
void decode_used_images(tinygltf::Model& model, const std::string& path, MeshSet& set, const SceneBudget& budget) {
  std::vector<bool> used(model.images.size(), false);
  for (const MeshInstance& inst : set.instances) {
    for (const std::size_t p : inst.primitives) {
      const int material = set.primitives[p].material;
      if (material < 0 || static_cast<std::size_t>(material) >= set.materials.size()) continue;
      const int image = set.materials[static_cast<std::size_t>(material)].image;
      if (image >= 0 && static_cast<std::size_t>(image) < used.size()) used[static_cast<std::size_t>(image)] = true;
    }
  }
  std::size_t pixels = 0;
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    if (!used[i]) {
      set.images.emplace_back();  // not decoded: no drawn material samples it
      continue;
    }
    set.images.push_back(decoded_image(model, model.images[i], path + ": " + named("image", model.images[i].name, i)));
    pixels += static_cast<std::size_t>(set.images.back().width) * static_cast<std::size_t>(set.images.back().height);
    if (pixels > budget.pixels)
      fail(
          path + ": " + named("image", model.images[i].name, i),
          "the textures hold more than " + std::to_string(budget.pixels) + " pixels in all: more than Keyframer draws");
  }
}

}  // namespace

Scene parse_gltf_scene(std::string_view bytes, const std::string& path, const SceneBudget& budget) {
  tinygltf::Model model;
  load_scene_model(model, bytes, path);
  const std::vector<OrderedNode> order = scene_order(model, path);
  Scene scene;
  const std::map<int, std::size_t> frame_of = build_node_tree(model, order, path, scene);
  auto set = std::make_shared<MeshSet>();
  set->serial = next_serial();
  read_materials(model, path, *set);
  read_skins(model, order, path, frame_of, *set);
  read_mesh_instances(model, order, path, *set, budget);
  decode_used_images(model, path, *set, budget);
  scene.meshes = set;
  place_sky_and_ground(scene);
  collect_eyes(model, frame_of, scene);
  return scene;
}

Scene read_gltf_scene(const std::string& path) {
  std::string bytes;
  try {
    bytes = read_file(path);
  } catch (const FileError& e) {
    throw SceneFileError(e.what());
  }
  return parse_gltf_scene(bytes, path);
}

Scene load_scene(const std::string& path) { return path.empty() ? make_robot_scene() : read_gltf_scene(path); }

}  // namespace kf
