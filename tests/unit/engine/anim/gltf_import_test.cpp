// glTF in (engine/anim/gltf_import.h): files written by the tests (JSON with base64 buffers, GLB, an external
// buffer), each channel kind, the time rules, the round trip of every sample through keyframer-gltf, and every
// kind of bad input as one line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/anim/gltf_import.h"
#include "engine/anim/scene_frame.h"
#include "engine/runtime/animation_snapshot.h"
#include "engine/runtime/playback_clock.h"
#include "engine/runtime/sampler.h"
#include "engine/scene/robot_scene.h"
#include "test_util.h"
#include "tools/diff/anim_diff.h"
#include "tools/gltf/gltf_builder.h"
#include "tools/gltf/gltf_export.h"

namespace kf {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<std::string>& names() {
  static const std::vector<std::string> n = make_robot_scene().node_names();
  return n;
}
std::size_t index_of(const std::string& name) {
  return static_cast<std::size_t>(std::find(names().begin(), names().end(), name) - names().begin());
}

GltfImport import(const std::string& bytes, GltfImportOptions options = {}, const std::string& path = "test.gltf") {
  return import_gltf(bytes, path, names(), options);
}

// What playback shows at step k of an imported animation.
// An import played as the editor plays it: each node from its own keys (a node keyed nowhere keeps the rest).
struct Played {
  SegmentTiming timing;
  AnimationSnapshot snap;
  explicit Played(const Animation& a)
      : timing(a.keyframes.size(), a.timing, a.steps_per_segment.value_or(PlaybackClock::kDefaultStepsPerSegment)),
        snap(a.keyframes, a.interpolation, timing, frame_from_scene(make_robot_scene().rbt_nodes)) {}
  Frame at(std::int64_t k) const { return frame_at_step(snap, timing, k); }
};

TEST(GltfImport, LinearKeysOnWholeStepsBecomeKeyframesWithTheirSteps) {
  GltfBuilder b;
  const int r1 = b.node("robot1");
  b.channel(r1, "translation", {0.0f, 0.5f, 1.5f}, {0, 1, 0, 3, 1, 0, 3, 4, 0});  // steps 0, 30, 90
  const GltfImport im = import(b.gltf());
  EXPECT_TRUE(im.exact);
  const Animation& a = im.animation;
  ASSERT_EQ(a.keyframes.size(), 5u);  // -1, 0, 1, 2, n
  EXPECT_EQ(im.steps, 90);
  const Played p(a);
  EXPECT_EQ(p.timing.keyframe_step(1), 30);
  EXPECT_EQ(p.timing.last_step(), 90);
  EXPECT_DOUBLE_EQ(p.at(15)[index_of("robot1")].t.x, 1.5);  // halfway through the first segment
  EXPECT_DOUBLE_EQ(p.at(60)[index_of("robot1")].t.y, 2.5);  // halfway from y = 1 to 4
  // Keyframes -1 and n repeat the first and the last.
  EXPECT_EQ(a.keyframes.front()[index_of("robot1")].t, a.keyframes[1][index_of("robot1")].t);
  EXPECT_EQ(a.keyframes.back()[index_of("robot1")].t, a.keyframes[3][index_of("robot1")].t);
  // Nodes no channel animates keep the scene's rest pose.
  const Frame rest = frame_from_scene(make_robot_scene().rbt_nodes);
  EXPECT_EQ(a.keyframes[2][index_of("robot2_head")].t, rest[index_of("robot2_head")].t);
  EXPECT_EQ(a.keyframes[2][index_of("sky")].t, rest[index_of("sky")].t);
}

// A node no channel animates takes its T and R from the file, whether written as translation and rotation or as a
// `matrix` (issue: Cesium Man's Z-up root, a matrix, came in as the identity and the figure lay on its back).
TEST(GltfImport, AnUnanimatedNodeWithAMatrixKeepsItsDecomposedTR) {
  GltfBuilder b;
  const int r1 = b.node("robot1");
  b.channel(r1, "translation", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0});
  const double s = std::sqrt(0.5);
  // A quarter turn about x, then (1, 2, 3): column-major as glTF writes it.
  (void)b.node("robot2", {{"matrix", {1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 1, 2, 3, 1}}});
  const GltfImport im = import(b.gltf());
  const RigTForm got = im.animation.keyframes[1][index_of("robot2")];
  EXPECT_LT(test::max_abs(got.t, Vec3(1, 2, 3)), 1e-12);
  EXPECT_LT(test::quat_distance_up_to_sign(got.r, Quat(s, s, 0, 0)), 1e-12);
}

