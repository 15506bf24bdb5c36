#pragma once
// The script language of docs/scripting.md: one command a line, replayed through the Editor.
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>

#include "editor/editor.h"
#include "engine/cli/command_line.h"  // kMaxImageSide: the largest side a `size` line accepts

namespace kf {

// "SCRIPT:LINE: message"
class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One parsed script line. Parsing needs no editor and no device, so it can be fuzzed on its own.
struct ScriptCommand {
  enum class Kind { none, key, click, drag, wheel, tick, capture, pose, size, renderdoc_capture } kind = Kind::none;
  KeyPress key;
  MouseButton button = MouseButton::left;
  bool shift = false;
  int numbers[5] = {0, 0, 0, 0, 0};  // click: X Y; drag: X0 Y0 X1 Y1 STEPS; wheel: X Y NOTCHES; tick: N; size: W H
  std::string file;
};

// Parses one line (comments and blank lines give Kind::none). Throws ScriptError("message") without the
// SCRIPT:LINE prefix; `max_side` bounds `size`.
ScriptCommand parse_script_line(const std::string& line, int max_width = kMaxImageSide, int max_height = kMaxImageSide);

class ScriptRunner {
 public:
  // `after_line` runs after each executed line (a window presents a frame there); may be empty.
  ScriptRunner(Editor& editor, FrameRenderer& renderer, std::function<void()> after_line = {});

  // Runs every line; stops early (without error) when the editor quits. Throws ScriptError.
  void run_file(const std::string& path);
  void run_text(const std::string& text, const std::string& script_name);
  // What `renderdoc-capture` does (the window sets it); without one the line says it needs the window.

 private:
  void execute(const ScriptCommand& command);

  Editor& editor_;
  FrameRenderer& renderer_;
  std::function<void()> after_line_;
};

}  // namespace kf
