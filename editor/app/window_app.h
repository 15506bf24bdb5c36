#pragma once
// The editor in a GLFW window: callbacks become Editor events; frames (the scene, the HUD over it) are rendered
// offscreen and a presenter (presenter.h) shows them: the swapchain, or X11 shared memory for a CPU device.
#include <string>

#include "editor/app/presenter.h"
#include "engine/render/context.h"

namespace kf {

struct WindowOptions {
  std::string animation_path = "animation.json";
  std::string scene_path;  // a scene of your own; "" for the robots
  DeviceChoice device;
  std::string script;  // when set: replay it in the window, a frame presented after each line, then quit
  int width = 512;
  int height = 512;
  bool validate = false;
  bool load = false;
  bool recover = false;                          // --recover: start from NAME.autosave.EXT
  int autosave_seconds = 30;                     // --autosave: wall-time seconds between autosaves (0: none)
  bool hud = true;                               // --no-hud: the window shows exactly what a capture shows
  bool capture_hud = false;                      // --hud: captures and screenshots include the HUD
  PresentMode present = PresentMode::automatic;  // --present
};

// Returns the process exit status.
int run_window(const WindowOptions& options);

// True when a window can be opened here (GLFW initialises and finds a display).
bool window_available();

}  // namespace kf
