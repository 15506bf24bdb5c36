#pragma once
// The headless script language of architecture.md: one command a line, replayed through the Editor.
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>

#include "editor/editor.h"

namespace kf {

// "SCRIPT:LINE: message"
class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ScriptRunner {
 public:
  // `after_line` runs after each executed line (a window presents a frame there); may be empty.
  ScriptRunner(Editor& editor, Renderer& renderer, std::function<void()> after_line = {});

  // Runs every line; stops early (without error) when the editor quits. Throws ScriptError.
  void run_file(const std::string& path);
  void run_text(const std::string& text, const std::string& script_name);

 private:
  void run_line(const std::string& line, const std::string& where);

  Editor& editor_;
  Renderer& renderer_;
  std::function<void()> after_line_;
};

// Largest width or height a `size` line or --size accepts (also capped by the device's limits).
inline constexpr int kMaxImageSide = 8192;

}  // namespace kf
