#pragma once
// Reading glTF with tinygltf, for the animation importer, the scene reader and the scene export: the file loaded
// from its bytes, and one accessor's elements read as doubles, bounds checked once. Every failure throws
// Error("WHERE: what"), one line.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "engine/io/file_io.h"

namespace kf {

template <class Error>
[[noreturn]] void gltf_fail(const std::string& where, const std::string& what) {
  throw Error(where + ": " + what);
}

// tinygltf's image callback for readers that need no pixels (the importer, the scene export, which writes the
// file's images back as they are). The scene reader decodes its images itself (gltf_scene.cpp): never with
// tinygltf's bundled stb_image.
inline bool keep_image_undecoded(tinygltf::Image*, int, std::string*, std::string*, int, int, const unsigned char*, int,
                                 void*) {
  return true;
}

// The external files a glTF file names (buffers, images), as load_gltf reads them: found relative to the glTF
// file's folder only (tinygltf would also look in the working folder), paths taken as written (tinygltf's default
// expands `~` and variables), read by read_file (regular files only, never /dev/zero), and all of them together
// with the file itself at most kMaxGltfBytes.
inline constexpr std::size_t kMaxGltfBytes = std::size_t{1} << 30;
struct GltfFiles {
  std::string base;      // the glTF file's folder ("" for the working folder)
  std::size_t left = 0;  // bytes the external files may still take
  std::string refused;   // why a file was not read (the first), for the one line
  static bool exists(const std::string& path, void* self) {
    const std::string& base = static_cast<GltfFiles*>(self)->base;
    // FindFile joins the base folder, then ".": only the first is the file's own folder.
    const bool in_base = base.empty() ? path.rfind("./", 0) != 0 : path.rfind(base + "/", 0) == 0;
    std::error_code ec;
    return in_base && std::filesystem::is_regular_file(path, ec);
  }
  static std::string as_is(const std::string& path, void*) { return path; }
  static bool read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* self) {
    GltfFiles& f = *static_cast<GltfFiles*>(self);
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    const std::string too_large = path + ": the file and its external files are larger than Keyframer reads (1 GiB)";
    std::string why;
    if (ec) why = path + ": cannot read it";
    else if (size > f.left) why = too_large;
    if (why.empty()) {
      try {
        const std::string bytes = read_file(path);
        if (bytes.size() > f.left) throw FileError(too_large);  // it grew since
        f.left -= bytes.size();
        out->assign(bytes.begin(), bytes.end());
        return true;
      } catch (const FileError& e) {
        why = e.what();
      }
    }
    if (f.refused.empty()) f.refused = why;
    if (err) *err += why;
    return false;
  }
  static bool no_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "Keyframer writes no file while it reads one";
    return false;
  }
};

// `bytes` (a .glb by its magic, else .gltf text) into `model` with `loader`; `path` names the file in the message
// and resolves its external buffers and images (GltfFiles). Fails with "not a readable glTF binary|file: " and
// tinygltf's first line.
template <class Error>
void load_gltf(tinygltf::TinyGLTF& loader, tinygltf::Model& model, std::string_view bytes, const std::string& path) {
  if (bytes.size() > std::numeric_limits<unsigned int>::max())
    gltf_fail<Error>(path, "too large for a glTF file (over 4 GiB)");
  std::string err, warn;
  const std::string base = std::filesystem::path(path).parent_path().string();
  GltfFiles files{base, kMaxGltfBytes - std::min(kMaxGltfBytes, bytes.size()), {}};
  loader.SetFsCallbacks({&GltfFiles::exists, &GltfFiles::as_is, &GltfFiles::read, &GltfFiles::no_write, &files});
  const bool glb = bytes.size() >= 4 && bytes.substr(0, 4) == "glTF";
  bool ok = false;
  try {  // tinygltf reports through `err`; its JSON library may still throw on strange input
    ok = glb ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<unsigned int>(bytes.size()), base)
             : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                          base);
  } catch (const std::exception& e) {
    err = e.what();
    ok = false;
  }
  if (ok) return;
  if (!files.refused.empty()) gltf_fail<Error>(path, files.refused);
  std::string first = err.substr(0, err.find('\n'));
  if (first.empty()) first = "tinygltf could not read it";
  gltf_fail<Error>(path,
                   std::string("not a readable glTF ") + (glb ? "binary" : "file") + ": " + cut_for_message(first));
}

