// keyframer-render ANIMATION_FILE --out DIR [--scene FILE.gltf|glb] [--size WxH] [--view EYE] [--frames A:B | --part
// I/N]
//   [--steps-per-segment S] [--interpolation linear|catmull_rom] [--onion] [--trail NODE]... [--loop N]
//   [--contact-sheet FILE.png] [--video FILE.mp4] [--manifest FILE.json]
// keyframer-render [ANIMATION_FILE] --verify MANIFEST.json [MANIFEST.json ...]
// Renders playback steps to DIR/frame_NNNNN.png (numbered by step; with --loop, by playback step); --verify
// re-renders a manifest's frames and lists every one that differs.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "engine/anim/motion.h"
#include "engine/anim/scene_frame.h"
#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "engine/io/child_process.h"
#include "engine/render/offscreen.h"
#include "engine/render/vk_check.h"
#include "engine/runtime/playback_clock.h"
#include "engine/scene/gltf_scene.h"
#include "tools/render/batch.h"
#include "tools/render/contact_sheet.h"
#include "tools/render/manifest.h"

namespace {

using namespace kf;

constexpr Program kProgram{
    "keyframer-render",
    "usage: keyframer-render ANIMATION_FILE --out DIR [--scene FILE.gltf|glb] [--size WxH] [--view sky|robot1|robot2]\n"
    "         [--frames A:B | --part I/N] [--steps-per-segment S] [--interpolation linear|catmull_rom]\n"
    "         [--onion] [--trail NODE]... [--loop N] [--manifest FILE.json]\n"
    "         [--contact-sheet FILE.png] [--video FILE.mp4] [--device auto|lavapipe|N] [--validate] [--print-steps]\n"
    "       keyframer-render [ANIMATION_FILE] --verify MANIFEST.json [MANIFEST.json ...]"};

struct Args {
  std::string animation, out, contact_sheet, video;
  DeviceChoice device;
  int width = 512, height = 512;
  std::string view = "sky";
  std::string scene;
  std::optional<std::pair<long long, long long>> frames, part;
  std::optional<int> steps_per_segment;
  std::optional<Interpolation> interpolation;
  bool validate = false, print_steps = false, onion = false;
  std::vector<std::string> trail_names;
  std::optional<int> loops;
  std::string manifest;
  std::vector<std::string> verify;  // manifests to check
};

long long to_int(const std::string& s, const std::string& what) {
  const auto v = parse_whole_number(s, std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max());
  if (!v) usage_error(what + ": '" + s + "' is not an integer");
  return *v;
}

std::pair<long long, long long> pair_of(const std::string& s, char sep, const std::string& what) {
  const auto p = s.find(sep);
  if (p == std::string::npos) usage_error(what + " " + s + ": expected two integers separated by '" + sep + "'");
  return {to_int(s.substr(0, p), what), to_int(s.substr(p + 1), what)};
}

Args parse(int argc, char** argv) {
  Args a;
  ArgCursor args(argc, argv);
  while (args.next()) {
    const std::string& arg = args.arg();
    const auto value = [&] { return args.value(); };
    if (arg == "--out") a.out = value();
    else if (arg == "--size") {
      const ImageSize size = args.image_size();
      a.width = size.width;
      a.height = size.height;
    } else if (arg == "--view") {
      a.view = value();
    } else if (arg == "--scene") {
      a.scene = value();
    } else if (arg == "--frames") a.frames = pair_of(value(), ':', "--frames");
    else if (arg == "--part") a.part = pair_of(value(), '/', "--part");
    else if (arg == "--steps-per-segment") {
      const long long s = to_int(value(), "--steps-per-segment");
      if (s < 1 || s > kMaxStepsPerSegment) usage_error("--steps-per-segment: must be from 1 to 1000000");
      a.steps_per_segment = static_cast<int>(s);
    } else if (arg == "--interpolation") {
      const std::string v = value();
      a.interpolation = interpolation_from_name(v);
      if (!a.interpolation) usage_error("--interpolation " + v + ": expected linear or catmull_rom");
    } else if (arg == "--onion") a.onion = true;
    else if (arg == "--trail") {
      a.trail_names.push_back(value());
    } else if (arg == "--loop") {
      const long long n = to_int(value(), "--loop");
      if (n < 1 || n > 1000000) usage_error("--loop: must be from 1 to 1000000");
      a.loops = static_cast<int>(n);
    } else if (arg == "--manifest") a.manifest = value();
    else if (arg == "--verify") {
      a.verify.push_back(value());
      while (const auto more = args.plain()) a.verify.push_back(*more);
    } else if (arg == "--contact-sheet") a.contact_sheet = value();
    else if (arg == "--video") a.video = value();
    else if (arg == "--device") a.device = args.device();
    else if (arg == "--validate") a.validate = true;
    else if (arg == "--print-steps") a.print_steps = true;
    else args.positional({&a.animation}, "one animation file");
  }
  if (!a.verify.empty()) {
    if (!a.out.empty() || !a.manifest.empty() || !a.video.empty() || !a.contact_sheet.empty() || a.frames || a.part) {
      usage_error("--verify takes only the manifests (and optionally the animation file, --device, --validate)");
    }
    return a;
  }
  if (a.animation.empty()) usage_error("no animation file");
  if (a.out.empty() && !a.print_steps) usage_error("--out DIR is required");
  if (a.frames && a.part) usage_error("--frames and --part cannot be combined");
  if (a.part && (a.part->second < 1 || a.part->first < 0 || a.part->first >= a.part->second)) {
    usage_error("--part I/N: need 0 <= I < N");
  }
  return a;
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

std::string api_version(std::uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

// The scene, the view and the trails' nodes that a command line or a manifest names; a usage error names what
// the scene lacks.
struct SceneChoice {
  Scene scene;
  View view = kSkyView;
  std::vector<std::size_t> trails;
};

SceneChoice choose(const std::string& scene_path, const std::string& view, const std::vector<std::string>& trails,
                   const std::string& where) {
  SceneChoice c{load_scene(scene_path), kSkyView, {}};
  const auto v = view_from_name(c.scene, view);
  if (!v) usage_error(where + "--view " + view + ": expected " + view_names(c.scene));
  c.view = *v;
  for (const std::string& t : trails) {
    const auto node = frame_index_of(c.scene, t);
    if (!node) {
      usage_error(where + "--trail " + t + ": not a node of the scene (" +
                  (c.scene.robots()               ? std::string("robot1, robot1_lower_left_leg, ...: docs/formats.md")
                   : c.scene.rbt_nodes.size() > 2 ? c.scene.rbt_nodes[2]->name() + ", ..."
                                                  : "none") +
                  ")");
    }
    c.trails.push_back(*node);
  }
  return c;
}

// What made the frames: the animation (path and hash), the options that change pixels, the device.
Manifest manifest_head(const Args& args, const std::string& scene, const Animation& anim, int s,
                       const VulkanContext& ctx) {
  Manifest m;
  if (!scene.empty()) m.scene = std::filesystem::absolute(scene).string();
  m.animation = std::filesystem::absolute(args.animation).string();
  m.animation_sha256 = sha256_hex(read_file(args.animation));
  m.width = args.width;
  m.height = args.height;
  m.view = args.view;
  m.steps_per_segment = s;
  m.interpolation = interpolation_file_name(anim.interpolation);
  m.onion = args.onion;
  m.trails = args.trail_names;
  m.loops = args.loops;
  m.device = ctx.device_name();
  m.driver_version = ctx.properties().driverVersion;
  m.vulkan_api = api_version(ctx.properties().apiVersion);
  return m;
}

// --verify: every manifest's frames rendered again and compared, hash by hash; each mismatch one line.
int verify(const Args& args) {
  ContextOptions options;
  options.validate = args.validate || validation_requested_by_environment();
  options.device = args.device;
  VulkanContext ctx(options);
  std::size_t checked = 0, mismatches = 0;
  for (const std::string& path : args.verify) {
    Manifest m;
    Animation anim;
    std::optional<SceneChoice> chosen;
    const std::string animation = args.animation.empty() ? "" : args.animation;
    try {
      m = read_manifest(path);
      chosen = choose(m.scene, m.view, m.trails, path + ": ");
      const std::string file = animation.empty() ? m.animation : animation;
      if (sha256_hex(read_file(file)) != m.animation_sha256) {
        std::printf("%s: the animation %s is not the one this manifest was made from (its SHA-256 differs)\n",
                    path.c_str(), file.c_str());
        ++mismatches;
        continue;
      }
      anim = read_animation_file(file, chosen->scene.node_names());
      anim.rest = frame_from_scene(chosen->scene.rbt_nodes);  // what a node without shown keys keeps
    } catch (const FileError& e) {
      std::fprintf(stderr, "keyframer-render: %s\n", e.what());
      return kExitScript;
    }
    const auto interpolation = interpolation_from_name(m.interpolation);
    if (!interpolation || m.width < 1 || m.height < 1 || m.width > kMaxImageSide || m.height > kMaxImageSide ||
        m.steps_per_segment < 1) {
      std::fprintf(stderr, "keyframer-render: %s: a broken manifest (size, view, S or interpolation)\n", path.c_str());
      return kExitScript;
    }
    anim.interpolation = *interpolation;
    BatchOptions batch_options;
    batch_options.onion = m.onion;
    batch_options.loops = m.loops;
    batch_options.trail_nodes = chosen->trails;
    batch_options.scene = &chosen->scene;
    if (m.device != ctx.device_name()) {
      std::printf("%s: note: made on %s, verified on %s\n", path.c_str(), m.device.c_str(), ctx.device_name().c_str());
    }
    HeadlessRendering rendering(ctx, {static_cast<std::uint32_t>(m.width), static_cast<std::uint32_t>(m.height)});
    BatchRenderer batch(rendering.offscreen, anim, m.steps_per_segment, chosen->view, batch_options);
    const StepRange frames = batch.frames();
    for (const ManifestFrame& f : m.frames) {
      ++checked;
      if (f.frame < frames.first || f.frame >= frames.end) {
        std::printf("%s: frame %lld: not a frame of this render (%lld to %lld)\n", path.c_str(),
                    static_cast<long long>(f.frame), static_cast<long long>(frames.first),
                    static_cast<long long>(frames.end - 1));
        ++mismatches;
        continue;
      }
      const RgbaImage image = batch.render_step(f.frame);
      const std::string pixels = pixels_sha256(image), png = sha256_hex(encode_png(image, PngEncoding::fast));
      if (pixels != f.pixels_sha256) {
        std::printf("%s: frame %lld (step %lld): pixels differ (manifest %.12s..., now %.12s...)\n", path.c_str(),
                    static_cast<long long>(f.frame), static_cast<long long>(f.step), f.pixels_sha256.c_str(),
                    pixels.c_str());
        ++mismatches;
      } else if (png != f.png_sha256) {
        std::printf("%s: frame %lld (step %lld): the same pixels, other PNG bytes (another libpng or zlib)\n",
                    path.c_str(), static_cast<long long>(f.frame), static_cast<long long>(f.step));
        ++mismatches;
      }
    }
  }
  std::printf("verified %zu frames of %zu manifests on %s: %zu mismatches\n", checked, args.verify.size(),
              ctx.device_name().c_str(), mismatches);
  return report_validation(ctx.validation_errors(), mismatches ? kExitScript : kExitOk);
}

int run(const Args& args) {
  if (!args.verify.empty()) return verify(args);
  const std::string scene_path = scene_for(args.animation, args.scene);
  SceneChoice chosen;
  Animation anim;
  try {
    chosen = choose(scene_path, args.view, args.trail_names, "");
    anim = read_animation_file(args.animation, chosen.scene.node_names());
    anim.rest = frame_from_scene(chosen.scene.rbt_nodes);  // what a node without shown keys keeps
  } catch (const FileError& e) {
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
    return kExitFailure;
  }
  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  if (ec) {
    std::fprintf(stderr, "keyframer-render: %s: cannot create the folder: %s\n", args.out.c_str(),
                 ec.message().c_str());
    return kExitFailure;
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
    batch_options.trail_nodes = chosen.trails;
    batch_options.loops = args.loops;
    batch_options.scene = &chosen.scene;
    BatchRenderer batch(rendering.offscreen, anim, s, chosen.view, batch_options);
    Progress progress(range.size());
    const auto wanted = sheet_steps(range.first, range.end, 12);
    const std::set<std::int64_t> sheet_set(wanted.begin(), wanted.end());
    std::vector<SheetTile> tiles;
    // ffmpeg started with an argument vector, no shell: the name is only a name ("file:" so that ffmpeg reads
    // no protocol or option into it either).
    std::unique_ptr<ChildProcess> video;
    bool video_open = false;
    if (!args.video.empty()) {
      video = std::make_unique<ChildProcess>(std::vector<std::string>{
          "ffmpeg", "-nostdin", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgba", "-s",
          std::to_string(args.width) + "x" + std::to_string(args.height), "-r", "60", "-i", "pipe:0",
          // 4:2:0 needs even sides: an odd one is padded by a pixel
          "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p", "file:" + args.video});
      video_open = true;
    }
    // --manifest: each frame's hashes, taken on the encoding threads as the PNGs are written.
    std::mutex manifest_mutex;
    std::vector<ManifestFrame> manifest_frames;
    BatchOutput out;
    out.dir = args.out;
    if (!args.manifest.empty()) {
      out.on_written = [&](std::int64_t frame, const RgbaImage& image, const std::string& png) {
        ManifestFrame f{frame, batch.timeline_step(frame), sha256_hex(png), pixels_sha256(image)};
        const std::lock_guard lock(manifest_mutex);
        manifest_frames.push_back(std::move(f));
      };
    }
    out.on_progress = [&](std::int64_t done, std::int64_t) { progress.update(done); };
    out.on_frame = [&](std::int64_t step, const RgbaImage& image) {
      if (!args.contact_sheet.empty() && sheet_set.count(step)) tiles.push_back({step, image});
      if (video_open) {
        video_open = video->write({reinterpret_cast<const char*>(image.pixels.data()), image.pixels.size()});
      }
    };
    // A render that fails part way ends ffmpeg and removes the video it had begun: no partial video is left.
    try {
      render_range(batch, range, out);
    } catch (...) {
      if (video) {
        video->terminate();
        std::error_code gone;
        std::filesystem::remove(args.video, gone);
      }
      throw;
    }
    if (video) {
      const std::string why = video->finish();
      if (!why.empty()) {
        std::error_code gone;
        std::filesystem::remove(args.video, gone);  // what ffmpeg could not finish is no video
        std::fprintf(stderr, "keyframer-render: %s: ffmpeg could not write the video: %s\n", args.video.c_str(),
                     why.c_str());
        status = kExitFailure;
      }
    }
    if (!args.contact_sheet.empty()) write_png(args.contact_sheet, make_contact_sheet(tiles, 4, 240));
    if (!args.manifest.empty()) {
      std::sort(manifest_frames.begin(), manifest_frames.end(),
                [](const ManifestFrame& a, const ManifestFrame& b) { return a.frame < b.frame; });
      Manifest m = manifest_head(args, scene_path, anim, s, ctx);
      m.frames = std::move(manifest_frames);
      write_manifest(args.manifest, m);
      std::fprintf(stderr, "keyframer-render: wrote the manifest of %zu frames to %s\n", m.frames.size(),
                   args.manifest.c_str());
    }
    std::fprintf(stderr, "keyframer-render: wrote steps %lld to %lld into %s\n", static_cast<long long>(range.first),
                 static_cast<long long>(range.end - 1), args.out.c_str());
  }
  return report_validation(ctx.validation_errors(), status);
}

}  // namespace

int main(int argc, char** argv) {
  return kf::run_main(kProgram, [&] { return run(parse(argc, argv)); });
}
