// keyframer-mannequin OUT.glb: writes the character Keyframer ships (assets/characters/mannequin.glb), the same
// bytes every time (a test regenerates it and compares). With --rig JOINTS SIDES RINGS [--textured], a generated
// rig instead (the benchmarks' characters). What they are: tools/characters/characters.h.
#include <cstdio>
#include <string>

#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "engine/io/file_io.h"
#include "tools/characters/characters.h"

namespace {

using namespace kf;

constexpr Program kProgram{"keyframer-mannequin",
                           "usage: keyframer-mannequin OUT.glb [--rig JOINTS SIDES RINGS [--textured]]"};

int run(int argc, char** argv) {
  ArgCursor args(argc, argv);
  std::string out;
  int rig[3] = {0, 0, 0};
  bool textured = false;
  while (args.next()) {
    if (args.arg() == "--rig") {
      rig[0] = static_cast<int>(args.whole_number(2, 1000, "a joint count from 2 to 1000"));
      rig[1] = static_cast<int>(args.whole_number(3, 64, "a side count from 3 to 64"));
      rig[2] = static_cast<int>(args.whole_number(1, 64, "a ring count from 1 to 64"));
    } else if (args.arg() == "--textured") {
      textured = true;
    } else {
      args.positional({&out}, "one output file");
    }
  }
  if (out.empty()) usage_error("no output file");
  if (textured && !rig[0]) usage_error("--textured is for a generated rig (--rig)");
  write_file_atomically(out, rig[0] ? generated_rig_glb(rig[0], rig[1], rig[2], textured) : mannequin_glb());
  std::printf("keyframer-mannequin: wrote %s\n", out.c_str());
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return kf::run_main(kProgram, [&] { return run(argc, argv); });
}
