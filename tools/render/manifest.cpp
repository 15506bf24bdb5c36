#include "tools/render/manifest.h"

#include <openssl/evp.h>

#include <nlohmann/json.hpp>

#include "engine/io/file_io.h"

namespace kf {

std::string sha256_hex(std::string_view bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (!EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr)) {
    throw std::runtime_error("SHA-256 failed (OpenSSL)");
  }
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < length; ++i) {
    out += kHex[digest[i] >> 4];
    out += kHex[digest[i] & 15];
  }
  return out;
}

std::string pixels_sha256(const RgbaImage& image) {
  return sha256_hex(std::string_view(reinterpret_cast<const char*>(image.pixels.data()), image.pixels.size()));
}

void write_manifest(const std::string& path, const Manifest& m) {
  using nlohmann::json;
  json head = {{"format", "keyframer-manifest"},
               {"version", 1},
               {"animation", m.animation},
               {"animation_sha256", m.animation_sha256},
               {"size", {m.width, m.height}},
               {"view", m.view},
               {"steps_per_segment", m.steps_per_segment},
               {"interpolation", m.interpolation},
               {"onion", m.onion},
               {"trails", m.trails},
               {"device", m.device},
               {"driver_version", m.driver_version},
               {"vulkan_api", m.vulkan_api}};
  if (m.loops) head["loops"] = *m.loops;
  if (!m.scene.empty()) head["scene"] = m.scene;
  // The head on one line, then one frame a line: parts of a farm run can be compared with grep and sort.
  std::string text = head.dump();
  text.pop_back();  // the closing brace
  text += ",\n\"frames\": [";
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    const ManifestFrame& f = m.frames[i];
    text += i ? ",\n" : "\n";
    text += json{{"frame", f.frame}, {"step", f.step}, {"png_sha256", f.png_sha256}, {"pixels_sha256", f.pixels_sha256}}
                .dump();
  }
  text += "\n]}\n";
  write_file_atomically(path, text);
}

Manifest read_manifest(const std::string& path) {
  using nlohmann::json;
  const std::string text = read_file(path);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    throw FileError(path + ": not a manifest: " + cut_for_message(e.what()));
  }
  const auto fail = [&](const std::string& what) -> FileError { return FileError(path + ": " + what); };
  try {
    if (!doc.is_object() || doc.value("format", "") != "keyframer-manifest") {
      throw fail("not a keyframer-manifest file");
    }
    if (doc.value("version", 0) != 1)
      throw fail("manifest version " + doc["version"].dump() + " is not supported (only 1)");
    Manifest m;
    m.animation = doc.at("animation").get<std::string>();
    m.animation_sha256 = doc.at("animation_sha256").get<std::string>();
    m.width = doc.at("size").at(0).get<int>();
    m.height = doc.at("size").at(1).get<int>();
    m.view = doc.at("view").get<std::string>();
    m.steps_per_segment = doc.at("steps_per_segment").get<int>();
    m.interpolation = doc.at("interpolation").get<std::string>();
    m.onion = doc.at("onion").get<bool>();
    m.trails = doc.at("trails").get<std::vector<std::string>>();
    if (doc.contains("loops")) m.loops = doc.at("loops").get<int>();
    if (doc.contains("scene")) m.scene = doc.at("scene").get<std::string>();
    m.device = doc.at("device").get<std::string>();
    m.driver_version = doc.at("driver_version").get<std::uint32_t>();
    m.vulkan_api = doc.at("vulkan_api").get<std::string>();
    for (const json& f : doc.at("frames")) {
      m.frames.push_back({f.at("frame").get<std::int64_t>(), f.at("step").get<std::int64_t>(),
                          f.at("png_sha256").get<std::string>(), f.at("pixels_sha256").get<std::string>()});
    }
    return m;
  } catch (const json::exception& e) {
    // nlohmann's words name the missing key or the wrong type ("key 'view' not found").
    throw fail("a broken manifest: " + cut_for_message(e.what()));
  }
}

}  // namespace kf
