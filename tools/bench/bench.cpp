// keyframer-bench: the benchmark suite of BENCHMARKS.md (Google Benchmark). Vulkan benchmarks use the device
// that KEYFRAMER_BENCH_DEVICE names (default auto; the scripts force lavapipe through VK_DRIVER_FILES).
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <random>
#include <sstream>

#include "editor/editor.h"
#include "engine/anim/animation_file.h"
#include "engine/anim/scene_frame.h"
#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "engine/math/arcball.h"
#include "engine/mocap/key_reduction.h"
#include "engine/render/offscreen.h"
#include "engine/render/vk_check.h"
#include "engine/runtime/animation_snapshot.h"
#include "engine/runtime/sampler.h"
#include "engine/runtime/segment_timing.h"
#include "engine/scene/gltf_scene.h"
#include "engine/scene/robot_scene.h"
#include "tools/characters/characters.h"
#include "tools/render/batch.h"

namespace kf {
namespace {

Quat random_quat(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return glm::normalize(Quat(n(rng), n(rng), n(rng), n(rng)));
}

struct QuatPairs {
  std::vector<Quat> a, b;
  std::vector<double> alpha;
  explicit QuatPairs(std::size_t n) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t i = 0; i < n; ++i) {
      a.push_back(random_quat(rng));
      b.push_back(random_quat(rng));
      alpha.push_back(u(rng));
    }
  }
};
const QuatPairs& pairs() {
  static const QuatPairs p(4096);
  return p;
}

void BM_SlerpSeed(benchmark::State& state) {
  const auto& p = pairs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(slerp(p.a[i], p.b[i], p.alpha[i]));
    i = (i + 1) & 4095;
  }
}
BENCHMARK(BM_SlerpSeed);

void BM_SlerpGlm(benchmark::State& state) {
  const auto& p = pairs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(glm::slerp(p.a[i], p.b[i], p.alpha[i]));
    i = (i + 1) & 4095;
  }
}
BENCHMARK(BM_SlerpGlm);

std::vector<Frame> random_keyframes(std::size_t n) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-3, 3);
  std::vector<Frame> frames(n, Frame(kRbtNodeCount));
  for (auto& f : frames) {
    for (auto& r : f) r = RigTForm(Vec3(u(rng), u(rng), u(rng)), random_quat(rng));
  }
  return frames;
}

void BM_SampleFrame(benchmark::State& state) {
  const AnimationSnapshot snap(random_keyframes(static_cast<std::size_t>(state.range(0))));
  std::uint64_t x = 88172645463325252ull;  // xorshift: a pseudo-random t each iteration
  const double last = snap.last_t();
  Frame pose(snap.nodes());  // the caller's memory, sampled into every iteration
  for (auto _ : state) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    const double t = static_cast<double>(x >> 11) * (1.0 / 9007199254740992.0) * last;
    snap.sample(t, pose);
    benchmark::DoNotOptimize(pose.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_SampleFrame)->Arg(10)->Arg(1000)->Arg(100000);

// The same with keyframes at their own times and eases: a random playback step's t (a binary search over the
// cumulative steps), then the frame there.
SegmentTiming bench_timing(std::size_t n) {
  std::vector<KeyTiming> timing(n);
  // Every ease but hold (a held segment shows its first keyframe, which costs no blend).
  for (std::size_t i = 0; i < n; ++i) timing[i] = {static_cast<int>(1 + i % 97), kEases[i % 4]};
  return SegmentTiming(n, timing, 120);
}

// A pseudo-random playback step each iteration (xorshift), sampled into one pose.
void sample_random_steps(benchmark::State& state, const AnimationSnapshot& snap, const SegmentTiming& segments) {
  std::uint64_t x = 88172645463325252ull;
  const auto last = static_cast<std::uint64_t>(segments.last_step());
  Sampler sampler(snap, segments);
  Frame pose(snap.nodes());
  for (auto _ : state) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    sampler.sample_step(static_cast<std::int64_t>(x % (last + 1)), pose);
    benchmark::DoNotOptimize(pose.data());
    benchmark::ClobberMemory();
  }
}

void BM_SampleFrameTimed(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  sample_random_steps(state, AnimationSnapshot(random_keyframes(n)), bench_timing(n));
}
BENCHMARK(BM_SampleFrameTimed)->Arg(10)->Arg(100000);

