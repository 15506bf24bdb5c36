#pragma once
// The key table's types: every key the editor answers is one row (KeyBinding), in one of the help panel's groups;
// the help panel, the refusals while playing and docs/manual.md's key table (checked by a test) all come from the rows
// (Editor::key_table() in editor.cpp).
#include <string>
#include <vector>

namespace kf {

class Editor;

// The help panel's groups, in the order it shows them.
enum class KeyGroup { view, posing, keyframes, playback, timing, files };
inline constexpr KeyGroup kKeyGroups[] = {KeyGroup::view,     KeyGroup::posing, KeyGroup::keyframes,
                                          KeyGroup::playback, KeyGroup::timing, KeyGroup::files};
const char* key_group_name(KeyGroup group);  // "view", "posing", ...

// One row of the key table.
struct KeyBinding {
  const char* key;     // as a script's `key` line names it: "v", "space", "f12", "ctrl+z", "ctrl+shift+z"
  bool while_playing;  // allowed while playback runs; otherwise refused with one line
  void (Editor::*handler)();
  const char* help;  // the help panel's words; empty for a key that shares the row before it
  KeyGroup group;
  // What the refusal while playing names ("undo/redo: refused while playback is running"); null: "key NAME".
  const char* refused_as = nullptr;
};

// One line of the help panel: the keys (several where rows share their words: "ctrl+shift+z / ctrl+y") and what
// they do.
struct HelpEntry {
  KeyGroup group;
  std::string keys;
  std::string words;
};

// A press as the window or a script reports it: one printable character or a named key ("space", "esc", "f12"),
// with ctrl and shift.
struct KeyPress {
  std::string key;
  bool ctrl = false;
  bool shift = false;
};

// The names of the table's keys that are words rather than one character ("space", "esc", "f12"), without ctrl+
// or shift+: what a script's `key` line and the window accept besides a printable character.
const std::vector<std::string>& named_keys();
// A press by the table's names: ctrl+ before the key; shift counts with ctrl where the table has the shifted name
// ("ctrl+shift+z", also for ctrl and an upper-case "Z") and is part of the character otherwise: "ctrl+q", "q".
std::string key_name(const KeyPress& press);
// The table's row of that name; null for a key the table does not bind.
const KeyBinding* binding_named(const std::string& name);

}  // namespace kf
