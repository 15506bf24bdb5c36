// The classic text reader and what both readers share (the JSON reader is animation_json.cpp). Every error is one
// line: the file, the line, the problem.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>

#include "engine/anim/animation_file.h"

namespace kf {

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
