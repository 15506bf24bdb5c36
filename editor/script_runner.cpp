#include "editor/script_runner.h"

#include <charconv>
#include <fstream>
#include <sstream>
#include <vector>

#include "engine/image/image.h"

namespace kf {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

struct LineError {
  std::string message;
};

int parse_int(const std::string& word, const char* what, long long lo, long long hi) {
  long long v = 0;
  auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (ec != std::errc() || end != word.data() + word.size()) {
    throw LineError{std::string(what) + " must be an integer, not '" + word + "'"};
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
  throw LineError{"unknown mouse button '" + word + "' (left, right, middle or shift+left)"};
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
  if (word == "space" || word == "esc") {
    k.key = word;
    return k;
  }
  if (word.size() == 1 && word[0] > ' ' && word[0] < 127) {
    k.key = word;
    return k;
  }
  throw LineError{"unknown key '" + word + "' (a printable character, space or esc, optionally after ctrl+ or shift+)"};
}

void need(const std::vector<std::string>& w, std::size_t lo, std::size_t hi, const char* usage) {
  if (w.size() < lo || w.size() > hi) throw LineError{std::string("usage: ") + usage};
}

}  // namespace

ScriptRunner::ScriptRunner(Editor& editor, Renderer& renderer, std::function<void()> after_line)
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
  for (int number = 1; std::getline(in, line); ++number) {
    if (editor_.quit_requested()) return;
    const std::string where = script_name + ":" + std::to_string(number);
    try {
      run_line(line, where);
    } catch (const LineError& e) {
      throw ScriptError(where + ": " + e.message);
    }
  }
}

void ScriptRunner::run_line(const std::string& raw, const std::string& where) {
  std::string line = raw;
  if (auto hash = line.find('#'); hash != std::string::npos) {
    // '#' starts a comment, except as the key in "key #".
    const auto words = split(line.substr(0, hash));
    if (!(words.size() == 1 && words[0] == "key")) line = line.substr(0, hash);
  }
  const auto w = split(line);
  if (w.empty()) return;
  const std::string& cmd = w[0];
  const int max_x = kMaxImageSide * 4;
  if (cmd == "key") {
    need(w, 2, 2, "key K");
    editor_.key(parse_key(w[1]));
  } else if (cmd == "click") {
    need(w, 4, 4, "click BUTTON X Y");
    bool shift = false;
    const MouseButton b = parse_button(w[1], shift);
    const int x = parse_int(w[2], "X", -max_x, max_x), y = parse_int(w[3], "Y", -max_x, max_x);
    editor_.mouse_move(x, y);
    editor_.mouse_down(b, x, y, shift);
    editor_.mouse_up(b, x, y);
  } else if (cmd == "drag") {
    need(w, 6, 7, "drag BUTTON X0 Y0 X1 Y1 [STEPS]");
    bool shift = false;
    const MouseButton b = parse_button(w[1], shift);
    const int x0 = parse_int(w[2], "X0", -max_x, max_x), y0 = parse_int(w[3], "Y0", -max_x, max_x);
    const int x1 = parse_int(w[4], "X1", -max_x, max_x), y1 = parse_int(w[5], "Y1", -max_x, max_x);
    const int steps = w.size() == 7 ? parse_int(w[6], "STEPS", 1, 100000) : 8;
    editor_.mouse_move(x0, y0);
    editor_.mouse_down(b, x0, y0, shift);
    for (int i = 1; i <= steps; ++i) {
      // Equal moves, in whole pixels as a real mouse reports them.
      const int x = x0 + static_cast<int>(static_cast<long long>(x1 - x0) * i / steps);
      const int y = y0 + static_cast<int>(static_cast<long long>(y1 - y0) * i / steps);
      editor_.mouse_move(x, y);
    }
    editor_.mouse_up(b, x1, y1);
  } else if (cmd == "tick") {
    need(w, 1, 2, "tick [N]");
    editor_.tick(w.size() == 2 ? parse_int(w[1], "N", 0, 100'000'000) : 1);
  } else if (cmd == "capture") {
    need(w, 2, 2, "capture FILE.png");
    try {
      write_png(w[1], renderer_.render(editor_.frame_desc()));
    } catch (const std::runtime_error& e) {
      throw LineError{e.what()};
    }
  } else if (cmd == "pose") {
    need(w, 2, 2, "pose FILE.json");
    Animation anim;
    anim.keyframes.push_back(editor_.scene_frame());
    try {
      write_animation_file(w[1], anim, editor_.scene().node_names());
    } catch (const AnimationFileError& e) {
      throw LineError{e.what()};
    }
  } else if (cmd == "size") {
    need(w, 3, 3, "size W H");
    const auto& limits = renderer_.limits();
    const int max_w = std::min<int>(kMaxImageSide, static_cast<int>(limits.maxFramebufferWidth));
    const int max_h = std::min<int>(kMaxImageSide, static_cast<int>(limits.maxFramebufferHeight));
    const int width = parse_int(w[1], "W", 1, max_w), height = parse_int(w[2], "H", 1, max_h);
    editor_.resize(width, height);
  } else {
    throw LineError{"unknown command '" + cmd + "' (key, click, drag, tick, capture, pose, size)"};
  }
  if (after_line_) after_line_();
  (void)where;
}

}  // namespace kf
