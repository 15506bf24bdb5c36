// libFuzzer target: the headless script parser. Every line either parses or throws ScriptError; parsed numbers
// stay inside their documented ranges.
#include <cstdlib>
#include <sstream>
#include <string>

#include "editor/script_runner.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(in, line);) {
    try {
      const kf::ScriptCommand c = kf::parse_script_line(line);
      using Kind = kf::ScriptCommand::Kind;
      if (c.kind == Kind::size && (c.numbers[0] < 1 || c.numbers[1] < 1 || c.numbers[0] > kf::kMaxImageSide))
        std::abort();
      if (c.kind == Kind::drag && c.numbers[4] < 1) std::abort();
      if (c.kind == Kind::tick && c.numbers[0] < 0) std::abort();
      if ((c.kind == Kind::capture || c.kind == Kind::pose) && c.file.empty()) std::abort();
      if (c.kind == Kind::key && c.key.key.empty()) std::abort();
    } catch (const kf::ScriptError& e) {
      if (std::string(e.what()).find('\n') != std::string::npos) std::abort();
    }
  }
  return 0;
}
