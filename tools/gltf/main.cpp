// keyframer-gltf ANIMATION_FILE -o OUT.glb|OUT.gltf [--steps-per-segment S]
#include <cstdio>
#include <string>

#include "engine/anim/animation_file.h"
#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "engine/runtime/playback_clock.h"
#include "engine/scene/robot_scene.h"
#include "tools/gltf/gltf_export.h"

namespace {

using namespace kf;

constexpr Program kProgram{"keyframer-gltf",
                           "usage: keyframer-gltf ANIMATION_FILE -o OUT.glb|OUT.gltf [--steps-per-segment S]"};

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

struct Args {
  std::string in, out;
  int steps_per_segment = 0;  // 0: the file's own, or the default
};

Args parse(int argc, char** argv) {
  Args a;
  ArgCursor args(argc, argv);
  while (args.next()) {
    const std::string& arg = args.arg();
    if (arg == "-o" || arg == "--out") a.out = args.value();
    else if (arg == "--steps-per-segment") {
      a.steps_per_segment = static_cast<int>(args.whole_number(1, kMaxStepsPerSegment, "an integer from 1 to 1000000"));
    } else if (args.is_option()) args.unknown_option();
    else if (a.in.empty()) a.in = arg;
    else usage_error("more than one animation file");
  }
  if (a.in.empty() || a.out.empty()) usage_error("need ANIMATION_FILE and -o OUT");
  if (!ends_with(a.out, ".glb") && !ends_with(a.out, ".gltf"))
    usage_error(a.out + ": the output must end in .glb or .gltf");
  return a;
}

int run(const Args& args) {
  Animation anim;
  try {
    anim = read_animation_file(args.in, make_robot_scene().node_names());
  } catch (const AnimationFileError& e) {
    std::fprintf(stderr, "keyframer-gltf: %s\n", e.what());
    return kExitScript;
  }
  const int s = args.steps_per_segment ? args.steps_per_segment
                                       : anim.steps_per_segment.value_or(PlaybackClock::kDefaultStepsPerSegment);
  if (anim.keyframes.size() < 4) {
    std::fprintf(stderr, "keyframer-gltf: %s: playback needs at least 4 keyframes (it has %zu)\n", args.in.c_str(),
                 anim.keyframes.size());
    return kExitScript;
  }
  const auto bytes = gltf_file_bytes(anim, s, ends_with(args.out, ".glb"));
  write_file_atomically(args.out, std::string(bytes.begin(), bytes.end()));
  std::fprintf(stderr, "keyframer-gltf: wrote %s (%zu bytes)\n", args.out.c_str(), bytes.size());
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return kf::run_main(kProgram, [&] { return run(parse(argc, argv)); });
}
