#pragma once
// The key table's types: every key the editor answers is one row (KeyBinding), in one of the help panel's groups;
// the help panel, the refusals while playing and docs/manual.md's key table (checked by a test) all come from the rows
// (Editor::key_table() in editor.cpp).
#include <string>

namespace kf {

class Editor;

// The help panel's groups, in the order it shows them.
enum class KeyGroup { view, posing, keyframes, playback, timing, files };
inline constexpr KeyGroup kKeyGroups[] = {KeyGroup::view,     KeyGroup::posing, KeyGroup::keyframes,
                                          KeyGroup::playback, KeyGroup::timing, KeyGroup::files};
const char* key_group_name(KeyGroup group);  // "view", "posing", ...

// One row of the key table.
struct KeyBinding {
  const char* key;     // as a script's `key` line names it: "v", "space", "ctrl+z", "ctrl+shift+z"
  bool while_playing;  // allowed while playback runs; otherwise refused with one line
  void (Editor::*handler)();
  const char* help;  // the help panel's words; empty for a key that shares the row before it
  KeyGroup group;
};

// One line of the help panel: the keys (several where rows share their words: "ctrl+shift+z / ctrl+y") and what
// they do.
struct HelpEntry {
  KeyGroup group;
  std::string keys;
  std::string words;
};

}  // namespace kf