// The same with every segment's ease a Bezier curve (issue 28's goal: within 1.2x of the named eases above): each
// step solves the curve's x for its a.
void BM_SampleFrameTimedBezier(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const AnimationSnapshot snap(random_keyframes(n));
  std::vector<KeyTiming> timing(n);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(0.0, 1.0), y(-0.5, 1.5);
  for (std::size_t i = 0; i < n; ++i) {
    timing[i] = {static_cast<int>(1 + i % 97), Ease::bezier, {x(rng), y(rng), x(rng), y(rng)}};
  }
  sample_random_steps(state, snap, SegmentTiming(n, timing, 120));
}
BENCHMARK(BM_SampleFrameTimedBezier)->Arg(10)->Arg(100000);

// The same timing played in order, step after step, as playback and batch renders sample it: what a step costs
// when the keyframes stream through the caches rather than come from a random place in memory.
void BM_SampleFrameTimedPlayback(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const AnimationSnapshot snap(random_keyframes(n));
  const SegmentTiming segments = bench_timing(n);
  const std::int64_t last = segments.last_step();
  std::int64_t k = 0;
  Sampler sampler(snap, segments);
  Frame pose(snap.nodes());
  for (auto _ : state) {
    sampler.sample_step(k, pose);
    benchmark::DoNotOptimize(pose.data());
    benchmark::ClobberMemory();
    k = k == last ? 0 : k + 1;
  }
}
BENCHMARK(BM_SampleFrameTimedPlayback)->Arg(10)->Arg(100000);

// One edit of a keyframe through the editor, as a person makes it: 'u' (the current keyframe takes the scene's
// pose) with the undo step it leaves. The undo step keeps what changed, so the cost must not grow with the list.
// An editor on a list of N random keyframes of the robots, read from a file of its own (removed at the end).
struct EditorOnList {
  std::string path;
  std::ostringstream quiet;  // the editor's messages, emptied now and then (they would pile up)
  std::unique_ptr<Editor> editor;
  EditorOnList(std::size_t n, const char* name) : path((std::filesystem::temp_directory_path() / name).string()) {
    Animation anim;
    anim.keyframes = keyframes_of(random_keyframes(n));
    write_animation_file(path, anim, make_robot_scene().node_names());
    EditorOptions options;
    options.animation_path = path;
    editor = std::make_unique<Editor>(options, quiet, nullptr);
    editor->load_animation();
  }
  ~EditorOnList() { std::filesystem::remove(path); }
};

