// keyframer: the editor in a window, or headless replaying a script (docs/manual.md, "Starting"; docs/scripting.md).
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "editor/app/hud_overlay.h"
#include "editor/app/session_end.h"
#include "editor/app/window_app.h"
#include "editor/editor.h"
#include "editor/script_runner.h"
#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "engine/render/context.h"
#include "engine/render/offscreen.h"
#include "engine/render/vk_check.h"

namespace {

using kf::kExitNoVulkan;
using kf::kExitOk;
using kf::kExitScript;
using kf::usage_error;

constexpr kf::Program kProgram{
    "keyframer",
    "usage: keyframer [ANIMATION_FILE] [--scene FILE.gltf|glb] [--load] [--script SCRIPT] [--size WxH] [--device "
    "auto|lavapipe|N] [--validate] "
    "[--no-hud] [--hud] [--autosave SECONDS] [--recover] [--present auto|swapchain|x11-shm]\n"
    "       keyframer --headless --script SCRIPT [ANIMATION_FILE] [--scene FILE] [--size WxH] [--device ...] "
    "[--validate] "
    "[--recover]"};

struct Args {
  bool headless = false;
  bool load = false;
  bool validate = false;
  bool hud = true;
  bool capture_hud = false;
  bool recover = false;
  bool has_window = false;
  int autosave_seconds = 30;
  kf::PresentMode present = kf::PresentMode::automatic;
  std::string script;
  std::string scene;
  std::string animation = "animation.json";
  kf::DeviceChoice device;
  int width = 512;
  int height = 512;
};

Args parse_args(int argc, char** argv) {
  Args a;
  std::string file;  // the animation named on the line, if any (else the default)
  kf::ArgCursor args(argc, argv);
  while (args.next()) {
    const std::string& arg = args.arg();
    if (arg == "--headless") a.headless = true;
    else if (arg == "--load") a.load = true;
    else if (arg == "--validate") a.validate = true;
    else if (arg == "--no-hud") a.hud = false;
    else if (arg == "--hud") a.capture_hud = true;
    else if (arg == "--recover") a.recover = true;
    else if (arg == "--autosave") {
      a.autosave_seconds = static_cast<int>(args.whole_number(0, 86400, "whole seconds from 0 (off) to 86400"));
    } else if (arg == "--has-window") a.has_window = true;
    else if (arg == "--script") a.script = args.value();
    else if (arg == "--scene") a.scene = args.value();
    else if (arg == "--device") a.device = args.device();
    else if (arg == "--present") {
      const std::string v = args.value();
      const auto mode = kf::present_mode_from_name(v);
      if (!mode) usage_error("--present " + v + ": expected auto, swapchain or x11-shm");
      a.present = *mode;
    } else if (arg == "--size") {
      const kf::ImageSize size = args.image_size();
      a.width = size.width;
      a.height = size.height;
    } else args.positional({&file}, "one animation file");
  }
  if (!file.empty()) a.animation = file;
  if (a.headless && a.script.empty()) usage_error("--headless needs --script SCRIPT");
  return a;
}

int run(const Args& args) {
  if (args.has_window) return kf::window_available() ? kExitOk : kf::kExitNoWindow;
  if (!args.headless) {
    kf::WindowOptions w;
    w.animation_path = args.animation;
    w.scene_path = kf::scene_for(args.animation, args.scene);
    w.device = args.device;
    w.script = args.script;
    w.width = args.width;
    w.height = args.height;
    w.validate = args.validate || kf::validation_requested_by_environment();
    w.load = args.load;
    w.recover = args.recover;
    w.autosave_seconds = args.autosave_seconds;
    w.hud = args.hud;
    w.capture_hud = args.capture_hud;
    w.present = args.present;
    return kf::run_window(w);
  }
  kf::ContextOptions options;
  options.validate = args.validate || kf::validation_requested_by_environment();
  options.device = args.device;
  kf::VulkanContext ctx(options);
  int status = kExitOk;
  {
    kf::HeadlessRendering rendering(ctx,
                                    {static_cast<std::uint32_t>(args.width), static_cast<std::uint32_t>(args.height)});
    kf::OffscreenRenderer& renderer = rendering.offscreen;
    kf::EditorOptions editor_options;
    editor_options.animation_path = args.animation;
    editor_options.scene_path = kf::scene_for(args.animation, args.scene);
    editor_options.width = args.width;
    editor_options.height = args.height;
    kf::Editor editor(editor_options, std::cout, &renderer);
    editor.start(args.load, args.recover);  // headless runs never autosave: scripts are replayable
    std::unique_ptr<kf::HudOverlay> hud;
    if (args.capture_hud) {  // --hud: the captures show the HUD, as the window would
      hud = std::make_unique<kf::HudOverlay>(rendering.submitter, nullptr, 2, rendering.renderer.colour_pass());
      renderer.set_capture_overlay([&](VkCommandBuffer cmd, const kf::RenderTarget& target) {
        hud->build(editor, target.extent());
        hud->record(cmd);
      });
    }
    kf::ScriptRunner runner(editor, renderer);
    try {
      runner.run_file(args.script);
    } catch (const kf::ScriptError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      status = kExitScript;
    } catch (const std::exception& e) {
      return kf::end_session_saving(editor, e);  // a lost device, any Vulkan failure, anything else: nothing lost
    }
  }
  return kf::report_validation(ctx.validation_errors(), status);
}

}  // namespace

int main(int argc, char** argv) {
  return kf::run_main(kProgram, [&] { return run(parse_args(argc, argv)); });
}
