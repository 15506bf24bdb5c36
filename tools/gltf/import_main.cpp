// keyframer-import [--scene SCENE.gltf|glb] IN.gltf|IN.glb -o OUT.json|OUT.txt [--animation NAME|INDEX]
//   [--step-tolerance SECONDS]
//   [--tolerance T]
// Reads one animation of a glTF file (engine/anim/gltf_import.h) and writes it as a Keyframer animation file.
// Exit 0; 1 for a file that cannot be imported (one line, nothing written); 2 for a wrong command line; 6 when
// the output cannot be written.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/anim/gltf_import.h"
#include "engine/anim/scene_frame.h"
#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "engine/scene/gltf_scene.h"
#include "engine/scene/robot_scene.h"

namespace {

using namespace kf;

constexpr Program kProgram{"keyframer-import",
                           "usage: keyframer-import [--scene SCENE.gltf|glb] IN.gltf|IN.glb -o OUT.json|OUT.txt\n"
                           "         [--animation NAME|INDEX]"
                           "         [--step-tolerance SECONDS] [--tolerance T]"};

constexpr NumberRange kBelowOne{0.0, 1.0, true};
constexpr const char* kBelowOneSaid = "a number above 0 and below 1";

struct Args {
  std::string in, out, scene;
  GltfImportOptions options;
};

Args parse(int argc, char** argv) {
  Args a;
  ArgCursor args(argc, argv);
  while (args.next()) {
    const std::string& arg = args.arg();
    if (arg == "-o" || arg == "--out") a.out = args.value();
    else if (arg == "--scene") a.scene = args.value();
    else if (arg == "--animation") a.options.animation = args.value();
    else if (arg == "--step-tolerance") a.options.step_tolerance = args.number(kBelowOne, kBelowOneSaid);
    else if (arg == "--tolerance") a.options.tolerance = args.number(kBelowOne, kBelowOneSaid);
    else args.positional({&a.in}, "one input file");
  }
  if (a.in.empty() || a.out.empty()) usage_error("needs IN.gltf|IN.glb and -o OUT.json|OUT.txt");
  if (is_gltf_path(a.out))
    usage_error(a.out + ": the output is a Keyframer animation (.json or .txt); keyframer-gltf writes glTF");
  return a;
}

int run(Args args) {
  GltfImport imported;
  std::vector<std::string> names;
  try {
    // A scene of your own: its node names, and its own pose for the nodes the file does not have.
    const Scene scene = load_scene(args.scene);
    names = scene.node_names();
    if (!args.scene.empty()) args.options.rest = frame_from_scene(scene.rbt_nodes);
    const std::string bytes = read_file(args.in);
    if (!looks_like_gltf(bytes)) {
      std::fprintf(stderr, "keyframer-import: %s: not a glTF file (no GLB magic, no JSON \"asset\" object)\n",
                   args.in.c_str());
      return kExitScript;
    }
    imported = import_gltf(bytes, args.in, names, args.options);
  } catch (const FileError& e) {
    std::fprintf(stderr, "keyframer-import: %s\n", e.what());
    return kExitScript;
  }
  for (const std::string& note : imported.notes) std::fprintf(stderr, "keyframer-import: %s\n", note.c_str());
  Animation& anim = imported.animation;
  if (!args.scene.empty()) anim.scene = scene_relative_to(args.scene, args.out);
  try {
    write_animation_file(args.out, anim, names);
  } catch (const FileError& e) {
    std::fprintf(stderr, "keyframer-import: %s\n", e.what());
    return kExitFailure;
  }
  const std::size_t n = anim.keyframes.size() - 2;
  std::fprintf(stderr, "keyframer-import: animation %d%s: %zu keyframes over %lld steps (%s) -> %s%s\n", imported.index,
               imported.name.empty() ? "" : (" '" + imported.name + "'").c_str(), n,
               static_cast<long long>(imported.steps),
               imported.exact ? "LINEAR on whole steps: a keyframe at each key time"
                              : "sampled at every step, keyframes kept where the motion needs them",
               args.out.c_str(),
               format_for_path(args.out) == AnimationFormat::classic && anim.timed()
                   ? " (the classic format keeps no per-segment steps: the timing is not saved in it)"
                   : "");
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return kf::run_main(kProgram, [&] { return run(parse(argc, argv)); });
}
