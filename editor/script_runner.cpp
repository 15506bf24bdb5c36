#include "editor/script_runner.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <vector>

#include "engine/image/image.h"
#include "engine/io/file_io.h"

namespace kf {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// A line's problem, without the SCRIPT:LINE prefix that run_text adds.
using LineError = ScriptError;

int parse_int(const std::string& word, const char* what, long long lo, long long hi) {
  long long v = 0;
  auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (ec != std::errc() || end != word.data() + word.size()) {
    throw LineError{std::string(what) + " must be an integer, not " + quote_input(word)};
  }
  if (v < lo || v > hi) {
    throw LineError{std::string(what) + " " + word + " is outside " + std::to_string(lo) + ".." + std::to_string(hi)};
  }
  return static_cast<int>(v);
}

MouseButton parse_button(std::string word, bool& shift) {
  shift = false;
  if (word.rfind("shift+", 0) == 0) {
    shift = true;
    word = word.substr(6);
    if (word != "left") throw LineError{"only the left button takes shift+"};
  }
  if (word == "left") return MouseButton::left;
  if (word == "right") return MouseButton::right;
  if (word == "middle") return MouseButton::middle;
  throw LineError{"unknown mouse button " + quote_input(word) + " (left, right, middle or shift+left)"};
}

KeyPress parse_key(std::string word) {
  KeyPress k;
  for (;;) {
    if (word.rfind("ctrl+", 0) == 0 && word.size() > 5) {
      k.ctrl = true;
      word = word.substr(5);
    } else if (word.rfind("shift+", 0) == 0 && word.size() > 6) {
      k.shift = true;
      word = word.substr(6);
    } else {
      break;
    }
  }
  const std::vector<std::string>& named = named_keys();  // the key table's: space, esc, f12, ...
  if (std::find(named.begin(), named.end(), word) != named.end() ||
      (word.size() == 1 && word[0] > ' ' && word[0] < 127)) {
    k.key = word;
    return k;
  }
  std::string names;
  for (std::size_t i = 0; i < named.size(); ++i)
    names += (i == 0 ? "" : i + 1 == named.size() ? " or " : ", ") + named[i];
  throw LineError{"unknown key " + quote_input(word) + " (a printable character, " + names +
                  ", optionally after ctrl+ or shift+)"};
}

void need(const std::vector<std::string>& w, std::size_t lo, std::size_t hi, const char* usage) {
  if (w.size() < lo || w.size() > hi) throw LineError{std::string("usage: ") + usage};
}

}  // namespace

ScriptRunner::ScriptRunner(Editor& editor, FrameRenderer& renderer, std::function<void()> after_line)
    : editor_(editor), renderer_(renderer), after_line_(std::move(after_line)) {}

void ScriptRunner::run_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScriptError(path + ":0: cannot open the script");
  std::stringstream buf;
  buf << in.rdbuf();
  run_text(buf.str(), path);
}

void ScriptRunner::run_text(const std::string& text, const std::string& script_name) {
  std::istringstream in(text);
  std::string line;
  const ImageSize limits = renderer_.max_size();
  const int max_w = std::min(kMaxImageSide, limits.width);
  const int max_h = std::min(kMaxImageSide, limits.height);
  for (int number = 1; std::getline(in, line); ++number) {
    if (editor_.quit_requested()) return;
    try {
      const ScriptCommand command = parse_script_line(line, max_w, max_h);
      if (command.kind == ScriptCommand::Kind::none) continue;
      execute(command);
    } catch (const LineError& e) {
      throw ScriptError(script_name + ":" + std::to_string(number) + ": " + e.what());
    }
    if (after_line_) after_line_();
  }
}