void BM_EditKeyframe(benchmark::State& state) {
  EditorOnList on(static_cast<std::size_t>(state.range(0)), "keyframer_bench_edit.json");
  Editor& editor = *on.editor;
  for (int i = 0; i < 20; ++i) editor.key({">", false, false});  // a keyframe inside the list
  long long presses = 0;
  for (auto _ : state) {
    editor.key({"u", false, false});
    if (++presses % 4096 == 0) on.quiet.str("");
  }
  state.counters["keyframes"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_EditKeyframe)->Arg(10)->Arg(10000);

// K on a list of N keyframes (issue 35): from keyframe 4, `.` puts the playhead one step into the segment, `K` keys
// every node there (a new keyframe that splits the segment: checked each time), `ctrl+z` takes it back (the playhead
// back on keyframe 4): three presses an iteration. The edit and its undo splice the list and the timing table, so
// the cost should not grow with N. (Until 2026-12-24 the iteration also pressed `,`, which left the playhead on
// keyframe 4's step, so every `K` after the first keyed that keyframe instead of splitting: see BENCHMARKS.md.)
void BM_KeySplit(benchmark::State& state) {
  EditorOnList on(static_cast<std::size_t>(state.range(0)), "keyframer_bench_key.json");
  Editor& editor = *on.editor;
  for (int i = 0; i < 3; ++i) editor.key({">", false, false});
  const std::size_t size = editor.keyframes().size();
  long long presses = 0;
  for (auto _ : state) {
    editor.key({".", false, false});
    editor.key({"K", false, false});
    if (editor.keyframes().size() != size + 1) {
      state.SkipWithError(("K made no new keyframe: " + on.quiet.str()).c_str());
      break;
    }
    editor.key({"z", true, false});
    if (++presses % 1024 == 0) on.quiet.str("");
  }
  if (editor.keyframes().size() != size) state.SkipWithError("K and its undo changed the list's size");
  state.counters["keyframes"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_KeySplit)->Arg(10)->Arg(10000);

// An edit of the course and its undo alone (an iteration: the key, `ctrl+z`) from keyframe 4: `u` (it overwrites
// the keyframe: flat in N) and `n` (it inserts one after it, moving the keyframes after it: the course's edit that
// grows with the list, against which K's and the dope sheet's are read).
void key_and_undo(benchmark::State& state, const char* key) {
  EditorOnList on(static_cast<std::size_t>(state.range(0)), "keyframer_bench_key_only.json");
  Editor& editor = *on.editor;
  for (int i = 0; i < 3; ++i) editor.key({">", false, false});
  const std::size_t size = editor.keyframes().size();
  long long presses = 0;
  const std::size_t made = std::string_view(key) == "u" ? size : size + 1;
  for (auto _ : state) {
    editor.key({key, false, false});
    if (editor.keyframes().size() != made) {
      state.SkipWithError(("the edit did not change the list as it should: " + on.quiet.str()).c_str());
      break;
    }
    editor.key({"z", true, false});
    if (++presses % 1024 == 0) on.quiet.str("");
  }
  if (editor.keyframes().size() != size) state.SkipWithError("the edit and its undo changed the list's size");
  state.counters["keyframes"] = static_cast<double>(state.range(0));
}
// A key dragged in the dope sheet and the drag undone (an iteration: the press on robot1's diamond in keyframe 3,
// a move of 20 pixels, the release that moves the key into a new keyframe, `ctrl+z`), on a 512 x 512 window.
void BM_DopeSheetDrag(benchmark::State& state) {
  EditorOnList on(static_cast<std::size_t>(state.range(0)), "keyframer_bench_dope.json");
  Editor& editor = *on.editor;
  editor.resize(512, 512);
  editor.key({"r", false, false});
  const DopeSheetLayout layout = editor.dope_sheet_layout();
  const std::size_t row = 1;  // robot1 (row 0 is the sky)
  const int x = static_cast<int>(std::lround(layout.x_of_step(editor.timing().keyframe_step(3))));
  const int y = static_cast<int>(std::lround(layout.row_middle(row)));
  const std::size_t size = editor.keyframes().size();
  long long drags = 0;
  for (auto _ : state) {
    editor.mouse_down(MouseButton::left, x, y, false);
    editor.mouse_move(x + 20, y);
    editor.mouse_up(MouseButton::left, x + 20, y);
    if (editor.keyframes().size() != size + 1) {
      state.SkipWithError("the drag made no new keyframe");
      break;
    }
    editor.key({"z", true, false});
    if (++drags % 1024 == 0) on.quiet.str("");
  }
  if (editor.keyframes().size() != size) state.SkipWithError("the drag and its undo changed the list's size");
  state.counters["keyframes"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_DopeSheetDrag)->Arg(10)->Arg(10000);

void BM_UpdateAndUndo(benchmark::State& state) { key_and_undo(state, "u"); }
BENCHMARK(BM_UpdateAndUndo)->Arg(10)->Arg(10000);
void BM_InsertAndUndo(benchmark::State& state) { key_and_undo(state, "n"); }
BENCHMARK(BM_InsertAndUndo)->Arg(10)->Arg(10000);

// ---- Vulkan ----

VulkanContext& context() {
  static std::unique_ptr<VulkanContext> ctx = [] {
    ContextOptions o;
    const char* d = std::getenv("KEYFRAMER_BENCH_DEVICE");
    const auto choice = parse_device_choice(d ? d : "auto");
    if (!choice)
      throw std::runtime_error(std::string("KEYFRAMER_BENCH_DEVICE=") + d + ": expected auto, lavapipe or N");
    o.device = *choice;
    return std::make_unique<VulkanContext>(o);
  }();
  return *ctx;
}

// A frame of the crowd: its draw list collected and recorded; with `draw`, also submitted and waited for (the
// GPU check's "2,000 robots recorded and drawn within a 60 Hz frame", at 1920 x 1080).
void crowd_frames(benchmark::State& state, VkExtent2D extent, bool draw) {
  HeadlessRendering rendering(context(), extent);
  const auto root = make_robot_crowd(static_cast<int>(state.range(0)));
  std::vector<DrawItem> items;
  for (auto _ : state) {
    collect_draw_list(root, items);
    FrameDesc desc;
    desc.items = &items;
    desc.view = rigtform_to_matrix(inv(RigTForm(Vec3(0, 2, 8))));
    VkCommandBuffer cmd = rendering.submitter.begin();
    rendering.renderer.record_colour_pass(cmd, rendering.offscreen.target(), desc);
    if (draw) {
      rendering.submitter.submit();
      rendering.submitter.wait();
    } else {
      VK_CHECK(vkEndCommandBuffer(cmd));  // recording only: begun and ended, never submitted
    }
  }
  state.counters["robots"] = static_cast<double>(state.range(0));
  // What the last frame drew: instanced draws, shapes drawn and shapes culled (outside the view frustum).
  const Renderer::PassStats& drawn = rendering.renderer.last_pass_stats();
  state.counters["draws"] = drawn.draws;
  state.counters["shapes"] = drawn.instances;
  state.counters["culled"] = drawn.culled;
  state.counters["ns_per_robot"] =
      benchmark::Counter(static_cast<double>(state.range(0)) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_RecordFrame(benchmark::State& state) { crowd_frames(state, {256, 256}, false); }
BENCHMARK(BM_RecordFrame)->Arg(2)->Arg(200)->Arg(2000);

// Real time, and the whole process's CPU time (lavapipe's rasterizer threads included), which varies less than
// real time on a shared machine.
void BM_DrawCrowdFrame(benchmark::State& state) { crowd_frames(state, {1920, 1080}, true); }
BENCHMARK(BM_DrawCrowdFrame)->Arg(2000)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

void BM_HeadlessFrame(benchmark::State& state) {
  const auto side = static_cast<std::uint32_t>(state.range(0));
  HeadlessRendering rendering(context(), {side, side});
  OffscreenRenderer& renderer = rendering.offscreen;
  Scene scene = make_robot_scene();
  const auto items = collect_draw_list(scene.root);
  FrameDesc desc;
  desc.items = &items;
  desc.view = rigtform_to_matrix(inv(scene.sky->rbt()));
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(desc));
}
BENCHMARK(BM_HeadlessFrame)->Arg(500)->Unit(benchmark::kMillisecond);

// Where BM_HeadlessFrame's time goes (BENCHMARKS.md): the same 500 x 500 render and read-back with part of the
// default scene. 0: no draws (clear, copy, read-back); 1: the ground alone; 2: the 10 cubes; 3: the 10 spheres;
// 4: every draw with solid shading ('f').
void BM_HeadlessFrameParts(benchmark::State& state) {
  const auto side = static_cast<std::uint32_t>(state.range(0));
  const auto part = state.range(1);
  HeadlessRendering rendering(context(), {side, side});
  OffscreenRenderer& renderer = rendering.offscreen;
  Scene scene = make_robot_scene();
  std::vector<DrawItem> items;
  for (const DrawItem& item : collect_draw_list(scene.root)) {
    const bool keep = (part == 1 && item.shape == ShapeKind::ground) || (part == 2 && item.shape == ShapeKind::cube) ||
                      (part == 3 && item.shape == ShapeKind::sphere) || part == 4;
    if (keep) items.push_back(item);
  }
  FrameDesc desc;
  desc.items = &items;
  desc.solid = part == 4;
  desc.view = rigtform_to_matrix(inv(scene.sky->rbt()));
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(desc));
  state.counters["draws"] = static_cast<double>(items.size());
}
BENCHMARK(BM_HeadlessFrameParts)
    ->ArgsProduct({{500}, {0, 1, 2, 3, 4}})
    ->ArgNames({"side", "part"})
    ->Unit(benchmark::kMillisecond);

// ---- files ----

std::string temp_file(const char* name) { return (std::filesystem::temp_directory_path() / name).string(); }

void BM_SaveAnimation(benchmark::State& state) {
  Animation anim;
  anim.keyframes = keyframes_of(random_keyframes(static_cast<std::size_t>(state.range(0))));
  const auto names = make_robot_scene().node_names();
  const std::string path = temp_file("keyframer_bench_save.json");
  for (auto _ : state) write_animation_file(path, anim, names);
  std::filesystem::remove(path);
}
BENCHMARK(BM_SaveAnimation)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_LoadAnimation(benchmark::State& state) {
  Animation anim;
  anim.keyframes = keyframes_of(random_keyframes(static_cast<std::size_t>(state.range(0))));
  const auto names = make_robot_scene().node_names();
  const std::string path = temp_file("keyframer_bench_load.json");
  write_animation_file(path, anim, names);
  for (auto _ : state) benchmark::DoNotOptimize(read_animation_file(path, names));
  std::filesystem::remove(path);
}
BENCHMARK(BM_LoadAnimation)->Arg(10000)->Unit(benchmark::kMillisecond);

// ---- scenes of your own ----

// The scenes compared: 0 the robots (22 nodes), 1 the mannequin (16 joints, 3,000 triangles), 2 a generated rig of
// 100 joints and 51,200 triangles (16 faces around, 15 rings a joint).
const Scene& bench_scene(int which) {
  static const Scene robots = make_robot_scene();
  static const Scene mannequin = parse_gltf_scene(mannequin_glb(), "mannequin.glb");
  static const Scene rig = parse_gltf_scene(generated_rig_glb(100, 16, 15), "rig100.glb");
  return which == 0 ? robots : which == 1 ? mannequin : rig;
}

// Six keyframes, each turning every node from its rest by up to about 20 degrees (the same each run).
Animation bench_animation(const Scene& scene) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 0.2);
  const Frame rest = frame_from_scene(scene.rbt_nodes);
  Animation anim;
  for (int k = 0; k < 6; ++k) {
    Frame f = rest;
    for (std::size_t i = 2; i < f.size(); ++i)
      f[i].r = glm::normalize(f[i].r * glm::normalize(Quat(1.0, n(rng), n(rng), n(rng))));
    anim.keyframes.push_back(f);
  }
  return anim;
}

std::size_t triangles_of(const Scene& scene) {
  if (!scene.meshes) return 0;
  std::size_t t = 0;
  for (const MeshPrimitive& p : scene.meshes->primitives) t += p.indices.size() / 3;
  return t;
}

// A batch frame (keyframer-render's, 500 x 500, read back) of each scene, stepping through its playback.
void BM_BatchFrameScene(benchmark::State& state) {
  const Scene& scene = bench_scene(static_cast<int>(state.range(0)));
  const Animation anim = bench_animation(scene);
  HeadlessRendering rendering(context(), {500, 500});
  BatchOptions options;
  options.scene = &scene;
  BatchRenderer batch(rendering.offscreen, anim, 60, kSkyView, options);
  const std::int64_t total = batch.total_steps();
  std::int64_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(batch.render_step(k));
    k = (k + 1) % total;
  }
  state.counters["nodes"] = static_cast<double>(scene.rbt_nodes.size());
  state.counters["triangles"] = static_cast<double>(triangles_of(scene));
}
BENCHMARK(BM_BatchFrameScene)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Reading a 10 MB GLB as a scene (tinygltf, then our checks and vertex layout): a generated rig of 100 joints and
// 262,400 triangles.
void BM_LoadScene(benchmark::State& state) {
  const std::string path = temp_file("keyframer_bench_rig.glb");
  const std::string bytes = generated_rig_glb(100, 32, 40);
  write_file_atomically(path, bytes);
  for (auto _ : state) benchmark::DoNotOptimize(read_gltf_scene(path));
  state.counters["MB"] = static_cast<double>(bytes.size()) / 1e6;
  std::filesystem::remove(path);
}
BENCHMARK(BM_LoadScene)->Unit(benchmark::kMillisecond);

