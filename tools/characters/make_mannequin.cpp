// keyframer-mannequin OUT.glb: writes the character Keyframer ships (assets/characters/mannequin.glb), the same
// bytes every time (a test regenerates it and compares). What it is: tools/characters/characters.h.
#include <cstdio>
#include <string>

#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "engine/io/file_io.h"
#include "tools/characters/characters.h"

namespace {

using namespace kf;

constexpr Program kProgram{"keyframer-mannequin", "usage: keyframer-mannequin OUT.glb"};

int run(int argc, char** argv) {
  ArgCursor args(argc, argv);
  std::string out;
  while (args.next()) {
    args.positional({&out}, "one output file");
  }
  if (out.empty()) usage_error("no output file");
  write_file_atomically(out, mannequin_glb());
  std::printf("keyframer-mannequin: wrote %s\n", out.c_str());
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return kf::run_main(kProgram, [&] { return run(argc, argv); });
}