// Buffer view `index`, which exists, names a buffer that exists and lies within it; else Error("WHERE: ...").
template <class Error>
const tinygltf::BufferView& checked_buffer_view(const tinygltf::Model& m, int index, const std::string& where) {
  if (index < 0 || static_cast<std::size_t>(index) >= m.bufferViews.size())
    gltf_fail<Error>(where, "no buffer view " + std::to_string(index));
  const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(index)];
  if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= m.buffers.size())
    gltf_fail<Error>(where, "no buffer " + std::to_string(v.buffer));
  const std::vector<unsigned char>& data = m.buffers[static_cast<std::size_t>(v.buffer)].data;
  if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset) {
    gltf_fail<Error>(where, "buffer view " + std::to_string(index) + " runs past the end of buffer " +
                                std::to_string(v.buffer) + " (" + std::to_string(data.size()) + " bytes)");
  }
  return v;
}

// Read with its stride and component type; normalised integers as glTF maps them.
template <class Error>
class GltfAccessor {
 public:
  GltfAccessor(const tinygltf::Model& m, int index, const std::string& where) : where_(where) {
    if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size())
      gltf_fail<Error>(where, "no accessor " + std::to_string(index));
    const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(index)];
    if (a.sparse.isSparse) gltf_fail<Error>(where, "a sparse accessor (not read)");
    const tinygltf::BufferView& v = checked_buffer_view<Error>(m, a.bufferView, where);
    components_ = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
    if (components_ <= 0 || size <= 0) gltf_fail<Error>(where, "an accessor of unknown type");
    type_ = a.componentType;
    normalized_ = a.normalized;
    count_ = a.count;
    const std::size_t element = static_cast<std::size_t>(components_ * size);
    stride_ = v.byteStride ? v.byteStride : element;
    if (stride_ < element)
      gltf_fail<Error>(where, "a byte stride of " + std::to_string(stride_) + " under the element's size");
    if (count_ == 0) gltf_fail<Error>(where, "an accessor with no elements");
    // Without overflow: the first element fits, and the last one's offset is within what is left.
    const std::size_t length = v.byteLength;
    if (a.byteOffset > length || element > length - a.byteOffset ||
        count_ - 1 > (length - a.byteOffset - element) / stride_) {
      gltf_fail<Error>(where, std::to_string(count_) + " elements run past the end of buffer view " +
                                  std::to_string(a.bufferView) + " (" + std::to_string(length) + " bytes)");
    }
    base_ = m.buffers[static_cast<std::size_t>(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
  }
  std::size_t count() const { return count_; }
  int components() const { return components_; }
  int component_type() const { return type_; }
  bool normalized() const { return normalized_; }
  double at(std::size_t i, int c) const {
    const unsigned char* p = base_ + i * stride_;
    auto read = [&](auto v) {
      std::memcpy(&v, p + static_cast<std::size_t>(c) * sizeof v, sizeof v);
      return v;
    };
    double x = 0;
    switch (type_) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: x = static_cast<double>(read(float{})); break;
      case TINYGLTF_COMPONENT_TYPE_BYTE:
        x = normalized_ ? std::max(read(std::int8_t{}) / 127.0, -1.0) : read(std::int8_t{});
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        x = normalized_ ? read(std::uint8_t{}) / 255.0 : read(std::uint8_t{});
        break;
      case TINYGLTF_COMPONENT_TYPE_SHORT:
        x = normalized_ ? std::max(read(std::int16_t{}) / 32767.0, -1.0) : read(std::int16_t{});
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        x = normalized_ ? read(std::uint16_t{}) / 65535.0 : read(std::uint16_t{});
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: x = read(std::uint32_t{}); break;
      default: x = std::numeric_limits<double>::quiet_NaN();
    }
    if (!std::isfinite(x)) gltf_fail<Error>(where_, "element " + std::to_string(i) + " is not a finite number");
    return x;
  }

 private:
  std::string where_;
  const unsigned char* base_ = nullptr;
  std::size_t stride_ = 0, count_ = 0;
  int components_ = 0, type_ = 0;
  bool normalized_ = false;
};

}  // namespace kf
