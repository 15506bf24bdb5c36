// keyframer-gltf ANIMATION_FILE -o OUT.glb|OUT.gltf [--steps-per-segment S]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/anim/animation_file.h"
#include "engine/anim/playback_clock.h"
#include "engine/cli/exit_status.h"
#include "engine/scene/robot_scene.h"
#include "tools/gltf/gltf_export.h"

namespace {

constexpr const char* kUsage = "usage: keyframer-gltf ANIMATION_FILE -o OUT.glb|OUT.gltf [--steps-per-segment S]";

[[noreturn]] void usage(const std::string& m) {
  std::fprintf(stderr, "keyframer-gltf: %s\n%s\n", m.c_str(), kUsage);
  std::exit(kf::kExitUsage);
}

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string in, out;
  int s = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-o" || a == "--out") {
      if (i + 1 >= argc) usage(a + " needs a file");
      out = argv[++i];
    } else if (a == "--steps-per-segment") {
      if (i + 1 >= argc) usage(a + " needs a value");
      const std::string v = argv[++i];
      s = std::atoi(v.c_str());
      if (s < 1 || s > kf::kMaxStepsPerSegment || v.find_first_not_of("0123456789") != std::string::npos) {
        usage("--steps-per-segment " + v + ": expected an integer from 1 to 1000000");
      }
    } else if (a == "--help" || a == "-h") {
      std::printf("%s\n", kUsage);
      return 0;
    } else if (!a.empty() && a[0] == '-') usage("unknown option " + a);
    else if (in.empty()) in = a;
    else usage("more than one animation file");
  }
  if (in.empty() || out.empty()) usage("need ANIMATION_FILE and -o OUT");
  if (!ends_with(out, ".glb") && !ends_with(out, ".gltf")) usage(out + ": the output must end in .glb or .gltf");
  return kf::run_main("keyframer-gltf", [&] {
    kf::Animation anim;
    try {
      anim = kf::read_animation_file(in, kf::make_robot_scene().node_names());
    } catch (const kf::AnimationFileError& e) {
      std::fprintf(stderr, "keyframer-gltf: %s\n", e.what());
      return kf::kExitScript;
    }
    if (s == 0) s = anim.steps_per_segment.value_or(kf::PlaybackClock::kDefaultStepsPerSegment);
    if (anim.keyframes.size() < 4) {
      std::fprintf(stderr, "keyframer-gltf: %s: playback needs at least 4 keyframes (it has %zu)\n", in.c_str(),
                   anim.keyframes.size());
      return kf::kExitScript;
    }
    const auto bytes = kf::gltf_file_bytes(anim, s, ends_with(out, ".glb"));
    kf::write_file_atomically(out, std::string(bytes.begin(), bytes.end()));
    std::fprintf(stderr, "keyframer-gltf: wrote %s (%zu bytes)\n", out.c_str(), bytes.size());
    return kf::kExitOk;
  });
}
