// The JSON animation reader (docs/formats.md), over simdjson's On-Demand API (Debian's libsimdjson-dev): one pass
// over the text, numbers parsed where they stand, nothing built in between. Every error is one line: the file,
// then "at FIELD: problem" for a well-formed document that is not an animation, or "LINE:COLUMN: not valid JSON:
// problem" where the text is not JSON.
#include <simdjson.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "engine/anim/animation_file.h"
#include "engine/anim/gltf_import.h"
#include "engine/io/file_io.h"

namespace kf {

namespace {

namespace od = simdjson::ondemand;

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

// Refuse deep nesting (the file format needs 6 levels): "JSON nested deeper than 16 levels" at the bracket. `text`
// is the whole text; the scan covers [from, to), which lies `depth` levels deep.
void check_depth(std::string_view text, const std::string& path, std::size_t from = 0,
                 std::size_t to = std::string_view::npos, int depth = 0) {
  bool in_string = false;
  to = std::min(to, text.size());
  for (std::size_t i = from; i < to; ++i) {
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

// What a simdjson error says about the text, in a few words.
std::string syntax_problem(simdjson::error_code e) {
  switch (e) {
    case simdjson::NUMBER_ERROR: return "a malformed number, or one too large for a double";
    case simdjson::UNCLOSED_STRING: return "a string that is never closed";
    case simdjson::UNESCAPED_CHARS: return "a control character inside a string";
    case simdjson::UTF8_ERROR: return "text that is not UTF-8";
    case simdjson::STRING_ERROR: return "a malformed string escape";
    case simdjson::T_ATOM_ERROR:
    case simdjson::F_ATOM_ERROR:
    case simdjson::N_ATOM_ERROR: return "a word that is not true, false or null";
    case simdjson::INCOMPLETE_ARRAY_OR_OBJECT: return "the text ends inside an array or object";
    case simdjson::EMPTY: return "no JSON value";
    case simdjson::TRAILING_CONTENT: return "more after the end of the document";
    default: return "a missing or extra comma, colon, bracket or brace, or a word that is not JSON";
  }
}

// A place under "keyframes", worded only when an error names it: "keyframes[3]", "keyframes[3].rbts[2].q".
struct Where {
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t key = 0;
  std::size_t rbt = kNone;
  const char* field = nullptr;  // "t" or "q" in an RBT
  std::string text() const {
    std::string s = "keyframes[" + std::to_string(key) + "]";
    if (rbt != kNone) s += ".rbts[" + std::to_string(rbt) + "]";
    if (field) s += std::string(".") + field;
    return s;
  }
};

od::parser& json_parser() {
  thread_local od::parser parser;
  return parser;
}

class JsonReader {
 public:
  JsonReader(std::string_view text, const std::string& path) : text_(text), path_(path) {}

  Animation read(const std::vector<std::string>& nodes) {
    // The text with simdjson's padding after it, in a buffer each thread keeps (as its parser), so reading file
    // after file costs no fresh pages.
    static_assert(kJsonPadding >= simdjson::SIMDJSON_PADDING);
    od::parser& parser = json_parser();
    std::vector<char>& buffer = json_text_buffer();
    const auto at = reinterpret_cast<std::uintptr_t>(text_.data());
    const auto begin = reinterpret_cast<std::uintptr_t>(buffer.data());
    const bool inside = at >= begin && at <= begin + buffer.size();
    if (!inside || begin + buffer.size() - at < text_.size() + kJsonPadding) {
      std::string outside;  // a text in the buffer without room after it moves out first: growing may move it
      if (inside) text_ = outside.assign(text_);
      if (buffer.size() < text_.size() + kJsonPadding) buffer.resize(text_.size() + kJsonPadding);
      std::copy(text_.begin(), text_.end(), buffer.begin());
      text_ = std::string_view(buffer.data(), text_.size());
    }
    padded_ = text_.data();
    const auto room = static_cast<std::size_t>(buffer.data() + buffer.size() - padded_);
    if (auto e = parser.iterate(padded_, text_.size(), room).get(doc_)) syntax(e, 0);
    od::json_type type;
    if (auto e = doc_.type().get(type)) syntax(e);
    if (type != od::json_type::object) fail("the top level", "expected an object, found " + kind(type));
    od::object top;
    if (auto e = doc_.get_object().get(top)) syntax(e);

    Animation anim;
    // Every field the reader knows is refused when given twice (docs/formats.md); unknown ones are skipped.
    bool format = false, version = false, names = false, keys = false, steps = false, interpolation = false,
         playback = false, has_range = false, scene = false;
    std::optional<std::pair<long long, long long>> range;
    each_field(top, [&](std::string_view key, od::value& v) {
      if (key == "format") {
        once(format, "format");
        std::string_view s;
        if (type_of(v) != od::json_type::string || v.get_string().get(s) || s != "keyframer-animation") {
          fail("format", "not a keyframer-animation file, found " + cut_for_message(token(v)));
        }
      } else if (key == "version") {
        once(version, "version");
        const auto n = integer(v);
        if (!n) fail("version", "expected an integer");
        if (*n != 1) fail("version", "version " + cut_for_message(token(v)) + " is not supported (only 1)");
      } else if (key == "nodes") {
        once(names, "nodes");
        node_names(v, nodes);
      } else if (key == "steps_per_segment") {
        once(steps, "steps_per_segment");
        const auto s = integer(v);
        if (!s) fail("steps_per_segment", "expected an integer");
        if (*s < kMinStepsPerSegment || *s > kMaxStepsPerSegment) {
          fail("steps_per_segment",
               cut_for_message(token(v)) + " is outside 1.." + std::to_string(kMaxStepsPerSegment));
        }
        anim.steps_per_segment = static_cast<int>(*s);
      } else if (key == "interpolation") {
        once(interpolation, "interpolation");
        const auto name = string_of(v);
        const auto mode = name ? interpolation_from_name(*name) : std::nullopt;
        if (!mode) fail("interpolation", "expected \"linear\" or \"catmull_rom\", found " + cut_for_message(token(v)));
        anim.interpolation = *mode;
      } else if (key == "playback_mode") {
        once(playback, "playback_mode");
        const auto name = string_of(v);
        const auto mode = name ? playback_mode_from_name(*name) : std::nullopt;
        if (!mode) {
          fail("playback_mode", "expected \"once\", \"loop\" or \"ping_pong\", found " + cut_for_message(token(v)));
        }
        anim.playback_mode = *mode;
      } else if (key == "keyframes") {
        once(keys, "keyframes");
        keyframes(v, nodes.size(), anim);
      } else if (key == "range") {
        once(has_range, "range");
        range = range_numbers(v);
      } else if (key == "scene") {
        once(scene, "scene");
        const auto name = string_of(v);
        if (!name || name->empty())
          fail("scene", "expected the path of a glTF file, found " + cut_for_message(token(v)));
        anim.scene = std::string(*name);
      } else {
        unknown(v, 1);
      }
    });
    // The whole text is one document: nothing may follow the top-level object.
    if (const char* rest = nullptr; !doc_.current_location().get(rest) && rest < padded_ + text_.size()) {
      syntax(simdjson::TRAILING_CONTENT, static_cast<std::size_t>(rest - padded_));
    }
    if (!format) fail("the top level", "missing field \"format\"");
    if (!version) fail("the top level", "missing field \"version\"");
    if (!names) fail("the top level", "missing field \"nodes\"");
    if (!keys) fail("the top level", "missing field \"keyframes\"");
    if (range) anim.range = checked_range(*range, anim.keyframes.size());
    return anim;
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw AnimationFileError(path_ + ": at " + where + ": " + what);
  }

  // Not JSON, at `offset` into the text (where simdjson stopped when none is given).
  [[noreturn]] void syntax(simdjson::error_code e, std::optional<std::size_t> offset = std::nullopt) {
    broken_ = true;
    check_depth(text_, path_);  // a text too deep is worded so, with the bracket's place, whatever else is wrong
    if (!offset) {
      const char* at = nullptr;
      offset = doc_.current_location().get(at) ? text_.size() : static_cast<std::size_t>(at - padded_);
    }
    auto [line, col] = line_and_column(text_, std::min(*offset, text_.size()));
    throw AnimationFileError(path_ + ":" + std::to_string(line) + ":" + std::to_string(col) +
                             ": not valid JSON: " + syntax_problem(e));
  }

  // The value's own text (for messages), or where it starts when it is not a value at all.
  std::string_view token(od::value& v) {
    std::string_view t = v.raw_json_token();
    while (!t.empty() && (t.back() == ' ' || t.back() == '\n' || t.back() == '\r' || t.back() == '\t')) {
      t.remove_suffix(1);
    }
    return t;
  }

  std::size_t offset_of(od::value& v) {
    const std::string_view t = v.raw_json_token();
    if (t.data() == nullptr) return text_.size();
    return static_cast<std::size_t>(t.data() - padded_);
  }

  // The value's type; text that is no JSON value at all is a syntax error at its place.
  od::json_type type_of(od::value& v) {
    od::json_type type;
    if (auto e = v.type().get(type)) syntax(e, offset_of(v));
    if (type == od::json_type::null || type == od::json_type::boolean) {
      // simdjson types a value by its first letter: "nan" and "nothing" are no null, "tru" no boolean.
      const std::string_view t = token(v);
      if (t != "null" && t != "true" && t != "false") {
        syntax(type == od::json_type::null ? simdjson::N_ATOM_ERROR
               : t[0] == 't'               ? simdjson::T_ATOM_ERROR
                                           : simdjson::F_ATOM_ERROR,
               offset_of(v));
      }
    } else if (type == od::json_type::number) {
      // A number JSON does not allow ("01", "1.", "-") or one no double holds ("1e999") is no number.
      od::number_type nt;
      if (auto e = v.get_number_type().get(nt)) syntax(e, offset_of(v));
    }
    return type;
  }

  static std::string kind(od::json_type type) {
    switch (type) {
      case od::json_type::null: return "null";
      case od::json_type::boolean: return "a boolean";
      case od::json_type::number: return "a number";
      case od::json_type::string: return "a string";
      case od::json_type::array: return "an array";
      case od::json_type::object: return "an object";
    }
    return "a value";
  }

  // A field the format does not have (a later version's, or a person's note) is skipped, as deep as the
  // format allows: simdjson skips without recursion, the nesting rule is the format's. `depth`: the levels above it.
  void unknown(od::value& v, int depth) {
    const std::size_t start = offset_of(v);
    const od::json_type type = type_of(v);
    std::string_view raw;
    if (type == od::json_type::array) {
      od::array a;
      if (auto e = v.get_array().get(a)) syntax(e, start);
      if (auto e = a.raw_json().get(raw)) syntax(e);
    } else if (type == od::json_type::object) {
      od::object o;
      if (auto e = v.get_object().get(o)) syntax(e, start);
      if (auto e = o.raw_json().get(raw)) syntax(e);
    } else {
      return;
    }
    check_depth(text_, path_, start, start + raw.size(), depth);
  }

  // Each field of `obj` as f(key, value); a text that is not JSON there is one line.
  template <typename F>
  void each_field(od::object& obj, F&& f) {
    for (auto item : obj) {
      od::field field;
      if (auto e = std::move(item).get(field)) syntax(e);
      std::string_view key;
      if (auto e = field.unescaped_key().get(key)) syntax(e);
      od::value value = field.value();
      f(key, value);
    }
  }

  // Each element of `list` as f(value, its index), to the list's end; returns how many there are.
  template <typename F>
  std::size_t each_element(od::array& list, F&& f) {
    std::size_t i = 0;
    for (auto item : list) {
      od::value value;
      if (auto e = item.get(value)) syntax(e);
      f(value, i++);
    }
    return i;
  }

  void once(bool& seen, const char* name) const {
    if (seen) fail(name, "the field appears twice");
    seen = true;
  }

  // An integer's value (LLONG_MAX for one beyond it), or nothing for anything else.
  std::optional<long long> integer(od::value& v) {
    if (type_of(v) != od::json_type::number) return std::nullopt;
    od::number_type nt;
    if (auto e = v.get_number_type().get(nt)) syntax(e, offset_of(v));
    if (nt == od::number_type::floating_point_number) return std::nullopt;
    if (nt == od::number_type::unsigned_integer) return LLONG_MAX;
    std::int64_t n = 0;
    if (auto e = v.get_int64().get(n)) syntax(e, offset_of(v));
    return static_cast<long long>(n);
  }

  std::optional<std::string_view> string_of(od::value& v) {
    if (type_of(v) != od::json_type::string) return std::nullopt;
    std::string_view s;
    if (auto e = v.get_string().get(s)) syntax(e, offset_of(v));
    return s;
  }

  void node_names(od::value& v, const std::vector<std::string>& nodes) {
    const od::json_type type = type_of(v);
    if (type != od::json_type::array) fail("nodes", "expected an array of node names, found " + kind(type));
    od::array list;
    if (auto e = v.get_array().get(list)) syntax(e, offset_of(v));
    // The first wrong name, reported after the count: a wrong count is the clearer message where the names
    // simply run short or long.
    std::optional<std::size_t> wrong;
    std::string wrong_text;
    const std::size_t found = each_element(list, [&](od::value& name, std::size_t i) {
      if (i >= nodes.size() || wrong) return;
      const auto s = string_of(name);
      if (!s || *s != nodes[i]) {
        wrong = i;
        wrong_text = cut_for_message(token(name));
      }
    });
    if (found != nodes.size()) {
      fail("nodes", "expected " + std::to_string(nodes.size()) + " nodes, found " + std::to_string(found));
    }
    if (wrong) fail("nodes[" + std::to_string(*wrong) + "]", "expected \"" + nodes[*wrong] + "\", found " + wrong_text);
  }

  // Exactly `count` finite numbers.
  // `where()` words the place, only when an error needs it.
  template <typename WhereText>
  void numbers(od::value& v, double* out, std::size_t count, const WhereText& where) {
    const od::json_type type = type_of(v);
    if (type != od::json_type::array) {
      fail(where(), "expected an array of " + std::to_string(count) + " numbers, found " + kind(type));
    }
    od::array list;
    if (auto e = v.get_array().get(list)) syntax(e, offset_of(v));
    std::size_t wrong_at = 0;
    std::optional<od::json_type> wrong;
    const std::size_t found = each_element(list, [&](od::value& n, std::size_t i) {
      if (i < count && !wrong) {
        // The common case first: a number where a number belongs.
        if (n.get_double().get(out[i])) {
          const od::json_type t = type_of(n);
          if (t != od::json_type::number) {
            wrong = t;
            wrong_at = i;
          } else {
            syntax(simdjson::NUMBER_ERROR, offset_of(n));
          }
        }
      }
    });
    if (found != count) {
      fail(where(), "expected " + std::to_string(count) + " numbers, found " + std::to_string(found));
    }
    if (wrong) fail(where() + "[" + std::to_string(wrong_at) + "]", "expected a number, found " + kind(*wrong));
  }

  RigTForm rbt(od::value& v, Where where) {
    const od::json_type type = type_of(v);
    if (type == od::json_type::null) {  // no key of this node in this keyframe
      bool is_null = false;
      if (auto e = v.is_null().get(is_null)) syntax(e, offset_of(v));
      if (!is_null) syntax(simdjson::N_ATOM_ERROR, offset_of(v));
      return kNoKey;
    }
    if (type != od::json_type::object)
      fail(where.text(), "expected an object with \"t\" and \"q\" (or null: no key), found " + kind(type));
    od::object obj;
    if (auto e = v.get_object().get(obj)) syntax(e, offset_of(v));
    double t[3] = {}, q[4] = {};
    bool has_t = false, has_q = false;
    each_field(obj, [&](std::string_view key, od::value& value) {
      if (key == "t") {
        if (has_t) fail(where.text() + ".t", "the field appears twice");
        where.field = "t";
        numbers(value, t, 3, [&] { return where.text(); });
        where.field = nullptr;
        has_t = true;
      } else if (key == "q") {
        if (has_q) fail(where.text() + ".q", "the field appears twice");
        where.field = "q";
        numbers(value, q, 4, [&] { return where.text(); });
        where.field = nullptr;
        has_q = true;
      } else {
        unknown(value, 5);
      }
    });
    if (!has_t) fail(where.text(), "missing field \"t\"");
    if (!has_q) fail(where.text(), "missing field \"q\"");
    // simdjson gives only finite doubles: a number beyond them is a NUMBER_ERROR above.
    const auto quat = normalised_quat(q[0], q[1], q[2], q[3]);
    if (!quat) fail(where.text() + ".q", "a zero-length quaternion");
    return {Vec3(t[0], t[1], t[2]), *quat};
  }

  void keyframes(od::value& v, std::size_t node_count, Animation& anim) {
    const od::json_type type = type_of(v);
    if (type != od::json_type::array) fail("keyframes", "expected an array, found " + kind(type));
    od::array list;
    if (auto e = v.get_array().get(list)) syntax(e, offset_of(v));
    each_element(list, [&](od::value& key, std::size_t k) {
      if (k == kMaxKeyframes) fail("keyframes", "more than " + std::to_string(kMaxKeyframes) + " keyframes");
      const Where here{k};
      const auto where = [&] { return here.text(); };
      const od::json_type kt = type_of(key);
      if (kt != od::json_type::object) fail(where(), "expected an object with \"rbts\", found " + kind(kt));
      od::object obj;
      if (auto e = key.get_object().get(obj)) syntax(e, offset_of(key));
      Frame frame;
      bool has_rbts = false, has_steps = false, has_ease = false;
      KeyTiming own;
      each_field(obj, [&](std::string_view name, od::value& value) {
        if (name == "rbts") {
          if (has_rbts) fail(where() + ".rbts", "the field appears twice");
          has_rbts = true;
          frame = rbts(value, node_count, k);
        } else if (name == "steps") {
          if (has_steps) fail(where() + ".steps", "the field appears twice");
          has_steps = true;
          const auto s = integer(value);
          if (!s) fail(where() + ".steps", "expected an integer, found " + kind(type_of(value)));
          if (*s < kMinStepsPerSegment || *s > kMaxStepsPerSegment) {
            fail(where() + ".steps",
                 cut_for_message(token(value)) + " is outside 1.." + std::to_string(kMaxStepsPerSegment));
          }
          own.steps = static_cast<int>(*s);
        } else if (name == "ease") {
          if (has_ease) fail(where() + ".ease", "the field appears twice");
          has_ease = true;
          if (type_of(value) == od::json_type::array) {
            own.ease = Ease::bezier;
            own.curve = bezier_curve(value, where() + ".ease");
          } else {
            const auto s = string_of(value);
            const auto ease = s ? ease_from_name(*s) : std::nullopt;
            if (!ease) {
              fail(where() + ".ease",
                   "expected \"linear\", \"in\", \"out\", \"in_out\", \"hold\" or [x1, y1, x2, y2], found " +
                       cut_for_message(token(value)));
            }
            own.ease = *ease;
          }
        } else {
          unknown(value, 3);
        }
      });
      if (!has_rbts) fail(where(), "missing field \"rbts\"");
      if (!frame.empty() && key_count(frame) == 0)
        fail(where() + ".rbts", "every entry is null: a keyframe holds a key");
      anim.keyframes.push_back(std::move(frame));
      if (own != KeyTiming{} && anim.timing.empty()) anim.timing.resize(k);
      if (!anim.timing.empty()) anim.timing.push_back(own);
    });
  }

  // A Bezier ease [x1, y1, x2, y2]: four numbers, x in [0, 1], y in [-1, 2].
  BezierEase bezier_curve(od::value& v, const std::string& where) {
    double c[4] = {};
    numbers(v, c, 4, [&] { return where; });
    static constexpr const char* kNames[] = {"x1", "y1", "x2", "y2"};
    for (std::size_t i = 0; i < 4; ++i) {
      const bool x = i % 2 == 0;
      const double lo = x ? kBezierXMin : kBezierYMin, hi = x ? kBezierXMax : kBezierYMax;
      if (c[i] < lo || c[i] > hi) {
        fail(where, std::string(kNames[i]) + " = " + format_double(c[i]) + " is outside [" + format_double(lo) + ", " +
                        format_double(hi) + "]");
      }
    }
    return {c[0], c[1], c[2], c[3]};
  }

  Frame rbts(od::value& v, std::size_t node_count, std::size_t key) {
    const auto where = [&] { return Where{key}.text() + ".rbts"; };
    const od::json_type type = type_of(v);
    if (type != od::json_type::array) fail(where(), "expected an array, found " + kind(type));
    od::array list;
    if (auto e = v.get_array().get(list)) syntax(e, offset_of(v));
    Frame frame;
    frame.reserve(node_count);
    // A wrong count is reported before what is wrong inside an RBT: the first such error waits for the count.
    std::optional<AnimationFileError> first_error;
    const std::size_t found = each_element(list, [&](od::value& r, std::size_t i) {
      if (i < node_count && !first_error) {
        try {
          frame.push_back(rbt(r, Where{key, i}));
        } catch (const AnimationFileError& e) {
          if (broken_) throw;  // not JSON: nothing after it can be read
          first_error = e;
        }
      }
    });
    if (found != node_count) {
      fail(where(), "expected " + std::to_string(node_count) + " RBTs, found " + std::to_string(found));
    }
    if (first_error) throw *first_error;
    return frame;
  }

  // "range": [first, last], two integers; checked against the list once it is read.
  std::pair<long long, long long> range_numbers(od::value& v) {
    const std::size_t start = offset_of(v);
    const od::json_type type = type_of(v);
    long long out[2] = {0, 0};
    bool ok = type == od::json_type::array;
    if (ok) {
      od::array list;
      if (auto e = v.get_array().get(list)) syntax(e, start);
      // Read to its end even when wrong, to quote all of it.
      const std::size_t found = each_element(list, [&](od::value& n, std::size_t i) {
        const auto x = integer(n);
        if (!x || i >= 2) ok = false;
        else out[i] = *x;
      });
      ok = ok && found == 2;
    }
    if (!ok) {
      std::string found;
      if (type == od::json_type::array) {
        // The array's own text: from its '[' to where simdjson stands now, after its ']'.
        const char* end = nullptr;
        const std::size_t stop =
            doc_.current_location().get(end) ? text_.size() : static_cast<std::size_t>(end - padded_);
        std::string_view t = text_.substr(start, stop - start);
        while (!t.empty() && t.back() != ']') t.remove_suffix(1);
        found = cut_for_message(t);
      } else {
        found = type == od::json_type::object ? std::string("an object") : cut_for_message(token(v));
      }
      fail("range", "expected [first, last], two keyframe numbers, found " + found);
    }
    return {out[0], out[1]};
  }

  KeyRange checked_range(std::pair<long long, long long> r, std::size_t list_size) const {
    const long long n = static_cast<long long>(list_size) - 2;
    const auto [first, last] = r;
    if (first < 0 || last > n - 1 || first >= last) {
      // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on the one long concatenation.
      std::string what = "[";
      what += std::to_string(first);
      what += ", ";
      what += std::to_string(last);
      what += "] is not a range of shown keyframes, first before last (";
      what += n < 2 ? std::string("there are none") : "0 .. " + std::to_string(n - 1);
      what += ")";
      fail("range", what);
    }
    return {static_cast<int>(first), static_cast<int>(last)};
  }

  std::string_view text_;
  const std::string& path_;
  const char* padded_ = nullptr;  // the text's copy that simdjson reads
  od::document doc_;
  bool broken_ = false;  // a syntax error was thrown: the iteration cannot go on
};

}  // namespace

std::vector<char>& json_text_buffer() {
  thread_local std::vector<char> buffer;
  return buffer;
}

void release_json_memory(std::size_t keep) {
  std::vector<char>& buffer = json_text_buffer();
  if (buffer.capacity() <= keep) return;
  std::vector<char>().swap(buffer);
  json_parser() = od::parser();
}

Animation parse_json_animation(std::string_view text, const std::string& path, const std::vector<std::string>& nodes) {
  return JsonReader(text, path).read(nodes);
}

std::string scene_named_in(std::string_view text, const std::string& animation_path) {
  const std::string_view body = without_byte_order_mark(text);
  const auto first = body.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos || body[first] != '{' || looks_like_gltf(body)) return "";
  simdjson::padded_string padded(body);
  od::parser parser;
  od::document doc;
  if (parser.iterate(padded).get(doc)) return "";
  od::object top;
  if (doc.get_object().get(top)) return "";
  std::string found;
  for (auto field : top) {
    std::string_view key;
    if (field.unescaped_key().get(key)) return "";
    if (key != "scene") continue;
    std::string_view value;
    if (field.value().get_string().get(value)) return "";
    found = std::string(value);
    break;
  }
  if (found.empty()) return "";
  const std::filesystem::path p(found);
  if (p.is_absolute()) return found;
  return (std::filesystem::path(animation_path).parent_path() / p).lexically_normal().string();
}

}  // namespace kf
