// keyframer-import [--scene SCENE.gltf|glb] IN.gltf|IN.glb -o OUT.json|OUT.txt [--animation NAME|INDEX]
//   [--step-tolerance SECONDS]
//   [--tolerance T]
// keyframer-import [--scene SCENE.gltf|glb] IN.bvh|IN.fbx -o OUT.json|OUT.txt [--map MAP.json] [--turn DEGREES]
//   [--tolerance DEG,LEN] [--no-reduce]
// Reads one animation of a glTF file (engine/anim/gltf_import.h), or a motion capture take retargeted onto the
// scene (engine/mocap/mocap_import.h), and writes it as a Keyframer animation file.
// Exit 0; 1 for a file that cannot be imported (one line, nothing written); 2 for a wrong command line; 6 when
// the output cannot be written.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/anim/gltf_import.h"
#include "engine/anim/scene_frame.h"
#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "engine/mocap/mocap_import.h"
#include "engine/scene/gltf_scene.h"
#include "engine/scene/robot_scene.h"

namespace {

using namespace kf;

constexpr Program kProgram{"keyframer-import",
                           "usage: keyframer-import [--scene SCENE.gltf|glb] IN.gltf|IN.glb -o OUT.json|OUT.txt\n"
                           "         [--animation NAME|INDEX] [--step-tolerance SECONDS] [--tolerance T]\n"
                           "       keyframer-import [--scene SCENE.gltf|glb] IN.bvh|IN.fbx -o OUT.json|OUT.txt\n"
                           "         [--map MAP.json] [--turn DEGREES] [--tolerance DEG,LEN] [--no-reduce]"};

constexpr NumberRange kBelowOne{0.0, 1.0, true};
constexpr const char* kBelowOneSaid = "a number above 0 and below 1";

struct Args {
  std::string in, out, scene;
  GltfImportOptions options;
  // Motion capture: --map, --turn, --tolerance DEG,LEN, --no-reduce.
  std::string map;
  std::optional<double> turn;
  std::string tolerance;
  bool no_reduce = false;
};

constexpr NumberRange kAnyAngle{-360.0, 360.0};

// --tolerance of a glTF import: one number; of motion capture: DEG,LEN (degrees, then scene units).
void parse_tolerance(Args& a, std::optional<KeyTolerance>& mocap) {
  if (a.tolerance.empty()) return;
  const std::string said = "--tolerance " + a.tolerance + ": expected ";
  if (!is_motion_path(a.in)) {
    const auto t = parse_number(a.tolerance, kBelowOne);
    if (!t) usage_error(said + kBelowOneSaid);
    a.options.tolerance = *t;
    return;
  }
  const std::size_t comma = a.tolerance.find(',');
  const auto deg =
      comma == std::string::npos ? std::nullopt : parse_number(a.tolerance.substr(0, comma), {0.0, 180.0, true});
  const auto len =
      comma == std::string::npos ? std::nullopt : parse_number(a.tolerance.substr(comma + 1), {0.0, 1e300, true});
  if (!deg || !len) usage_error(said + "DEG,LEN: degrees above 0 and below 180, a length above 0");
  mocap = KeyTolerance{glm::radians(*deg), *len};
}

Args parse(int argc, char** argv) {
  Args a;
  ArgCursor args(argc, argv);
  while (args.next()) {
    const std::string& arg = args.arg();
    if (arg == "-o" || arg == "--out") a.out = args.value();
    else if (arg == "--scene") a.scene = args.value();
    else if (arg == "--animation") a.options.animation = args.value();
    else if (arg == "--step-tolerance") a.options.step_tolerance = args.number(kBelowOne, kBelowOneSaid);
    else if (arg == "--tolerance") a.tolerance = args.value();
    else if (arg == "--map") a.map = args.value();
    else if (arg == "--turn") a.turn = args.number(kAnyAngle, "degrees from -360 to 360");
    else if (arg == "--no-reduce") a.no_reduce = true;
    else args.positional({&a.in}, "one input file");
  }
  if (a.in.empty() || a.out.empty()) usage_error("needs IN.gltf|IN.glb|IN.bvh|IN.fbx and -o OUT.json|OUT.txt");
  if (!is_motion_path(a.in) && (!a.map.empty() || a.turn || a.no_reduce))
    usage_error("--map, --turn and --no-reduce are for motion capture (IN.bvh or IN.fbx)");
  if (is_motion_path(a.in) && (a.options.animation || a.options.step_tolerance != GltfImportOptions{}.step_tolerance))
    usage_error("--animation and --step-tolerance are for glTF (IN.gltf or IN.glb)");
  if (is_gltf_path(a.out))
    usage_error(a.out + ": the output is a Keyframer animation (.json or .txt); keyframer-gltf writes glTF");
  return a;
}

// The animation written to -o, naming its scene; false (after one line) when it cannot be.
bool write_out(Animation& anim, const Args& args, const std::vector<std::string>& names) {
  if (!args.scene.empty()) anim.scene = scene_relative_to(args.scene, args.out);
  try {
    const std::string note = write_animation_file(args.out, anim, names);
    if (!note.empty()) std::fprintf(stderr, "keyframer-import: %s\n", note.c_str());
  } catch (const FileError& e) {
    std::fprintf(stderr, "keyframer-import: %s\n", e.what());
    return false;
  }
  return true;
}

// A short figure for the line of counts: four significant digits.
std::string figure(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// A take retargeted onto the scene, reduced and written; one line of counts.
int run_mocap(Args args) {
  MocapImportOptions options;
  parse_tolerance(args, options.tolerance);
  options.reduce = !args.no_reduce;
  if (args.turn) options.retarget.turn_degrees = *args.turn;
  MocapImport imported;
  std::vector<std::string> names;
  try {
    const Scene scene = load_scene(args.scene);
    names = scene.node_names();
    if (!args.map.empty()) options.retarget.map = read_joint_map(args.map);
    std::vector<std::string> notes;
    const MotionTake take = read_motion_file(args.in, &notes);
    imported = import_motion(take, scene, options, args.in);
    notes.insert(notes.end(), imported.notes.begin(), imported.notes.end());
    for (const std::string& note : notes)
      std::fprintf(stderr, "keyframer-import: %s: %s\n", args.in.c_str(), note.c_str());
  } catch (const FileError& e) {
    std::fprintf(stderr, "keyframer-import: %s\n", e.what());
    return kExitScript;
  }
  if (!write_out(imported.animation, args, names)) return kExitFailure;
  std::fprintf(stderr,
               "keyframer-import: %s: %zu frames read, %zu steps, %zu keys -> %zu kept (%s), at most %s degrees and %s "
               "units off (tolerance %s degrees, %s units) -> %s\n",
               args.in.c_str(), imported.frames, imported.steps, imported.keys_before, imported.keys_after,
               args.no_reduce ? "--no-reduce" : "reduced", figure(glm::degrees(imported.error.radians)).c_str(),
               figure(imported.error.length).c_str(), figure(glm::degrees(imported.tolerance.radians)).c_str(),
               figure(imported.tolerance.length).c_str(), args.out.c_str());
  return kExitOk;
}

int run(Args args) {
  if (is_motion_path(args.in)) return run_mocap(args);
  std::optional<KeyTolerance> unused;
  parse_tolerance(args, unused);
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
  if (!write_out(anim, args, names)) return kExitFailure;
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
