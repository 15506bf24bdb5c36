// keyframer-render ANIMATION_FILE --out DIR [--size WxH] [--view sky|robot1|robot2] [--frames A:B | --part I/N]
//   [--steps-per-segment S] [--interpolation linear|catmull_rom] [--onion] [--trail NODE]... [--loop N]
//   [--contact-sheet FILE.png] [--video FILE.mp4]
// Renders playback steps to DIR/frame_NNNNN.png (numbered by step; with --loop, by playback step).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "engine/anim/motion.h"
#include "engine/anim/playback_clock.h"
#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "engine/render/offscreen.h"
#include "engine/render/vk_check.h"
#include "tools/render/batch.h"
#include "tools/render/contact_sheet.h"

namespace {

using namespace kf;

constexpr const char* kUsage =
    "usage: keyframer-render ANIMATION_FILE --out DIR [--size WxH] [--view sky|robot1|robot2]\n"
    "         [--frames A:B | --part I/N] [--steps-per-segment S] [--interpolation linear|catmull_rom]\n"
    "         [--onion] [--trail NODE]... [--loop N]\n"
    "         [--contact-sheet FILE.png] [--video FILE.mp4] [--device auto|lavapipe|N] [--validate] [--print-steps]";

[[noreturn]] void usage(const std::string& message) {
  std::fprintf(stderr, "keyframer-render: %s\n%s\n", message.c_str(), kUsage);
  std::exit(kExitUsage);
}

struct Args {
  std::string animation, out, contact_sheet, video, device = "auto";
  int width = 512, height = 512;
  View view = View::sky;
  std::optional<std::pair<long long, long long>> frames, part;
  std::optional<int> steps_per_segment;
  std::optional<Interpolation> interpolation;
  bool validate = false, print_steps = false, onion = false;
  std::vector<std::size_t> trails;
  std::optional<int> loops;
};

long long to_int(const std::string& s, const std::string& what) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(s, &used);
  } catch (const std::exception&) {
    usage(what + ": '" + s + "' is not an integer");
  }
  if (used != s.size()) usage(what + ": '" + s + "' is not an integer");
  return v;
}

std::pair<long long, long long> pair_of(const std::string& s, char sep, const std::string& what) {
  const auto p = s.find(sep);
  if (p == std::string::npos) usage(what + " " + s + ": expected two integers separated by '" + sep + "'");
  return {to_int(s.substr(0, p), what), to_int(s.substr(p + 1), what)};
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--out") a.out = value();
    else if (arg == "--size") {
      const std::string v = value();
      const auto size = parse_image_size(v);
      if (!size) usage("--size " + v + ": expected WxH with each side from 1 to " + std::to_string(kMaxImageSide));
      a.width = size->width;
      a.height = size->height;
    } else if (arg == "--view") {
      const std::string v = value();
      const auto view = view_from_name(v);
      if (!view) usage("--view " + v + ": expected sky, robot1 or robot2");
      a.view = *view;
    } else if (arg == "--frames") a.frames = pair_of(value(), ':', "--frames");
    else if (arg == "--part") a.part = pair_of(value(), '/', "--part");
    else if (arg == "--steps-per-segment") {
      const long long s = to_int(value(), "--steps-per-segment");
      if (s < 1 || s > kMaxStepsPerSegment) usage("--steps-per-segment: must be from 1 to 1000000");
      a.steps_per_segment = static_cast<int>(s);
    } else if (arg == "--interpolation") {
      const std::string v = value();
      a.interpolation = interpolation_from_name(v);
      if (!a.interpolation) usage("--interpolation " + v + ": expected linear or catmull_rom");
    } else if (arg == "--onion") a.onion = true;
    else if (arg == "--trail") {
      const std::string v = value();
      const auto node = frame_index_of(make_robot_scene(), v);
      if (!node)
        usage("--trail " + v + ": not a node of the scene (robot1, robot1_lower_left_leg, ...: docs/formats.md)");
      a.trails.push_back(*node);
    } else if (arg == "--loop") {
      const long long n = to_int(value(), "--loop");
      if (n < 1 || n > 1000000) usage("--loop: must be from 1 to 1000000");
      a.loops = static_cast<int>(n);
    } else if (arg == "--contact-sheet") a.contact_sheet = value();
    else if (arg == "--video") a.video = value();
    else if (arg == "--device") a.device = value();
    else if (arg == "--validate") a.validate = true;
    else if (arg == "--print-steps") a.print_steps = true;
    else if (arg == "--help" || arg == "-h") {
      std::printf("%s\n", kUsage);
      std::exit(kExitOk);
    } else if (!arg.empty() && arg[0] == '-') usage("unknown option " + arg);
    else if (a.animation.empty()) a.animation = arg;
    else usage("more than one animation file: " + a.animation + " and " + arg);
  }
  if (a.animation.empty()) usage("no animation file");
  if (a.out.empty() && !a.print_steps) usage("--out DIR is required");
  if (a.frames && a.part) usage("--frames and --part cannot be combined");
  if (a.part && (a.part->second < 1 || a.part->first < 0 || a.part->first >= a.part->second)) {
    usage("--part I/N: need 0 <= I < N");
  }
  return a;
}