// A part dragged with the mouse, as a person poses (issue 38, item 2: "picking a joint's dot and dragging it as fast as
// on the robots"): 0 robot1's lower right arm on the robots (picked through the id pass, here a renderer that
// answers that part's id), 1 a joint in the middle of a generated 160-joint rig of 49,920 triangles
// (keyframer-mannequin --rig 160 12 12, the big rig of window_frame.sh) with its bones shown, picked by its dot. An
// iteration is one mouse move of the drag (the arcball turns the part) and the frame's draw list (frame_desc: the
// world matrices, the skin's joint matrices, the bones): the window's work for a frame of the drag, without
// drawing it (lavapipe's, measured by window_frame.sh).
class PickingRenderer final : public FrameRenderer {
 public:
  explicit PickingRenderer(std::uint32_t id) : id_(id) {}
  RgbaImage render(const FrameDesc&) override { return {}; }
  std::uint32_t pick(const FrameDesc&, int, int) override { return id_; }
  void resize(int width, int height) override { size_ = {width, height}; }
  ImageSize size() const override { return size_; }
  ImageSize max_size() const override { return {16384, 16384}; }

 private:
  std::uint32_t id_;
  ImageSize size_{512, 512};
};

void BM_DragFrame(benchmark::State& state) {
  const bool rig = state.range(0) == 1;
  const std::string scene_path = temp_file("keyframer_bench_drag_rig.glb");
  const std::string anim_path = temp_file("keyframer_bench_drag.json");
  std::filesystem::remove(anim_path);  // a new animation: the scene at rest
  std::uint32_t arm = 0;
  const Scene robots = make_robot_scene();
  std::vector<DrawItem> items = collect_draw_list(robots.root);
  for (const DrawItem& item : items) {
    if (item.owner && item.owner->name() == "robot1_lower_right_arm") arm = item.pick_id;
  }
  EditorOptions options;
  options.animation_path = anim_path;
  if (rig) {
    write_file_atomically(scene_path, generated_rig_glb(160, 12, 12));
    options.scene_path = scene_path;
  }
  PickingRenderer renderer(rig ? 0 : arm);
  std::ostringstream quiet;
  Editor editor(options, quiet, &renderer);
  int x = 300, y = 250;
  if (rig) {
    editor.key({"b", false, false});
    // The middle joint's dot on screen, where a press picks it without the id pass.
    const Scene& s = editor.scene();
    const std::size_t joint = s.rbt_nodes.size() / 2;
    const Vec3 at = inv(world_placement(s, 0).rigid).apply_to_point(world_placement(s, joint).rigid.t);
    const auto dot = eye_to_screen(at, frustum_fovy_degrees(512, 512), 512, 512);
    if (!dot) {
      state.SkipWithError("the rig's middle joint is not on screen");
      return;
    }
    x = static_cast<int>(std::lround(dot->x));
    y = 511 - static_cast<int>(std::lround(dot->y));
  }
  editor.key({"p", false, false});
  editor.mouse_down(MouseButton::left, x, y, false);
  editor.mouse_up(MouseButton::left, x, y);
  if (quiet.str().find("picked nothing") != std::string::npos || quiet.str().find("picked") == std::string::npos) {
    state.SkipWithError(("nothing picked: " + quiet.str()).c_str());
    return;
  }
  editor.mouse_down(MouseButton::left, x, y, false);
  int dx = 0;
  for (auto _ : state) {
    dx = dx == 20 ? -20 : dx + 1;  // to and fro across 40 pixels
    editor.mouse_move(x + dx, y);
    const FrameDesc desc = editor.frame_desc();
    benchmark::DoNotOptimize(desc.items);
  }
  editor.mouse_up(MouseButton::left, x + dx, y);
  state.counters["nodes"] = static_cast<double>(editor.scene().rbt_nodes.size());
  std::filesystem::remove(scene_path);
  std::filesystem::remove(anim_path);
}
BENCHMARK(BM_DragFrame)->Arg(0)->Arg(1);

