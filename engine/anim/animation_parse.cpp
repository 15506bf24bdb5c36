// Readers for both animation formats. Every error is one line: the file, the line or JSON position, the problem.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string_view>

#include "engine/anim/animation_file.h"

namespace kf {

namespace {

// A message from the JSON library quotes the input it stopped at ("last read: '...'"): at most about 80
// characters of it, marked as cut.
std::string cut_quoted_input(const std::string& what) {
  const auto a = what.find('\''), b = what.rfind('\'');
  if (a == std::string::npos || b <= a + 1 + kMaxQuotedChars) return what;
  return what.substr(0, a) + quote_input(std::string_view(what).substr(a + 1, b - a - 1)) + what.substr(b + 1);
}

using nlohmann::json;

}  // namespace

std::optional<Quat> normalised_quat(double w, double x, double y, double z) {
  const double n2 = w * w + x * x + y * y + z * z;
  if (std::abs(n2 - 1.0) <= 1e-12) return Quat(w, x, y, z);
  if (!(n2 > 1e-300) || !std::isfinite(n2)) {
    // Components so large or so small that their squares overflow or underflow: scale by the largest first.
    const double m = std::max({std::abs(w), std::abs(x), std::abs(y), std::abs(z)});
    if (!(m > 0.0) || !std::isfinite(m)) return std::nullopt;  // zero (or not a number at all)
    w /= m;
    x /= m;
    y /= m;
    z /= m;
  }
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  return Quat(w / n, x / n, y / n, z / n);
}

namespace {

// ---- JSON ----

struct JsonReader {
  const std::string& path;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw AnimationFileError(path + ": at " + where + ": " + what);
  }

  static std::string kind(const json& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return "a boolean";
    if (v.is_number()) return "a number";
    if (v.is_string()) return "a string";
    if (v.is_array()) return "an array";
    return "an object";
  }

  const json& field(const json& obj, const char* name, const std::string& where) const {
    auto it = obj.find(name);
    if (it == obj.end()) fail(where, std::string("missing field \"") + name + "\"");
    return *it;
  }

  std::vector<double> numbers(const json& v, std::size_t count, const std::string& where) const {
    if (!v.is_array()) fail(where, "expected an array of " + std::to_string(count) + " numbers, found " + kind(v));
    if (v.size() != count) {
      fail(where, "expected " + std::to_string(count) + " numbers, found " + std::to_string(v.size()));
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) {
      const json& e = v[i];
      const std::string at = where + "[" + std::to_string(i) + "]";
      if (!e.is_number()) fail(at, "expected a number, found " + kind(e));
      const double d = e.get<double>();
      if (!std::isfinite(d)) fail(at, "not a finite number");
      out.push_back(d);
    }
    return out;
  }

  RigTForm rbt(const json& v, const std::string& where) const {
    if (!v.is_object()) fail(where, "expected an object with \"t\" and \"q\", found " + kind(v));
    const auto t = numbers(field(v, "t", where), 3, where + ".t");
    const auto q = numbers(field(v, "q", where), 4, where + ".q");
    const auto quat = normalised_quat(q[0], q[1], q[2], q[3]);
    if (!quat) fail(where + ".q", "a zero-length quaternion");
    return {Vec3(t[0], t[1], t[2]), *quat};
  }