TEST(GltfImport, ChannelsOfDifferentLengthsShareOneClockFromZero) {
  GltfBuilder b;
  const int r1 = b.node("robot1"), arm = b.node("robot2_upper_left_arm");
  b.channel(r1, "translation", {0.5f, 1.0f}, {0, 0, 0, 6, 0, 0});  // starts at step 30: held before
  const float h = std::sqrt(0.5f);
  b.channel(arm, "rotation", {0.0f, 0.25f, 1.0f}, {0, 0, 0, 1, 0, 0, h, h, 0, 0, 1, 0});  // z by 0, 90, 180 degrees
  const GltfImport im = import(b.gltf());
  EXPECT_TRUE(im.exact);
  const Played p(im.animation);
  EXPECT_EQ(im.animation.keyframes.size(), 4u + 2u);  // steps 0, 15, 30, 60
  // Each node keeps its own key times: robot1 has no key at step 15, the arm none at step 30 (nulls there).
  const std::vector<Keyframe>& keys = im.animation.keyframes;
  EXPECT_FALSE(is_key(keys[2][index_of("robot1")]));
  EXPECT_TRUE(is_key(keys[2][index_of("robot2_upper_left_arm")]));
  EXPECT_TRUE(is_key(keys[3][index_of("robot1")]));
  EXPECT_FALSE(is_key(keys[3][index_of("robot2_upper_left_arm")]));
  EXPECT_TRUE(is_key(keys[3][index_of("sky")]));      // nothing animates it: keyed in every keyframe
  EXPECT_FALSE(is_key(keys[1][index_of("robot1")]));  // step 0: the arm's key only; robot1 holds its first key
  for (int k = 0; k <= 60; ++k) {
    const Frame f = p.at(k);
    EXPECT_NEAR(f[index_of("robot1")].t.x, k <= 30 ? 0.0 : (k - 30) / 5.0, 1e-6) << k;
    const double degrees = k <= 15 ? k * 6.0 : 90.0 + (k - 15) * 2.0;  // slerp: a constant rate in each key interval
    const Quat q = f[index_of("robot2_upper_left_arm")].r;
    EXPECT_NEAR(glm::degrees(2.0 * std::atan2(q.z, q.w)), degrees, 1e-4) << k;
  }
}

TEST(GltfImport, StepHoldsAndIsSampledIntoKeyframesThatReproduceIt) {
  GltfBuilder b;
  const int r1 = b.node("robot1");
  b.channel(r1, "translation", {0.0f, 0.5f, 1.0f}, {0, 0, 0, 2, 0, 0, 5, 0, 0}, "STEP");
  const GltfImport im = import(b.gltf());
  EXPECT_FALSE(im.exact);
  const Played p(im.animation);
  EXPECT_EQ(p.timing.last_step(), 60);
  for (int k = 0; k <= 60; ++k) {
    EXPECT_NEAR(p.at(k)[index_of("robot1")].t.x, k < 30 ? 0.0 : k < 60 ? 2.0 : 5.0, 1e-4) << k;
  }
  EXPECT_LE(im.animation.keyframes.size(), 8u);  // a handful kept, not 61
}

