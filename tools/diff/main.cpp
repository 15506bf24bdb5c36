// keyframer-diff A B [--scene SCENE.gltf|glb] [--tolerance-deg D] [--tolerance-pos P] [--keys] [--json]
// Compares two animations (JSON, classic or glTF) pose by pose: per node the largest rotation and position
// difference and the first step past tolerance. Exit 0 within tolerance, 1 past it, 2 for a wrong command line
// or a file that cannot be read (as diff(1): 0 same, 1 different, 2 trouble).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/anim/scene_frame.h"
#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "engine/scene/gltf_scene.h"
#include "engine/scene/robot_scene.h"
#include "tools/diff/anim_diff.h"

namespace {

using namespace kf;

constexpr Program kProgram{
    "keyframer-diff",
    "usage: keyframer-diff A B [--scene SCENE.gltf|glb] [--tolerance-deg D] [--tolerance-pos P]\n"
    "         [--keys] [--json]"};

constexpr NumberRange kNonNegative{0.0, std::numeric_limits<double>::max()};

struct Args {
  std::string a, b, scene;
  DiffOptions options;
  bool json = false;
};

Args parse(int argc, char** argv) {
  Args a;
  ArgCursor args(argc, argv);
  while (args.next()) {
    const std::string& arg = args.arg();
    if (arg == "--tolerance-deg") a.options.tolerance_deg = args.number(kNonNegative, "a number of 0 or more");
    else if (arg == "--tolerance-pos") a.options.tolerance_pos = args.number(kNonNegative, "a number of 0 or more");
    else if (arg == "--keys") a.options.keys = true;
    else if (arg == "--scene") a.scene = args.value();
    else if (arg == "--json") a.json = true;
    else args.positional({&a.a, &a.b}, "two animations");
  }
  if (a.b.empty()) usage_error("needs two animation files, A and B");
  return a;
}

constexpr int kExitTrouble = 2;

int run(const Args& args) {
  Animation a, b;
  std::vector<std::string> names;
  try {
    // A's scene (--scene, else the one A names); B must have its nodes. A glTF file fills what it lacks from it.
    const Scene scene = load_scene(scene_for(args.a, args.scene));
    names = scene.node_names();
    const Frame rest = frame_from_scene(scene.rbt_nodes);
    a = read_animation_file(args.a, names, nullptr, &rest);
    b = read_animation_file(args.b, names, nullptr, &rest);
    a.rest = b.rest = rest;  // what a node without shown keys keeps
  } catch (const FileError& e) {
    std::fprintf(stderr, "keyframer-diff: %s\n", e.what());
    return kExitTrouble;
  }
  AnimationDiff d;
  try {
    d = diff_animations(a, b, names, args.options);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "keyframer-diff: %s (%s)\n", e.what(), (e.what()[0] == 'A' ? args.a : args.b).c_str());
    return kExitTrouble;
  }
  std::fputs((args.json ? diff_json(d, args.options) : diff_table(d, args.options)).c_str(), stdout);
  return d.within() ? kExitOk : kExitScript;
}

}  // namespace

int main(int argc, char** argv) {
  return kf::run_main(kProgram, [&] { return run(parse(argc, argv)); });
}
