// keyframer-soak [ANIMATION_FILE] [STEPS]: plays the animation headless through the Editor for STEPS steps
// (default 100000), restarting playback whenever it ends and rendering a frame every 10 steps, and prints the
// resident memory at the start and the end. Memory must not grow with steps.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "editor/editor.h"
#include "engine/render/context.h"
#include "engine/render/offscreen.h"

namespace {

long resident_kib() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : "assets/animations/wave.json";
  const long long steps = argc > 2 ? std::atoll(argv[2]) : 100000;
  kf::ContextOptions options;
  options.validate = kf::validation_requested_by_environment();
  kf::VulkanContext ctx(options);
  kf::HeadlessRendering rendering(ctx, {512, 512});
  kf::OffscreenRenderer& renderer = rendering.offscreen;
  std::ostringstream quiet;
  kf::EditorOptions eo;
  eo.animation_path = file;
  kf::Editor editor(eo, quiet, &renderer);
  if (!editor.load_animation()) {
    std::fprintf(stderr, "keyframer-soak: %s", quiet.str().c_str());
    return 1;
  }
  editor.key({"y", false, false});
  renderer.render(editor.frame_desc());
  const long start = resident_kib();
  long long rendered = 0;
  for (long long k = 1; k <= steps; ++k) {
    if (!editor.playing()) editor.key({"y", false, false});
    editor.tick(1);
    if (k % 10 == 0) {
      renderer.render(editor.frame_desc());
      ++rendered;
    }
    if (k % 10000 == 0) quiet.str("");  // the editor's messages would otherwise pile up here
  }
  const long end = resident_kib();
  std::printf(
      "keyframer-soak: %lld steps of %s, %lld frames rendered; resident memory at the start %ld KiB, "
      "at the end %ld KiB (%+ld KiB)\n",
      steps, file.c_str(), rendered, start, end, end - start);
  const auto errors = ctx.message_count(kf::Severity::error);
  return ctx.validating() && errors > 0 ? 4 : 0;
}