TEST(GltfImport, CubicSplineIsHermiteWithTangentsScaledByTheInterval) {
  GltfBuilder b;
  const int r1 = b.node("robot1");
  // Keys at 0 and 1 s, values 0 and 1 on x; in/out tangents: 0 at the first key, out 0; 3 units/s into the second.
  b.channel(r1, "translation", {0.0f, 1.0f}, {0, 0, 0, 0, 0, 0, 0, 0, 0, /**/ 3, 0, 0, 1, 0, 0, 0, 0, 0},
            "CUBICSPLINE");
  const GltfImport im = import(b.gltf());
  EXPECT_FALSE(im.exact);
  const Played p(im.animation);
  for (int k = 0; k <= 60; ++k) {
    const double s = k / 60.0;
    const double expected = (-2 * s * s * s + 3 * s * s) * 1.0 + 1.0 * (s * s * s - s * s) * 3.0;
    EXPECT_NEAR(p.at(k)[index_of("robot1")].t.x, expected, 1.1e-4) << k;
  }
}

TEST(GltfImport, OffGridTimesAreSampledWithinTheTolerance) {
  GltfBuilder b;
  const int r1 = b.node("robot1_lower_right_arm");
  b.channel(r1, "translation", {0.0f, 0.0125f, 0.7f}, {0, 0, 0, 1, 0, 0, 1, 2, 0});  // 0.75 steps: off the grid
  const GltfImport im = import(b.gltf());
  EXPECT_FALSE(im.exact);
  const Played p(im.animation);
  EXPECT_EQ(p.timing.last_step(), 42);
  for (int k = 1; k <= 42; ++k) {  // LINEAR between the keys, evaluated at k / 60 s
    const double t = k / 60.0, s = (t - 0.0125) / (0.7 - 0.0125);
    EXPECT_NEAR(p.at(k)[index_of("robot1_lower_right_arm")].t.y, 2.0 * s, 1e-4) << k;
  }
  // A tighter tolerance keeps more keyframes; --step-tolerance wide enough puts the keys on steps.
  GltfImportOptions tight;
  tight.tolerance = 1e-9;
  EXPECT_GE(import(b.gltf(), tight).animation.keyframes.size(), im.animation.keyframes.size());
  GltfImportOptions loose;
  loose.step_tolerance = 0.005;
  EXPECT_TRUE(import(b.gltf(), loose).exact);
}

TEST(GltfImport, QuantizedRotationsByteStridesGlbAndExternalBuffers) {
  GltfBuilder b;
  const int head = b.node("robot1_head");
  const int in = b.float_accessor({0.0f, 1.0f}, "SCALAR", 1);
  // Normalized shorts (x y z w), each element padded to 12 bytes by the stride: identity, then 90 degrees about y.
  std::vector<std::int16_t> q = {0, 0, 0, 32767, 0, 0, 0, 23170, 0, 23170, 0, 0};
  std::vector<std::uint8_t> bytes(q.size() * 2);
  std::memcpy(bytes.data(), q.data(), bytes.size());
  const int out = b.accessor(bytes, 2, "VEC4", 5122, true, 12);
  b.channel_with(head, "rotation", in, out);
  b.node("robot1_head_shape", {{"scale", {1, 2, 1}}});  // not a Keyframer node, and never animated: no note
  const fs::path dir = fs::path(KEYFRAMER_TEST_OUTPUT_DIR) / "GltfImport";
  fs::create_directories(dir);
  for (const std::string& file : {b.gltf(), b.glb(), b.gltf_external(dir, "quantized.bin")}) {
    const GltfImport im = import(file, {}, (dir / "quantized.gltf").string());
    EXPECT_TRUE(im.notes.empty());
    const Quat end = im.animation.keyframes[2][index_of("robot1_head")].r;
    EXPECT_NEAR(glm::degrees(2.0 * std::acos(end.w)), 90.0, 0.01);
    EXPECT_NEAR(end.y, std::sqrt(0.5), 1e-4);
  }
}