// Sampling in playback order plus every joint's matrix, as a frame of a scene needs them: the robots' 22 nodes
// (their world matrices) against the generated rig's 100 joints (world x inverse bind, the skinning matrices).
void BM_SampleRigJoints(benchmark::State& state) {
  const bool rig = state.range(0) == 100;
  const Scene& scene = bench_scene(rig ? 2 : 0);
  const Animation anim = bench_animation(scene);
  const AnimationSnapshot snap(anim.keyframes);
  const SegmentTiming timing(anim.keyframes.size(), {}, 60);
  Sampler sampler(snap, timing);
  Frame pose(snap.nodes());
  std::vector<WorldPlacement> placements;
  std::vector<glm::mat4> joints;
  const std::int64_t last = timing.last_step();
  std::int64_t k = 0;
  for (auto _ : state) {
    sampler.sample_step(k, pose);
    world_placements(scene, pose, placements);
    joints.clear();
    if (rig) {
      const MeshSkin& skin = scene.meshes->skins[0];
      for (std::size_t j = 0; j < skin.joints.size(); ++j)
        joints.emplace_back(placements[skin.joints[j]].matrix * skin.inverse_bind[j]);
    } else {
      for (const WorldPlacement& p : placements) joints.emplace_back(p.matrix);
    }
    benchmark::DoNotOptimize(joints.data());
    benchmark::ClobberMemory();
    k = k == last ? 0 : k + 1;
  }
  state.counters["joints"] = static_cast<double>(rig ? scene.meshes->skins[0].joints.size() : scene.rbt_nodes.size());
  state.counters["ns_per_joint"] =
      benchmark::Counter(state.counters["joints"] * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SampleRigJoints)->Arg(22)->Arg(100);

// The same work as a game runtime does it, through the one Sampler and LocalToWorld (engine/runtime/sampler.h):
// each segment's slerp set-up kept while playback is in it, the poses four nodes a lane, world matrices written
// once in floats; playback order. Issue 29's goal: per joint at most 0.47x BM_SampleFrameTimedPlayback/10's per
// node (22 nodes, local poses only); issue 35's: the one sampler within 1.1x of what RigSampler cost.
void sample_rig(benchmark::State& state, Vectors vectors) {
  const bool rig = state.range(0) == 100;
  const Scene& scene = bench_scene(rig ? 2 : 0);
  const Animation anim = bench_animation(scene);
  const AnimationSnapshot snap(anim.keyframes);
  const SegmentTiming timing(anim.keyframes.size(), {}, 60);
  Sampler sampler(snap, timing, vectors);
  LocalToWorld worlds(rig_of(scene), vectors);
  Frame pose(snap.nodes());
  std::vector<glm::mat4> world(snap.nodes());
  const std::int64_t last = timing.last_step();
  std::int64_t k = 0;
  for (auto _ : state) {
    sampler.sample_step(k, pose);
    worlds.run(pose, world, &sampler);
    benchmark::DoNotOptimize(world.data());
    benchmark::ClobberMemory();
    k = k == last ? 0 : k + 1;
  }
  state.counters["joints"] = static_cast<double>(scene.rbt_nodes.size());
  state.counters["ns_per_joint"] =
      benchmark::Counter(static_cast<double>(scene.rbt_nodes.size()) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
void BM_SampleRig(benchmark::State& state) { sample_rig(state, Vectors::best); }
BENCHMARK(BM_SampleRig)->Arg(22)->Arg(100);
// The same with the loops a processor without AVX2 runs (SSE2), on this one.
void BM_SampleRigBaseline(benchmark::State& state) { sample_rig(state, Vectors::baseline); }
BENCHMARK(BM_SampleRigBaseline)->Arg(22)->Arg(100);

// ---- keys of one node at a time ----

// 200 nodes, 10,000 keyframes at S = 10: every node keyed in every keyframe (Arg 0), or each in about 10% of them,
// at random (Arg 1; keyframe j also keys node j mod 200, so every keyframe holds a key).
constexpr std::size_t kChannelNodes = 200, kChannelKeyframes = 10000;

Animation channel_animation(bool sparse) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  Animation anim;
  anim.steps_per_segment = 10;
  for (std::size_t j = 0; j < kChannelKeyframes; ++j) {
    Frame f;
    for (std::size_t node = 0; node < kChannelNodes; ++node) {
      const bool keyed = !sparse || node == j % kChannelNodes || u(rng) < 0.1;
      f.push_back(keyed ? RigTForm(Vec3(u(rng), u(rng), u(rng)), random_quat(rng)) : kNoKey);
    }
    anim.keyframes.push_back(std::move(f));
  }
  anim.rest.assign(kChannelNodes, RigTForm());
  return anim;
}

std::vector<std::string> channel_names() {
  std::vector<std::string> names;
  for (std::size_t node = 0; node < kChannelNodes; ++node) {
    std::string name = "n";
    name += std::to_string(node);  // appended: GCC 12 warns falsely (-Wrestrict) on "n" + std::to_string
    names.push_back(std::move(name));
  }
  return names;
}

// Every step in playback order (wrapping at the end), one pose a step; items are joints. The keyframe memory is
// reported as counters: the list's bytes and the keys it holds.
void BM_ChannelsPlayback(benchmark::State& state) {
  const Animation anim = channel_animation(state.range(0) != 0);
  const SegmentTiming timing(anim.keyframes.size(), anim.timing, 10);
  const AnimationSnapshot snap(anim.keyframes, anim.interpolation, timing, anim.rest);
  Sampler sampler(snap, timing);
  Frame pose(kChannelNodes);
  std::int64_t k = 0;
  for (auto _ : state) {
    sampler.sample_step(k, pose);
    benchmark::DoNotOptimize(pose.data());
    benchmark::ClobberMemory();
    k = k == timing.last_step() ? 0 : k + 1;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kChannelNodes));
  std::size_t keys = 0;
  for (const Keyframe& f : anim.keyframes) keys += f.key_count();
  state.counters["keys"] = static_cast<double>(keys);
}
BENCHMARK(BM_ChannelsPlayback)->Arg(0)->Arg(1);

// The heap memory in use (glibc's count of what is allocated, small blocks and mapped ones), not the code's own
// accounting.
double heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd);
}