  Animation animation(const json& doc, const std::vector<std::string>& nodes) const {
    if (!doc.is_object()) fail("the top level", "expected an object, found " + kind(doc));
    const json& format = field(doc, "format", "the top level");
    if (format != "keyframer-animation") fail("format", "not a keyframer-animation file");
    const json& version = field(doc, "version", "the top level");
    if (!version.is_number_integer() && !version.is_number_unsigned()) fail("version", "expected an integer");
    if (version.get<long long>() != 1)
      fail("version", "version " + cut_for_message(version.dump()) + " is not supported (only 1)");
    const json& names = field(doc, "nodes", "the top level");
    if (!names.is_array()) fail("nodes", "expected an array of node names, found " + kind(names));
    if (names.size() != nodes.size()) {
      fail("nodes", "expected " + std::to_string(nodes.size()) + " nodes, found " + std::to_string(names.size()));
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (names[i] != nodes[i]) {
        fail("nodes[" + std::to_string(i) + "]",
             "expected \"" + nodes[i] + "\", found " + cut_for_message(names[i].dump()));
      }
    }
    Animation anim;
    if (auto it = doc.find("steps_per_segment"); it != doc.end()) {
      if (!it->is_number_integer() && !it->is_number_unsigned()) fail("steps_per_segment", "expected an integer");
      const long long s = it->get<long long>();
      if (s < kMinStepsPerSegment || s > kMaxStepsPerSegment) {
        fail("steps_per_segment", std::to_string(s) + " is outside 1.." + std::to_string(kMaxStepsPerSegment));
      }
      anim.steps_per_segment = static_cast<int>(s);
    }
    if (auto it = doc.find("interpolation"); it != doc.end()) {
      const auto mode = it->is_string() ? interpolation_from_name(it->get<std::string>()) : std::nullopt;
      if (!mode) fail("interpolation", "expected \"linear\" or \"catmull_rom\", found " + cut_for_message(it->dump()));
      anim.interpolation = *mode;
    }
    if (auto it = doc.find("playback_mode"); it != doc.end()) {
      const auto mode = it->is_string() ? playback_mode_from_name(it->get<std::string>()) : std::nullopt;
      if (!mode) {
        fail("playback_mode", "expected \"once\", \"loop\" or \"ping_pong\", found " + cut_for_message(it->dump()));
      }
      anim.playback_mode = *mode;
    }
    const json& keys = field(doc, "keyframes", "the top level");
    if (!keys.is_array()) fail("keyframes", "expected an array, found " + kind(keys));
    if (keys.size() > kMaxKeyframes) fail("keyframes", "more than " + std::to_string(kMaxKeyframes) + " keyframes");
    for (std::size_t k = 0; k < keys.size(); ++k) {
      const std::string where = "keyframes[" + std::to_string(k) + "]";
      if (!keys[k].is_object()) fail(where, "expected an object with \"rbts\", found " + kind(keys[k]));
      const json& rbts = field(keys[k], "rbts", where);
      if (!rbts.is_array()) fail(where + ".rbts", "expected an array, found " + kind(rbts));
      if (rbts.size() != nodes.size()) {
        fail(where + ".rbts",
             "expected " + std::to_string(nodes.size()) + " RBTs, found " + std::to_string(rbts.size()));
      }
      Frame frame;
      frame.reserve(nodes.size());
      for (std::size_t i = 0; i < rbts.size(); ++i)
        frame.push_back(rbt(rbts[i], where + ".rbts[" + std::to_string(i) + "]"));
      anim.keyframes.push_back(std::move(frame));
      const KeyTiming own = timing(keys[k], where);
      if (own != KeyTiming{} && anim.timing.empty()) anim.timing.resize(k);
      if (!anim.timing.empty()) anim.timing.push_back(own);
    }
    if (auto it = doc.find("range"); it != doc.end()) anim.range = range(*it, anim.keyframes.size());
    return anim;
  }

  // "range": [first, last], shown keyframes (0 .. n-1 of a list of n + 2), first before last.
  KeyRange range(const json& v, std::size_t list_size) const {
    const long long n = static_cast<long long>(list_size) - 2;
    const auto shown = [&] { return n < 2 ? std::string("there are none") : "0 .. " + std::to_string(n - 1); };
    if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer()) {
      fail("range", "expected [first, last], two keyframe numbers, found " + cut_for_message(v.dump()));
    }
    const long long first = v[0].get<long long>(), last = v[1].get<long long>();
    if (first < 0 || last > n - 1 || first >= last) {
      fail("range", "[" + std::to_string(first) + ", " + std::to_string(last) +
                        "] is not a range of shown keyframes, first before last (" + shown() + ")");
    }
    return {static_cast<int>(first), static_cast<int>(last)};
  }

  // A keyframe's optional "steps" (1 .. 1000000) and "ease".
  KeyTiming timing(const json& key, const std::string& where) const {
    KeyTiming own;
    if (auto it = key.find("steps"); it != key.end()) {
      if (!it->is_number_integer() && !it->is_number_unsigned()) {
        fail(where + ".steps", "expected an integer, found " + kind(*it));
      }
      const long long s = it->get<long long>();
      if (s < kMinStepsPerSegment || s > kMaxStepsPerSegment) {
        fail(where + ".steps", std::to_string(s) + " is outside 1.." + std::to_string(kMaxStepsPerSegment));
      }
      own.steps = static_cast<int>(s);
    }
    if (auto it = key.find("ease"); it != key.end()) {
      const auto ease = it->is_string() ? ease_from_name(it->get<std::string>()) : std::nullopt;
      if (!ease) {
        fail(where + ".ease",
             "expected \"linear\", \"in\", \"out\", \"in_out\" or \"hold\", found " + cut_for_message(it->dump()));
      }
      own.ease = *ease;
    }
    return own;
  }
};

// Line and column (1-based) of a byte offset.
std::pair<std::size_t, std::size_t> line_and_column(std::string_view text, std::size_t offset) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

// Refuse deep nesting before parsing, so no parser or destructor recursion can exhaust the stack.
void check_depth(std::string_view text, const std::string& path) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        auto [line, col] = line_and_column(text, i);
        throw AnimationFileError(path + ":" + std::to_string(line) + ":" + std::to_string(col) +
                                 ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

}  // namespace

Animation parse_json_animation(std::string_view text, const std::string& path, const std::vector<std::string>& nodes) {
  if (auto fast = parse_json_animation_fast(text, nodes)) return std::move(*fast);
  return parse_json_animation_full(text, path, nodes);
}