TEST(GltfImport, UnknownNodesScaleAndWeightsAreIgnoredInOneLineEach) {
  GltfBuilder b;
  const int r1 = b.node("robot1"), tail = b.node("tail"), ears = b.node("ears");
  b.channel(r1, "translation", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0});
  b.channel(tail, "translation", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0});
  b.channel(tail, "rotation", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0, 0, 1});
  b.channel(ears, "translation", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0});
  b.channel(r1, "scale", {0.0f, 1.0f}, {1, 1, 1, 2, 2, 2});
  const GltfImport im = import(b.gltf());
  ASSERT_EQ(im.notes.size(), 2u);
  EXPECT_NE(im.notes[0].find("3 channels target nodes Keyframer does not have (tail, ears); ignored"),
            std::string::npos)
      << im.notes[0];
  // Scales are not keyframed: the line says which node's scale moves, and how far (from 1 to 2: by 1, relative).
  EXPECT_NE(im.notes[1].find("1 scale channels not keyframed"), std::string::npos) << im.notes[1];
  EXPECT_NE(im.notes[1].find("the scale moves on robot1 by up to 1"), std::string::npos) << im.notes[1];
  EXPECT_EQ(im.animation.keyframes.size(), 4u);
}

// A node no channel animates shows as the file has it (as Blender and three.js show it), on the robots too; a node
// the file lacks keeps the scene's own pose (here the given rest, as a scene of your own passes it).
TEST(GltfImport, ANodeNoChannelAnimatesTakesItsTandRFromTheFile) {
  GltfBuilder b;
  const int r1 = b.node("robot1");
  b.node("robot1_head", {{"rotation", {0, 0.3826834, 0, 0.9238795}}, {"translation", {0, 0.8, 0}}});
  b.channel(r1, "translation", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0});
  const GltfImport im = import(b.gltf());
  const RigTForm head = im.animation.keyframes[1][index_of("robot1_head")];
  EXPECT_NEAR(glm::degrees(2.0 * std::acos(head.r.w)), 45.0, 1e-4);
  EXPECT_NEAR(head.t.y, 0.8, 1e-6);
  // robot2's head is not in the file: Keyframer's rest.
  EXPECT_EQ(im.animation.keyframes[1][index_of("robot2_head")],
            make_robot_scene().rbt_nodes[index_of("robot2_head")]->rbt());
  GltfImportOptions own;
  own.rest = Frame(names().size(), RigTForm(Vec3(7, 7, 7)));
  const GltfImport with_rest = import(b.gltf(), own);
  EXPECT_EQ(with_rest.animation.keyframes[1][index_of("robot2_head")].t, Vec3(7, 7, 7));
  EXPECT_NEAR(with_rest.animation.keyframes[1][index_of("robot1_head")].t.y, 0.8, 1e-6);
}

// ---- round trips through keyframer-gltf ----

Animation sample(const std::string& name) {
  return read_animation_file((fs::path(KEYFRAMER_SOURCE_DIR) / "assets/animations" / name).string(), names());
}

TEST(GltfImport, ALinearExportComesBackAsItsKeyframesWithTheirTiming) {
  for (const std::string file : {"wave.json", "walk.json"}) {
    const Animation original = sample(file);
    const int s = original.steps_per_segment.value_or(120);
    for (const bool glb : {false, true}) {
      const auto bytes = gltf_file_bytes(original, s, glb);
      const GltfImport im = import(std::string(bytes.begin(), bytes.end()), {}, file + (glb ? ".glb" : ".gltf"));
      EXPECT_TRUE(im.exact) << file;
      ASSERT_EQ(im.animation.keyframes.size(), original.keyframes.size()) << file;
      for (std::size_t i = 1; i + 1 < original.keyframes.size(); ++i) {  // keyframes 0 .. n-1
        for (std::size_t r = 0; r < names().size(); ++r) {
          const RigTForm& a = original.keyframes[i][r];
          const RigTForm& c = im.animation.keyframes[i][r];
          EXPECT_NEAR(glm::length(a.t - c.t), 0.0, 1e-6) << file << " " << i << " " << names()[r];
          EXPECT_NEAR(std::abs(glm::dot(a.r, c.r)), 1.0, 1e-6) << file << " " << i << " " << names()[r];
        }
      }
      const SegmentTiming t0(original.keyframes.size(), original.timing, s);
      const Played back(im.animation);
      for (int j = 0; j < t0.n(); ++j) EXPECT_EQ(back.timing.keyframe_step(j), t0.keyframe_step(j)) << file << " " << j;
    }
  }
}

