#include "engine/anim/animation_file.h"

#include "engine/anim/gltf_import.h"
#include "engine/runtime/playback_clock.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace kf {

bool Animation::has_gaps() const {
  return !std::all_of(keyframes.begin(), keyframes.end(), [](const Keyframe& f) { return f.holds_every_node(); });
}

bool Animation::timed() const {
  for (const KeyTiming& own : timing) {
    if (own != KeyTiming{}) return true;
  }
  return false;
}

std::string format_double(double value) {
  // "-0" would read back as the integer 0: keep negative zero's sign with a fraction.
  if (value == 0.0 && std::signbit(value)) return "-0.0";
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  (void)ec;  // 64 bytes always hold a shortest double
  return {buf, end};
}

AnimationFormat format_for_path(const std::string& path) {
  const std::string ext = ".txt";
  if (path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0) {
    return AnimationFormat::classic;
  }
  return AnimationFormat::json;
}

bool is_gltf_path(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".gltf" || ext == ".glb";
}

Animation parse_animation(std::string_view text, const std::string& path, const std::vector<std::string>& nodes,
                          std::vector<std::string>* notes, const Frame* rest) {
  if (looks_like_gltf(text)) {
    GltfImportOptions options;
    if (rest) options.rest = *rest;
    GltfImport imported = import_gltf(text, path, nodes, options);
    if (notes) notes->insert(notes->end(), imported.notes.begin(), imported.notes.end());
    return std::move(imported.animation);
  }
  text = without_byte_order_mark(text);  // as some editors save UTF-8; positions count from after it
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw AnimationFileError(path + ":1: the file is empty");
  if (text[first] == '{' || text[first] == '[') return parse_json_animation(text, path, nodes);
  return parse_classic_animation(text, path, nodes);
}

Animation read_animation_file(const std::string& path, const std::vector<std::string>& nodes,
                              std::vector<std::string>* notes, const Frame* rest) {
  // Into the JSON reader's own buffer, so a JSON file is parsed where it was read (no copy, no fresh pages).
  // A file of more than kJsonKeepBytes leaves nothing behind once read (or refused): the keyframes are what it
  // costs.
  struct Release {
    ~Release() { release_json_memory(kJsonKeepBytes); }
  } release;
  std::vector<char>& buffer = json_text_buffer();
  std::size_t size = 0;
  try {
    size = read_file_into(path, buffer, kJsonPadding);
  } catch (const FileError& e) {
    throw AnimationFileError(e.what());
  }
  return parse_animation(std::string_view(buffer.data(), size), path, nodes, notes, rest);
}

namespace {

std::string format_json(const Animation& anim, const std::vector<std::string>& nodes) {
  std::string out = "{\"format\": \"keyframer-animation\", \"version\": 1,\n \"nodes\": [";
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (i) out += ", ";
    out += json_quote(nodes[i]);
  }
  out += "],\n";
  if (!anim.scene.empty()) {
    out += " \"scene\": ";
    out += json_quote(anim.scene);
    out += ",\n";
  }
  if (anim.steps_per_segment) out += " \"steps_per_segment\": " + std::to_string(*anim.steps_per_segment) + ",\n";
  if (anim.interpolation != Interpolation::linear) {
    out += std::string(" \"interpolation\": \"") + interpolation_file_name(anim.interpolation) + "\",\n";
  }
  if (anim.playback_mode != PlaybackMode::once) {
    out += std::string(" \"playback_mode\": \"") + playback_mode_name(anim.playback_mode) + "\",\n";
  }
  if (anim.range) {
    out += " \"range\": [" + std::to_string(anim.range->first) + ", " + std::to_string(anim.range->last) + "],\n";
  }
  out += " \"keyframes\": [";
  for (std::size_t k = 0; k < anim.keyframes.size(); ++k) {
    out += k ? ",\n  {\"rbts\": [" : "\n  {\"rbts\": [";
    const Keyframe& frame = anim.keyframes[k];
    for (std::size_t i = 0; i < frame.size(); ++i) {
      const RigTForm& r = frame[i];
      out += i ? ",\n    " : "\n    ";
      if (!is_key(r)) {
        out += "null";
        continue;
      }
      out += "{\"t\": [" + format_double(r.t.x) + ", " + format_double(r.t.y) + ", " + format_double(r.t.z) +
             "], \"q\": [" + format_double(r.r.w) + ", " + format_double(r.r.x) + ", " + format_double(r.r.y) + ", " +
             format_double(r.r.z) + "]}";
    }
    out += "]";
    if (k < anim.timing.size()) {
      const KeyTiming& own = anim.timing[k];
      if (own.steps) out += ", \"steps\": " + std::to_string(*own.steps);
      if (own.ease == Ease::bezier) {
        const BezierEase& c = own.curve;
        out += ", \"ease\": [" + format_double(c.x1) + ", " + format_double(c.y1) + ", " + format_double(c.x2) + ", " +
               format_double(c.y2) + "]";
      } else if (own.ease != Ease::linear) {
        out += std::string(", \"ease\": \"") + ease_name(own.ease) + "\"";
      }
    }
    out += "}";
  }
  out += anim.keyframes.empty() ? "]}\n" : "\n ]}\n";
  return out;
}

