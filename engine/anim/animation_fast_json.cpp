// The fast path for reading JSON animation files: one pass over the text for the exact schema. It only ever
// succeeds; on anything it does not expect (an escape, an unknown or repeated field, a value out of range, an
// error of any kind) it gives up and the full reader (animation_parse.cpp) reads the file and words the error.
// It accepts a subset of what the full reader accepts, with the same doubles (from_chars rounds correctly, as
// strtod does).
#include <atomic>
#include <charconv>
#include <cstring>
#include <exception>
#include <optional>
#include <string_view>
#include <thread>

#include "engine/anim/animation_file.h"

namespace kf {

namespace {

class FastJson {
 public:
  FastJson(std::string_view text, std::size_t split_above)
      : p_(text.data()), end_(text.data() + text.size()), split_above_(split_above) {}

  std::optional<Animation> animation(const std::vector<std::string>& nodes) {
    Animation anim;
    bool seen_format = false, seen_version = false, seen_nodes = false, seen_keys = false, seen_s = false,
         seen_interp = false;
    if (!take('{')) return std::nullopt;
    do {
      std::string_view key;
      if (!string(key) || !take(':')) return std::nullopt;
      if (key == "format" && !seen_format) {
        std::string_view v;
        if (!string(v) || v != "keyframer-animation") return std::nullopt;
        seen_format = true;
      } else if (key == "version" && !seen_version) {
        long long v = 0;
        if (!integer(v) || v != 1) return std::nullopt;
        seen_version = true;
      } else if (key == "nodes" && !seen_nodes) {
        if (!take('[')) return std::nullopt;
        for (std::size_t i = 0; i < nodes.size(); ++i) {
          std::string_view v;
          if ((i > 0 && !take(',')) || !string(v) || v != nodes[i]) return std::nullopt;
        }
        if (!take(']')) return std::nullopt;
        seen_nodes = true;
      } else if (key == "steps_per_segment" && !seen_s) {
        long long v = 0;
        if (!integer(v) || v < kMinStepsPerSegment || v > kMaxStepsPerSegment) return std::nullopt;
        anim.steps_per_segment = static_cast<int>(v);
        seen_s = true;
      } else if (key == "interpolation" && !seen_interp) {
        std::string_view v;
        if (!string(v)) return std::nullopt;
        const auto mode = interpolation_from_name(v);
        if (!mode) return std::nullopt;
        anim.interpolation = *mode;
        seen_interp = true;
      } else if (key == "keyframes" && !seen_keys) {
        if (!keyframes(anim, nodes.size())) return std::nullopt;
        seen_keys = true;
      } else {
        return std::nullopt;
      }
    } while (take(','));
    if (!take('}') || !seen_format || !seen_version || !seen_nodes || !seen_keys) return std::nullopt;
    skip_space();
    if (p_ != end_) return std::nullopt;
    return anim;
  }

