// keyframer-gltf ANIMATION_FILE -o OUT.glb|OUT.gltf [--scene SCENE.gltf|glb] [--steps-per-segment S]
// The robots' scene and the keyframes (tools/gltf/gltf_export.h), or a scene of your own written back with the
// keyframes as one more animation (tools/gltf/scene_export.h).
#include <cstdio>
#include <filesystem>
#include <string>

#include "engine/anim/animation_file.h"
#include "engine/anim/scene_frame.h"
#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "engine/runtime/playback_clock.h"
#include "engine/scene/gltf_scene.h"
#include "engine/scene/robot_scene.h"
#include "tools/gltf/gltf_export.h"
#include "tools/gltf/scene_export.h"

namespace {

using namespace kf;

constexpr Program kProgram{"keyframer-gltf",
                           "usage: keyframer-gltf ANIMATION_FILE -o OUT.glb|OUT.gltf [--scene SCENE.gltf|glb]\n"
                           "         [--steps-per-segment S]"};

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

struct Args {
  std::string in, out, scene;
  int steps_per_segment = 0;  // 0: the file's own, or the default
};

Args parse(int argc, char** argv) {
  Args a;
  ArgCursor args(argc, argv);
  while (args.next()) {
    const std::string& arg = args.arg();
    if (arg == "-o" || arg == "--out") a.out = args.value();
    else if (arg == "--scene") a.scene = args.value();
    else if (arg == "--steps-per-segment") {
      a.steps_per_segment = static_cast<int>(args.whole_number(1, kMaxStepsPerSegment, "an integer from 1 to 1000000"));
    } else args.positional({&a.in}, "one animation file");
  }
  if (a.in.empty() || a.out.empty()) usage_error("need ANIMATION_FILE and -o OUT");
  if (!ends_with(a.out, ".glb") && !ends_with(a.out, ".gltf"))
    usage_error(a.out + ": the output must end in .glb or .gltf");
  return a;
}

int run(const Args& args) {
  Animation anim;
  Scene scene;
  try {
    scene = load_scene(scene_for(args.in, args.scene));
    anim = read_animation_file(args.in, scene.node_names());
    anim.rest = frame_from_scene(scene.rbt_nodes);  // what a node without shown keys keeps
  } catch (const FileError& e) {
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
  const bool binary = ends_with(args.out, ".glb");
  // A scene of your own: its file back, with the keyframes as an animation named after the animation file.
  const auto bytes = scene.robots() ? gltf_file_bytes(anim, s, binary)
                                    : scene_gltf_bytes(scene, anim, s, std::filesystem::path(args.in).stem().string(),
                                                       binary, args.out);
  write_file_atomically(args.out, std::string(bytes.begin(), bytes.end()));
  std::fprintf(stderr, "keyframer-gltf: wrote %s (%zu bytes)\n", args.out.c_str(), bytes.size());
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return kf::run_main(kProgram, [&] { return run(parse(argc, argv)); });
}