// What the list and its playback snapshot hold in memory once a file of it is open, as the editor holds them: the
// file read into a KeyframeList, then the snapshot playback samples. Measured by the heap in use before and after
// each (counters in bytes); an iteration is a load.
void BM_ChannelsMemory(benchmark::State& state) {
  const auto names = channel_names();
  const std::string path = temp_file("keyframer_bench_channels_memory.json");
  write_animation_file(path, channel_animation(state.range(0) != 0), names);
  double list_bytes = 0, snapshot_bytes = 0;
  for (auto _ : state) {
    const double before = heap_in_use();
    KeyframeList list;
    {
      Animation anim = read_animation_file(path, names);
      list.swap_all(anim.keyframes, anim.timing);
    }
    const double with_list = heap_in_use();
    const SegmentTiming timing(list.size(), list.timing(), 10);
    const AnimationSnapshot snap(list.frames(), Interpolation::linear, timing, Frame(kChannelNodes));
    list_bytes = with_list - before;
    snapshot_bytes = heap_in_use() - with_list;
    benchmark::DoNotOptimize(snap.nodes());
  }
  state.counters["list_bytes"] = list_bytes;
  state.counters["snapshot_bytes"] = snapshot_bytes;
  std::filesystem::remove(path);
}
BENCHMARK(BM_ChannelsMemory)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_ChannelsSave(benchmark::State& state) {
  const Animation anim = channel_animation(state.range(0) != 0);
  const auto names = channel_names();
  const std::string path = temp_file("keyframer_bench_channels_save.json");
  for (auto _ : state) write_animation_file(path, anim, names);
  state.counters["file_bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}
BENCHMARK(BM_ChannelsSave)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_ChannelsLoad(benchmark::State& state) {
  const Animation anim = channel_animation(state.range(0) != 0);
  const auto names = channel_names();
  const std::string path = temp_file("keyframer_bench_channels_load.json");
  write_animation_file(path, anim, names);
  for (auto _ : state) benchmark::DoNotOptimize(read_animation_file(path, names));
  std::filesystem::remove(path);
}
BENCHMARK(BM_ChannelsLoad)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Key reduction of motion capture (issue 37): one channel of N per-step keys (a 1.1 s cycle turning up to 40 degrees
// and sliding a hundredth of a unit, with capture noise of 0.1 degrees), reduced at the mannequin's default
// tolerance (0.5 degrees, 0.00128 units). 1, 2 and 4 minutes at 60 steps a second: the cost should grow linearly.
void BM_ReduceKeys(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, glm::radians(0.1));
  std::vector<RigTForm> keys;
  keys.reserve(n);
  const Vec3 axis = glm::normalize(Vec3(1, 2, 3));
  for (std::size_t k = 0; k < n; ++k) {
    const double phase = 2.0 * M_PI * static_cast<double>(k) / 66.0;
    keys.emplace_back(Vec3(0.01 * std::sin(phase), 0, 0),
                      glm::angleAxis(glm::radians(40.0) * std::sin(phase) + noise(rng), axis));
  }
  const KeyTolerance tolerance{glm::radians(0.5), 0.00128};
  std::size_t kept = 0;
  for (auto _ : state) {
    kept = reduce_keys(keys, tolerance).size();
    benchmark::DoNotOptimize(kept);
  }
  state.counters["kept"] = static_cast<double>(kept);
  state.counters["ns_per_step"] = benchmark::Counter(
      static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ReduceKeys)->Arg(3600)->Arg(7200)->Arg(14400)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace kf

int main(int argc, char** argv) {
  static constexpr kf::Program kProgram{
      "keyframer-bench",
      "usage: keyframer-bench [--benchmark_filter=REGEX] [--benchmark_min_time=SECONDS] "
      "[--benchmark_repetitions=N] [any other --benchmark_ option of Google Benchmark]"};
  for (int i = 1; i < argc; ++i) {  // before Google Benchmark, which would print its own help
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") return kf::run_main(kProgram, []() -> int { throw kf::HelpAsked(); });
  }
  benchmark::Initialize(&argc, argv);
  return kf::run_main(kProgram, [&] {
    // What Google Benchmark did not take is a wrong command line, as in every Keyframer program.
    kf::ArgCursor args(argc, argv);
    while (args.next()) args.is_option() ? args.unknown_option() : kf::usage_error("unexpected argument " + args.arg());
    // Which device the Vulkan benchmarks ran on, in the report's header (BENCHMARKS.md names it).
    try {
      benchmark::AddCustomContext("vulkan_device", kf::context().properties().deviceName);
    } catch (const std::exception& e) {
      benchmark::AddCustomContext("vulkan_device", std::string("none: ") + e.what());
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return kf::kExitOk;
  });
}
