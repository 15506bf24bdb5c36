// keyframer-soak [ANIMATION_FILE] [STEPS]: plays the animation headless through the Editor for STEPS steps
// (default 100000), restarting playback whenever it ends and rendering a frame every 10 steps, and prints the
// resident memory at the start and the end. Memory must not grow with steps.
// keyframer-soak --edits ANIMATION_FILE [ROUNDS]: edits through the Editor instead (a drag, u, n, d, undo, redo
// and moves between keyframes, ROUNDS times, default 20000), for a long animation; memory must stay flat once
// the undo history is full.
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

// Edits, undo and redo on a long animation: the undo history fills (1000 steps) and then stays as large.
int soak_edits(const std::string& file, long long rounds) {
  std::ostringstream quiet;
  kf::EditorOptions eo;
  eo.animation_path = file;
  kf::Editor editor(eo, quiet, nullptr);
  if (!editor.load_animation()) {
    std::fprintf(stderr, "keyframer-soak: %s", quiet.str().c_str());
    return 1;
  }
  auto round = [&](long long k) {
    const int dx = static_cast<int>(k % 13) + 1;
    editor.mouse_move(100, 100);
    editor.mouse_down(kf::MouseButton::right, 100, 100, false);
    editor.mouse_move(100 + dx, 110);
    editor.mouse_up(kf::MouseButton::right, 100 + dx, 110);
    editor.key({"u", false, false});
    editor.key({"n", false, false});
    editor.key({"z", true, false});  // undo the n
    editor.key({"y", true, false});  // redo it
    editor.key({"d", false, false});
    editor.key({k % 2 ? ">" : "<", false, false});
    if (k % 1000 == 0) quiet.str("");
  };
  for (long long k = 0; k < 2000; ++k) round(k);  // fill the undo history first
  const long start = resident_kib();
  for (long long k = 0; k < rounds; ++k) round(k);
  const long end = resident_kib();
  std::printf(
      "keyframer-soak: %lld rounds of edits, undo and redo on %zu keyframes of %s; resident memory with "
      "the undo history full %ld KiB, at the end %ld KiB (%+ld KiB)\n",
      rounds, editor.keyframes().size(), file.c_str(), start, end, end - start);
  return 0;
}

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--edits") {
    if (argc < 3) {
      std::fprintf(stderr, "usage: keyframer-soak --edits ANIMATION_FILE [ROUNDS]\n");
      return 2;
    }
    return soak_edits(argv[2], argc > 3 ? std::atoll(argv[3]) : 20000);
  }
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