TEST(GltfImport, CurvedAndEasedExportsComeBackAsTheirDenseSamplesEqualAtEveryStep) {
  for (const std::string file : {"flyaround.json", "wave_mirrored.json"}) {
    const Animation original = sample(file);
    const auto bytes = gltf_file_bytes(original, original.steps_per_segment.value_or(120), true);
    const GltfImport im = import(std::string(bytes.begin(), bytes.end()), {}, file + ".glb");
    EXPECT_TRUE(im.exact) << file;
    DiffOptions o;
    const AnimationDiff d = diff_animations(original, im.animation, names(), o);
    EXPECT_TRUE(d.within()) << file << "\n" << diff_table(d, o);
  }
}

// ---- bad input ----

TEST(GltfImport, BadFilesAreOneLineNamingTheAnimationAndTheAccessor) {
  const auto expect_error = [](const std::string& bytes, const std::string& words, GltfImportOptions o = {}) {
    try {
      import(bytes, o);
      ADD_FAILURE() << "no error; expected: " << words;
    } catch (const AnimationFileError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(words), std::string::npos) << what;
      EXPECT_EQ(what.rfind("test.gltf: ", 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  };
  expect_error("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [", "not a readable glTF file");
  expect_error("{\"asset\": {\"version\": \"2.0\"}}", "no animations in the file");
  {
    GltfBuilder b;
    b.channel(b.node("robot1"), "translation", {0.0f, 0.5f, 0.5f}, {0, 0, 0, 1, 0, 0, 2, 0, 0});
    expect_error(b.gltf(), "animation 0 'test', sampler 0 input (accessor 0): times not increasing at key 2");
  }
  {
    GltfBuilder b;
    b.channel(b.node("robot1"), "translation", {0.0f, NAN}, {0, 0, 0, 1, 0, 0});
    expect_error(b.gltf(), "sampler 0 input (accessor 0): element 1 is not a finite number");
  }
  {
    GltfBuilder b;
    b.channel(b.node("robot1"), "translation", {0.0f, 1.0f}, {0, 0, 0, INFINITY, 0, 0});
    expect_error(b.gltf(), "sampler 0 output (accessor 1): element 1 is not a finite number");
  }
  {
    GltfBuilder b;
    b.channel(b.node("robot1"), "translation", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0, 2, 0, 0});
    expect_error(b.gltf(), "sampler 0 output (accessor 1): 3 outputs for 2 key times (LINEAR needs one per time)");
  }
  {
    GltfBuilder b;
    b.channel(b.node("robot1"), "translation", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0});
    b.doc()["accessors"][1]["count"] = 40;  // past the end of its buffer view
    expect_error(b.gltf(), "sampler 0 output (accessor 1): 40 elements run past the end of buffer view 1");
  }
  {
    GltfBuilder b;
    b.channel(b.node("robot1"), "translation", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0});
    expect_error(b.gltf(), "no animation 3 (the file has 1: 0 'test')",
                 GltfImportOptions{std::string("3"), 1e-6, 1e-4});
    expect_error(b.gltf(), "no animation walk", GltfImportOptions{std::string("walk"), 1e-6, 1e-4});
  }
  {
    GltfBuilder b;
    b.channel(b.node("tail"), "translation", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0});
    expect_error(b.gltf(), "no channel animates a Keyframer node");
  }
}

TEST(GltfImport, TheFileReadersChooseGltfByContent) {
  GltfBuilder b;
  b.channel(b.node("robot1"), "translation", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0});
  EXPECT_TRUE(looks_like_gltf(b.gltf()));
  EXPECT_TRUE(looks_like_gltf(b.glb()));
  EXPECT_FALSE(looks_like_gltf("{\"format\": \"keyframer-animation\", \"asset\": {}}"));
  EXPECT_FALSE(looks_like_gltf("2 22\n"));
  std::vector<std::string> notes;
  const Animation a = parse_animation(b.glb(), "x.bin", names(), &notes);  // the name does not matter
  EXPECT_EQ(a.keyframes.size(), 4u);
  EXPECT_TRUE(is_gltf_path("a/b.glb"));
  EXPECT_FALSE(is_gltf_path("a/b.json"));
}

}  // namespace
}  // namespace kf