Animation parse_json_animation_full(std::string_view text, const std::string& path,
                                    const std::vector<std::string>& nodes) {
  check_depth(text, path);
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    auto [line, col] = line_and_column(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    if (auto pos = what.find(": "); pos != std::string::npos) what = what.substr(pos + 2);
    if (auto pos = what.find(": "); what.rfind("parse error", 0) == 0 && pos != std::string::npos) {
      what = what.substr(pos + 2);
    }
    throw AnimationFileError(path + ":" + std::to_string(line) + ":" + std::to_string(col) +
                             ": not valid JSON: " + cut_quoted_input(what));
  } catch (const json::out_of_range& e) {
    // A number too large for a double ("1e999"): nlohmann names the literal but not its place.
    std::string what = e.what();
    if (auto pos = what.find("] "); pos != std::string::npos) what = what.substr(pos + 2);
    std::size_t offset = 0;
    if (auto a = what.find('\''), b = what.rfind('\''); a != std::string::npos && b > a) {
      offset = text.find(std::string_view(what).substr(a + 1, b - a - 1));
      if (offset == std::string::npos) offset = 0;
    }
    auto [line, col] = line_and_column(text, offset);
    throw AnimationFileError(path + ":" + std::to_string(line) + ":" + std::to_string(col) +
                             ": not valid JSON: " + cut_quoted_input(what));
  }
  return JsonReader{path}.animation(doc, nodes);
}

// ---- classic text ----

namespace {

struct ClassicReader {
  const std::string& path;
  std::size_t line_no = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw AnimationFileError(path + ":" + std::to_string(line_no) + ": " + what);
  }

  static std::vector<std::string_view> words(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
      if (j > i) out.push_back(line.substr(i, j - i));
      i = j;
    }
    return out;
  }

  long long integer(std::string_view w, const char* what) const {
    long long v = 0;
    auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec == std::errc::result_out_of_range) fail(std::string("absurd ") + what + " " + quote_input(w));
    if (ec != std::errc() || end != w.data() + w.size()) {
      fail(std::string("expected an integer ") + what + ", found " + quote_input(w));
    }
    return v;
  }

  double number(std::string_view w, int index) const {
    if (!w.empty() && w[0] == '+') w.remove_prefix(1);
    double v = 0;
    auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || end != w.data() + w.size()) {
      fail("number " + std::to_string(index + 1) + ": expected a number, found " + quote_input(w));
    }
    if (!std::isfinite(v)) fail("number " + std::to_string(index + 1) + ": not a finite number");
    return v;
  }
};

}  // namespace

Animation parse_classic_animation(std::string_view text, const std::string& path,
                                  const std::vector<std::string>& nodes) {
  ClassicReader reader{path};
  std::vector<std::string_view> lines;
  std::string_view rest(text);
  while (!rest.empty()) {
    const auto nl = rest.find('\n');
    lines.push_back(rest.substr(0, nl));
    rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
  }
  std::size_t next = 0;
  // The next non-blank line, split into words; empty at the end of the file.
  auto next_line = [&]() -> std::vector<std::string_view> {
    while (next < lines.size()) {
      reader.line_no = ++next;
      auto w = ClassicReader::words(lines[next - 1]);
      if (!w.empty()) return w;
    }
    reader.line_no = lines.size() + 1;
    return {};
  };

  auto header = next_line();
  if (header.size() != 2) {
    reader.fail("expected a header 'FRAMES RBTS_PER_FRAME' (two integers), found " + std::to_string(header.size()) +
                " words");
  }
  const long long frames = reader.integer(header[0], "frame count");
  const long long per_frame = reader.integer(header[1], "RBT count");
  if (frames < 0) reader.fail("negative frame count " + std::to_string(frames));
  if (frames > static_cast<long long>(kMaxKeyframes)) {
    reader.fail("absurd frame count " + std::to_string(frames) + " (at most " + std::to_string(kMaxKeyframes) + ")");
  }
  if (per_frame != static_cast<long long>(nodes.size())) {
    reader.fail("expected " + std::to_string(nodes.size()) + " RBTs per frame, found " + std::to_string(per_frame));
  }
  Animation anim;
  for (long long f = 0; f < frames; ++f) {
    Frame frame;
    frame.reserve(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      auto w = next_line();
      if (w.empty()) {
        reader.fail("the file ends early: frame " + std::to_string(f) + " (of " + std::to_string(frames) + ") has " +
                    std::to_string(i) + " of " + std::to_string(nodes.size()) + " RBTs");
      }
      if (w.size() != 7) {
        reader.fail("expected 7 numbers 'tx ty tz qw qx qy qz' for " + nodes[i] + ", found " +
                    std::to_string(w.size()));
      }
      double v[7];
      for (int k = 0; k < 7; ++k) v[k] = reader.number(w[static_cast<std::size_t>(k)], k);
      const auto quat = normalised_quat(v[3], v[4], v[5], v[6]);
      if (!quat) reader.fail("a zero-length quaternion for " + nodes[i]);
      frame.push_back({Vec3(v[0], v[1], v[2]), *quat});
    }
    anim.keyframes.push_back(std::move(frame));
  }
  if (!next_line().empty()) reader.fail("unexpected content after the last frame");
  return anim;
}

}  // namespace kf