std::string format_classic(const Animation& anim, const std::vector<std::string>& nodes) {
  std::string out = std::to_string(anim.keyframes.size()) + " " + std::to_string(nodes.size()) + "\n";
  for (const Frame& frame : keyframe_values(anim)) {
    for (const RigTForm& r : frame) {
      out += format_double(r.t.x) + " " + format_double(r.t.y) + " " + format_double(r.t.z) + " " +
             format_double(r.r.w) + " " + format_double(r.r.x) + " " + format_double(r.r.y) + " " +
             format_double(r.r.z) + "\n";
    }
  }
  return out;
}

}  // namespace

std::string json_quote(std::string_view text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      static const char* hex = "0123456789abcdef";
      out += "\\u00";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += ch;
    }
  }
  out += '"';
  return out;
}

std::string scene_named_by(const std::string& animation_path) {
  std::string text;
  try {
    text = read_file(animation_path);
  } catch (const FileError&) {
    return "";  // the reader says why
  }
  return scene_named_in(text, animation_path);
}

std::string scene_for(const std::string& animation_path, const std::string& scene_option) {
  return scene_option.empty() ? scene_named_by(animation_path) : scene_option;
}

std::string scene_relative_to(const std::string& scene_path, const std::string& animation_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path folder = fs::absolute(fs::path(animation_path), ec).parent_path();
  const fs::path scene = fs::absolute(fs::path(scene_path), ec);
  const fs::path rel = scene.lexically_relative(folder);
  return (rel.empty() ? scene : rel).generic_string();
}

std::string format_animation(const Animation& anim, const std::vector<std::string>& nodes, AnimationFormat format) {
  return format == AnimationFormat::classic ? format_classic(anim, nodes) : format_json(anim, nodes);
}

std::vector<Frame> keyframe_values(const Animation& anim) {
  if (!anim.has_gaps()) return frames_of(anim.keyframes);
  const SegmentTiming timing(anim.keyframes.size(), anim.timing,
                             anim.steps_per_segment.value_or(PlaybackClock::kDefaultStepsPerSegment));
  const AnimationSnapshot filled(anim.keyframes, anim.interpolation, timing, anim.rest);
  std::vector<Frame> out;
  out.reserve(anim.keyframes.size());
  for (int j = -1; j <= filled.n(); ++j) out.push_back(filled.keyframe(j));
  return out;
}

std::string write_animation_file(const std::string& path, const Animation& anim, const std::vector<std::string>& nodes,
                                 const WriteOptions& options) {
  const AnimationFormat format = format_for_path(path);
  std::string note;
  if (format == AnimationFormat::classic && anim.has_gaps()) {
    note = path + ": the classic format holds whole keyframes: each node's value is written in every keyframe";
  }
  try {
    write_file_atomically(path, format_animation(anim, nodes, format), options);
  } catch (const AnimationFileError&) {
    throw;
  } catch (const FileError& e) {
    throw AnimationFileError(e.what());
  }
  return note;
}

Animation animation_at_steps(std::vector<Frame> keys, const std::vector<std::int64_t>& steps_in,
                             const std::string& where) {
  std::vector<std::int64_t> steps = steps_in;
  if (keys.size() < 2) {  // one key time: a still pose, held for one step
    keys.push_back(keys.back());
    steps.push_back(steps.back() + 1);
  }
  if (keys.size() + 2 > kMaxKeyframes)
    throw AnimationFileError(where + ": more than " + std::to_string(kMaxKeyframes) + " keyframes");
  Animation out;
  out.keyframes.reserve(keys.size() + 2);
  out.keyframes.push_back(keys.front());
  for (Frame& f : keys) out.keyframes.push_back(std::move(f));
  out.keyframes.push_back(out.keyframes.back());
  std::map<std::int64_t, int> lengths;
  for (std::size_t j = 0; j + 1 < steps.size(); ++j) {
    const std::int64_t s = steps[j + 1] - steps[j];
    if (s > kMaxStepsPerSegment)
      throw AnimationFileError(where + ": a segment of " + std::to_string(s) + " steps (at most " +
                               std::to_string(kMaxStepsPerSegment) + ")");
    ++lengths[s];
  }
  const auto common = std::max_element(lengths.begin(), lengths.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
  const int s_common = static_cast<int>(common->first);
  out.steps_per_segment = s_common;
  out.timing.assign(out.keyframes.size(), KeyTiming{});
  for (std::size_t j = 0; j + 1 < steps.size(); ++j) {
    const int s = static_cast<int>(steps[j + 1] - steps[j]);
    if (s != s_common) out.timing[j + 1].steps = s;
  }
  if (!out.timed()) out.timing.clear();
  return out;
}

}  // namespace kf
