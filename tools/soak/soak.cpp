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
#include <vector>

#include "editor/editor.h"
#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "engine/render/context.h"
#include "engine/render/offscreen.h"

namespace {

constexpr kf::Program kProgram{"keyframer-soak",
                               "usage: keyframer-soak [ANIMATION_FILE] [STEPS] [--device auto|lavapipe|N]\n"
                               "       keyframer-soak --edits ANIMATION_FILE [ROUNDS]"};

struct Args {
  bool edits = false;
  std::string file = "assets/animations/wave.json";
  long long count = 0;  // steps or rounds; 0: the default
  kf::DeviceChoice device;
};

Args parse(int argc, char** argv) {
  Args a;
  std::vector<std::string> plain;
  kf::ArgCursor args(argc, argv);
  while (args.next()) {
    if (args.arg() == "--edits") a.edits = true;
    else if (args.arg() == "--device") a.device = args.device();
    else if (args.is_option()) args.unknown_option();
    else plain.push_back(args.arg());
  }
  if (plain.size() > 2) kf::usage_error("too many arguments: " + plain[2]);
  if (a.edits && plain.empty()) kf::usage_error("--edits needs ANIMATION_FILE");
  if (!plain.empty()) a.file = plain[0];
  if (plain.size() == 2) {
    const auto n = kf::parse_whole_number(plain[1], 1, 1'000'000'000'000LL);
    if (!n) kf::usage_error(plain[1] + ": expected a whole number of " + (a.edits ? "rounds" : "steps") + " from 1");
    a.count = *n;
  }
  return a;
}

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
    return kf::kExitScript;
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
  return kf::kExitOk;
}

int soak_playback(const Args& args) {
  const std::string& file = args.file;
  const long long steps = args.count ? args.count : 100000;
  kf::ContextOptions options;
  options.validate = kf::validation_requested_by_environment();
  options.device = args.device;
  kf::VulkanContext ctx(options);
  kf::HeadlessRendering rendering(ctx, {512, 512});
  kf::OffscreenRenderer& renderer = rendering.offscreen;
  std::ostringstream quiet;
  kf::EditorOptions eo;
  eo.animation_path = file;
  kf::Editor editor(eo, quiet, &renderer);
  if (!editor.load_animation()) {
    std::fprintf(stderr, "keyframer-soak: %s", quiet.str().c_str());
    return kf::kExitScript;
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
  return kf::report_validation(ctx.validation_errors(), kf::kExitOk);
}

int main(int argc, char** argv) {
  return kf::run_main(kProgram, [&] {
    const Args args = parse(argc, argv);
    return args.edits ? soak_edits(args.file, args.count ? args.count : 20000) : soak_playback(args);
  });
}