 private:
  void skip_space() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\r' || *p_ == '\t')) ++p_;
  }
  bool take(char c) {
    skip_space();
    if (p_ < end_ && *p_ == c) {
      ++p_;
      return true;
    }
    return false;
  }
  bool string(std::string_view& out) {
    if (!take('"')) return false;
    const char* start = p_;
    while (p_ < end_ && *p_ != '"') {
      if (*p_ == '\\' || static_cast<unsigned char>(*p_) < 0x20) return false;  // escapes: the full reader's
      ++p_;
    }
    if (p_ == end_) return false;
    out = std::string_view(start, static_cast<std::size_t>(p_ - start));
    ++p_;
    return true;
  }
  // Where a JSON number begins: an optional '-', then a digit, and no leading zero. This refuses what from_chars
  // would read and JSON does not (inf, nan, a leading '+', "01"); `digits` is left at the first digit.
  bool number_start(const char*& digits) {
    skip_space();
    const char* q = p_;
    if (q < end_ && *q == '-') ++q;
    if (q == end_ || !digit(*q)) return false;
    if (*q == '0' && q + 1 < end_ && digit(q[1])) return false;
    digits = q;
    return true;
  }
  bool integer(long long& out) {
    const char* digits = nullptr;
    if (!number_start(digits)) return false;
    auto [e, ec] = std::from_chars(p_, end_, out);
    if (ec != std::errc() || (e < end_ && (*e == '.' || *e == 'e' || *e == 'E'))) return false;  // not an integer
    p_ = e;
    return true;
  }
  // One pass: from_chars reads the number where it stands, and point checks refuse what JSON does not allow but
  // from_chars does (see number_start, and a '.' with no digit after it).
  bool number(double& out) {
    const char* digits = nullptr;
    if (!number_start(digits)) return false;
    const char* s = p_;
    auto [e, ec] = std::from_chars(s, end_, out);
    if (ec != std::errc()) return false;  // out of range: the full reader words it
    const auto* dot = static_cast<const char*>(std::memchr(digits, '.', static_cast<std::size_t>(e - digits)));
    if (dot && (dot + 1 == e || !digit(dot[1]))) return false;  // "1." or "1.e5"
    // As the full reader does: an integer token is an integer first, so "-0" is 0. (Every other integer token
    // converts to the same double either way: both round to nearest.)
    if (out == 0.0 && e - s == 2) out = 0.0;
    p_ = e;
    return true;
  }
  static bool digit(char c) { return c >= '0' && c <= '9'; }
  bool numbers(double* out, int count) {
    if (!take('[')) return false;
    for (int i = 0; i < count; ++i) {
      if ((i > 0 && !take(',')) || !number(out[i])) return false;
    }
    return take(']');
  }
  bool rbt(RigTForm& out) {
    double t[3] = {}, q[4] = {};
    bool seen_t = false, seen_q = false;
    if (!take('{')) return false;
    do {
      std::string_view key;
      if (!string(key) || !take(':')) return false;
      if (key == "t" && !seen_t) {
        if (!numbers(t, 3)) return false;
        seen_t = true;
      } else if (key == "q" && !seen_q) {
        if (!numbers(q, 4)) return false;
        seen_q = true;
      } else {
        return false;
      }
    } while (take(','));
    if (!take('}') || !seen_t || !seen_q) return false;
    const auto quat = normalised_quat(q[0], q[1], q[2], q[3]);
    if (!quat) return false;
    out = RigTForm(Vec3(t[0], t[1], t[2]), *quat);
    return true;
  }
  bool keyframe(std::vector<Frame>& out, std::size_t per_frame) {
    // Counted across both halves, so a list over the limit stops as soon as it passes it.
    if (keyframes_read_->fetch_add(1, std::memory_order_relaxed) >= kMaxKeyframes) return false;
    std::string_view key;
    if (!take('{') || !string(key) || key != "rbts" || !take(':') || !take('[')) return false;
    Frame frame(per_frame);
    for (std::size_t i = 0; i < per_frame; ++i) {
      if ((i > 0 && !take(',')) || !rbt(frame[i])) return false;
    }
    if (!take(']') || !take('}')) return false;
    out.push_back(std::move(frame));
    return true;
  }
  // Keyframes up to the closing ']', or, with `stop`, up to the keyframe that begins there.
  bool keyframe_run(std::vector<Frame>& out, std::size_t per_frame, const char* stop) {
    for (;;) {
      if (!keyframe(out, per_frame)) return false;
      if (!take(',')) return !stop && take(']');  // with `stop`: the list ended before it, so it was no keyframe
      if (stop) {
        skip_space();
        if (p_ == stop) return true;
        if (p_ > stop) return false;
      }
    }
  }
  bool keyframes(Animation& anim, std::size_t per_frame) {
    if (!take('[')) return false;
    if (take(']')) return true;
    // A long list is read in two halves at once, split where a keyframe begins. In text the fast path accepts,
    // {"rbts" begins a keyframe and nothing else: its strings hold no quote (no escapes).
    const auto rest = static_cast<std::size_t>(end_ - p_);
    const char* stop = nullptr;
    if (rest > split_above_) {
      const std::string_view tail(p_ + rest / 2, rest - rest / 2);
      if (const auto at = tail.find("{\"rbts\""); at != std::string_view::npos) stop = tail.data() + at;
    }
    if (!stop) return keyframe_run(anim.keyframes, per_frame, nullptr);

    FastJson second(std::string_view(stop, static_cast<std::size_t>(end_ - stop)), split_above_);
    second.keyframes_read_ = keyframes_read_;
    std::vector<Frame> later;
    bool later_ok = false;
    std::exception_ptr later_error;
    std::thread worker([&] {
      try {
        later_ok = second.keyframe_run(later, per_frame, nullptr);
      } catch (...) {
        later_error = std::current_exception();
      }
    });
    bool ok = false;
    try {
      ok = keyframe_run(anim.keyframes, per_frame, stop);
    } catch (...) {
      worker.join();
      throw;
    }
    worker.join();
    if (later_error) std::rethrow_exception(later_error);
    if (!ok || !later_ok) return false;
    anim.keyframes.insert(anim.keyframes.end(), std::make_move_iterator(later.begin()),
                          std::make_move_iterator(later.end()));
    p_ = second.p_;
    return true;
  }

  const char* p_;
  const char* end_;
  std::size_t split_above_;  // lists in a text longer than this are read in two halves at once
  std::atomic<std::size_t> own_count_{0};
  std::atomic<std::size_t>* keyframes_read_ = &own_count_;  // the first half's counter, shared with the second
};

}  // namespace

std::optional<Animation> parse_json_animation_fast(std::string_view text, const std::vector<std::string>& nodes,
                                                   std::size_t split_above) {
  return FastJson(text, split_above).animation(nodes);
}

}  // namespace kf