ScriptCommand parse_script_line(const std::string& raw, int max_width, int max_height) {
  using Kind = ScriptCommand::Kind;
  std::string line = raw;
  if (auto hash = line.find('#'); hash != std::string::npos) {
    // '#' starts a comment, except as the key in "key #".
    const auto words = split(line.substr(0, hash));
    if (!(words.size() == 1 && words[0] == "key")) line = line.substr(0, hash);
  }
  const auto w = split(line);
  ScriptCommand c;
  if (w.empty()) return c;
  const std::string& cmd = w[0];
  const int max_xy = kMaxImageSide * 4;
  if (cmd == "key") {
    need(w, 2, 2, "key K");
    c.kind = Kind::key;
    c.key = parse_key(w[1]);
  } else if (cmd == "click") {
    need(w, 4, 4, "click BUTTON X Y");
    c.kind = Kind::click;
    c.button = parse_button(w[1], c.shift);
    c.numbers[0] = parse_int(w[2], "X", -max_xy, max_xy);
    c.numbers[1] = parse_int(w[3], "Y", -max_xy, max_xy);
  } else if (cmd == "drag") {
    need(w, 6, 7, "drag BUTTON X0 Y0 X1 Y1 [STEPS]");
    c.kind = Kind::drag;
    c.button = parse_button(w[1], c.shift);
    const char* names[4] = {"X0", "Y0", "X1", "Y1"};
    for (int i = 0; i < 4; ++i) c.numbers[i] = parse_int(w[static_cast<std::size_t>(i) + 2], names[i], -max_xy, max_xy);
    c.numbers[4] = w.size() == 7 ? parse_int(w[6], "STEPS", 1, 100000) : 8;
  } else if (cmd == "wheel") {
    need(w, 4, 4, "wheel X Y NOTCHES");
    c.kind = Kind::wheel;
    c.numbers[0] = parse_int(w[1], "X", -max_xy, max_xy);
    c.numbers[1] = parse_int(w[2], "Y", -max_xy, max_xy);
    c.numbers[2] = parse_int(w[3], "NOTCHES", -1000, 1000);
  } else if (cmd == "tick") {
    need(w, 1, 2, "tick [N]");
    c.kind = Kind::tick;
    c.numbers[0] = w.size() == 2 ? parse_int(w[1], "N", 0, 100'000'000) : 1;
  } else if (cmd == "capture" || cmd == "pose") {
    need(w, 2, 2, cmd == "capture" ? "capture FILE.png" : "pose FILE.json");
    c.kind = cmd == "capture" ? Kind::capture : Kind::pose;
    c.file = w[1];
  } else if (cmd == "size") {
    need(w, 3, 3, "size W H");
    c.kind = Kind::size;
    c.numbers[0] = parse_int(w[1], "W", 1, max_width);
    c.numbers[1] = parse_int(w[2], "H", 1, max_height);
  } else if (cmd == "renderdoc-capture") {
    need(w, 1, 1, "renderdoc-capture");
    c.kind = Kind::renderdoc_capture;
  } else {
    throw LineError{"unknown command " + quote_input(cmd) +
                    " (key, click, drag, wheel, tick, capture, pose, size, renderdoc-capture)"};
  }
  return c;
}

void ScriptRunner::execute(const ScriptCommand& c) {
  using Kind = ScriptCommand::Kind;
  const int* n = c.numbers;
  switch (c.kind) {
    case Kind::none: return;
    case Kind::key: return editor_.key(c.key);
    case Kind::click:
      editor_.mouse_move(n[0], n[1]);
      editor_.mouse_down(c.button, n[0], n[1], c.shift);
      return editor_.mouse_up(c.button, n[0], n[1]);
    case Kind::drag:
      editor_.mouse_move(n[0], n[1]);
      editor_.mouse_down(c.button, n[0], n[1], c.shift);
      for (int i = 1; i <= n[4]; ++i) {
        // Equal moves, in whole pixels as a real mouse reports them.
        editor_.mouse_move(n[0] + static_cast<int>(static_cast<long long>(n[2] - n[0]) * i / n[4]),
                           n[1] + static_cast<int>(static_cast<long long>(n[3] - n[1]) * i / n[4]));
      }
      return editor_.mouse_up(c.button, n[2], n[3]);
    case Kind::wheel: editor_.mouse_move(n[0], n[1]); return editor_.wheel(n[0], n[1], n[2]);
    case Kind::tick: return editor_.tick(n[0]);
    case Kind::capture: try { write_png(c.file, renderer_.render(editor_.frame_desc()));
      } catch (const DeviceError&) {
        throw;  // not the line's fault: the caller handles a lost device
      } catch (const std::runtime_error& e) {
        throw LineError{e.what()};
      }
      return;
    case Kind::pose: {
      Animation anim;
      anim.keyframes.push_back(editor_.scene_frame());
      try {
        write_animation_file(c.file, anim, editor_.scene().node_names());
      } catch (const AnimationFileError& e) {
        throw LineError{e.what()};
      }
      return;
    }
    case Kind::size: return editor_.resize(n[0], n[1]);
    case Kind::renderdoc_capture: return editor_.print(editor_.request_frame_capture("renderdoc-capture"));
  }
}

}  // namespace kf