bool on_path(const char* program) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string p = path;
  for (std::size_t start = 0; start <= p.size();) {
    const auto end = p.find(':', start);
    const std::string dir = p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

// A progress bar with rate and time left on a terminal; a plain line every tenth otherwise.
class Progress {
 public:
  explicit Progress(std::int64_t total) : total_(total), tty_(::isatty(2)), start_(clock::now()) {}
  void update(std::int64_t done) {
    const double elapsed = std::chrono::duration<double>(clock::now() - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
    const double left = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
    if (tty_) {
      if (done != total_ && elapsed - last_ < 0.1) return;
      last_ = elapsed;
      const int width = 30;
      const int filled = static_cast<int>(width * done / std::max<std::int64_t>(total_, 1));
      std::fprintf(stderr, "\r[%s%s] %lld/%lld frames  %.1f fps  %.0f s left ",
                   std::string(static_cast<std::size_t>(filled), '#').c_str(),
                   std::string(static_cast<std::size_t>(width - filled), '.').c_str(), static_cast<long long>(done),
                   static_cast<long long>(total_), rate, left);
      if (done == total_) std::fprintf(stderr, "\n");
    } else if (done * 10 / total_ != reported_ * 10 / total_ || done == total_) {
      reported_ = done;
      std::fprintf(stderr, "rendered %lld/%lld frames (%.1f fps, %.0f s left)\n", static_cast<long long>(done),
                   static_cast<long long>(total_), rate, left);
    }
  }

 private:
  using clock = std::chrono::steady_clock;
  std::int64_t total_;
  bool tty_;
  clock::time_point start_;
  double last_ = -1;
  std::int64_t reported_ = 0;
};

int run(const Args& args) {
  const auto names = make_robot_scene().node_names();
  Animation anim;
  try {
    anim = read_animation_file(args.animation, names);
  } catch (const AnimationFileError& e) {
    std::fprintf(stderr, "keyframer-render: %s\n", e.what());
    return kExitScript;
  }
  if (anim.keyframes.size() < 4) {
    std::fprintf(stderr, "keyframer-render: %s: playback needs at least 4 keyframes (it has %zu)\n",
                 args.animation.c_str(), anim.keyframes.size());
    return kExitScript;
  }
  if (args.interpolation) anim.interpolation = *args.interpolation;
  const int s =
      args.steps_per_segment.value_or(anim.steps_per_segment.value_or(PlaybackClock::kDefaultStepsPerSegment));
  // The frames of a whole render: the file's range (all steps without one), or --loop N passes through it.
  const StepRange all = render_frames(anim, s, args.loops);
  if (args.print_steps) {
    std::printf("%lld\n", static_cast<long long>(all.size()));
    return kExitOk;
  }
  StepRange range = all;
  if (args.frames) {
    range = {args.frames->first, args.frames->second};
    if (range.first < all.first || range.end > all.end || range.first >= range.end) {
      std::fprintf(stderr, "keyframer-render: --frames %lld:%lld: the %s %lld to %lld (A < B <= %lld)\n",
                   static_cast<long long>(range.first), static_cast<long long>(range.end),
                   args.loops   ? "render has frames"
                   : anim.range ? "range has steps"
                                : "animation has steps",
                   static_cast<long long>(all.first), static_cast<long long>(all.end - 1),
                   static_cast<long long>(all.end));
      return kExitUsage;
    }
  } else if (args.part) {
    range = farm_range(all.size(), args.part->first, args.part->second);
    range = {all.first + range.first, all.first + range.end};
  }
  if (!args.video.empty() && !on_path("ffmpeg")) {
    std::fprintf(stderr,
                 "keyframer-render: --video needs ffmpeg on the PATH (Debian package ffmpeg); nothing rendered\n");
    return kExitUsage;
  }
  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  if (ec) {
    std::fprintf(stderr, "keyframer-render: %s: cannot create the folder: %s\n", args.out.c_str(),
                 ec.message().c_str());
    return kExitUsage;
  }

  ContextOptions options;
  options.validate = args.validate || validation_requested_by_environment();
  options.device = args.device;
  VulkanContext ctx(options);
  int status = kExitOk;
  {
    HeadlessRendering rendering(ctx, {static_cast<std::uint32_t>(args.width), static_cast<std::uint32_t>(args.height)});
    BatchOptions batch_options;
    batch_options.onion = args.onion;
    batch_options.trail_nodes = args.trails;
    batch_options.loops = args.loops;
    BatchRenderer batch(rendering.offscreen, anim, s, args.view, batch_options);
    Progress progress(range.size());
    const auto wanted = sheet_steps(range.first, range.end, 12);
    const std::set<std::int64_t> sheet_set(wanted.begin(), wanted.end());
    std::vector<SheetTile> tiles;
    FILE* video = nullptr;
    if (!args.video.empty()) {
      const std::string cmd = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgba -s " + std::to_string(args.width) +
                              "x" + std::to_string(args.height) + " -r 60 -i - -pix_fmt yuv420p '" + args.video + "'";
      video = ::popen(cmd.c_str(), "w");
      if (!video) throw std::runtime_error("cannot start ffmpeg");
    }
    BatchOutput out;
    out.dir = args.out;
    out.on_progress = [&](std::int64_t done, std::int64_t) { progress.update(done); };
    out.on_frame = [&](std::int64_t step, const RgbaImage& image) {
      if (!args.contact_sheet.empty() && sheet_set.count(step)) tiles.push_back({step, image});
      if (video) std::fwrite(image.pixels.data(), 1, image.pixels.size(), video);
    };
    render_range(batch, range, out);
    if (video && ::pclose(video) != 0) {
      std::fprintf(stderr, "keyframer-render: ffmpeg failed writing %s\n", args.video.c_str());
      status = kExitScript;
    }
    if (!args.contact_sheet.empty()) write_png(args.contact_sheet, make_contact_sheet(tiles, 4, 240));
    std::fprintf(stderr, "keyframer-render: wrote steps %lld to %lld into %s\n", static_cast<long long>(range.first),
                 static_cast<long long>(range.end - 1), args.out.c_str());
  }
  return report_validation(ctx, status);
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  return kf::run_main("keyframer-render", [&] { return run(args); });
}
