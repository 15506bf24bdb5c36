// keyframer-gltf: the exported LINEAR channels, evaluated as a glTF viewer does (lerp, and slerp without any
// sign flipping), reproduce playback's poses at several steps to float precision; names and hierarchy hold.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <random>

#include "engine/anim/animation_file.h"
#include "engine/anim/gltf_import.h"
#include "engine/anim/scene_frame.h"
#include "engine/render/frame_renderer.h"
#include "engine/runtime/sampler.h"
#include "engine/runtime/segment_timing.h"
#include "engine/scene/robot_scene.h"
#include "test_util.h"
#include "tools/gltf/gltf_export.h"

namespace kf {
namespace {

using nlohmann::json;

struct Gltf {
  json doc;
  std::vector<std::uint8_t> bin;

  std::vector<float> floats(int accessor) const {
    const json& a = doc["accessors"][static_cast<std::size_t>(accessor)];
    const json& v = doc["bufferViews"][a["bufferView"].get<std::size_t>()];
    const std::size_t width = a["type"] == "SCALAR" ? 1 : a["type"] == "VEC3" ? 3 : 4;
    std::vector<float> out(a["count"].get<std::size_t>() * width);
    std::memcpy(out.data(), bin.data() + v["byteOffset"].get<std::size_t>(), out.size() * sizeof(float));
    return out;
  }
  int node_named(const std::string& name) const {
    for (std::size_t i = 0; i < doc["nodes"].size(); ++i) {
      if (doc["nodes"][i]["name"] == name) return static_cast<int>(i);
    }
    return -1;
  }
  // Evaluates the channel of `node` and `path` at `time`.
  std::vector<double> sample(int node, const std::string& path, double time) const {
    const json& anim = doc["animations"][0];
    for (const json& c : anim["channels"]) {
      if (c["target"]["node"] != node || c["target"]["path"] != path) continue;
      const json& s = anim["samplers"][c["sampler"].get<std::size_t>()];
      EXPECT_EQ(s["interpolation"], "LINEAR");
      const auto in = floats(s["input"]), out = floats(s["output"]);
      const std::size_t w = out.size() / in.size();
      if (in.size() == 1) return std::vector<double>(out.begin(), out.end());  // one key: held
      std::size_t k = 0;
      auto at = [&](std::size_t i) { return static_cast<double>(in[i]); };
      while (k + 2 < in.size() && time >= at(k + 1)) ++k;
      const double a = std::clamp((time - at(k)) / (at(k + 1) - at(k)), 0.0, 1.0);
      std::vector<double> p0(out.begin() + static_cast<std::ptrdiff_t>(k * w),
                             out.begin() + static_cast<std::ptrdiff_t>((k + 1) * w));
      std::vector<double> p1(out.begin() + static_cast<std::ptrdiff_t>((k + 1) * w),
                             out.begin() + static_cast<std::ptrdiff_t>((k + 2) * w));
      std::vector<double> r(w);
      if (w == 3) {
        for (std::size_t i = 0; i < 3; ++i) r[i] = (1 - a) * p0[i] + a * p1[i];
      } else {
        double d = 0;
        for (std::size_t i = 0; i < 4; ++i) d += p0[i] * p1[i];
        const double theta = std::acos(std::min(1.0, d));
        const double s0 = theta < 1e-9 ? 1 - a : std::sin((1 - a) * theta) / std::sin(theta);
        const double s1 = theta < 1e-9 ? a : std::sin(a * theta) / std::sin(theta);
        for (std::size_t i = 0; i < 4; ++i) r[i] = s0 * p0[i] + s1 * p1[i];
      }
      return r;
    }
    ADD_FAILURE() << "no channel for node " << node << " " << path;
    return {};
  }
};

Gltf exported(const Animation& anim, int s) {
  GltfFile f = export_gltf(anim, s, false);
  return {json::parse(f.json), f.binary};
}

void expect_reproduces_playback(const Animation& anim, int s, const std::vector<std::int64_t>& steps) {
  const Gltf g = exported(anim, s);
  const Scene scene = make_robot_scene();
  const SegmentTiming timing(anim.keyframes.size(), anim.timing, s);
  const AnimationSnapshot snap(anim.keyframes, anim.interpolation, timing, frame_from_scene(scene.rbt_nodes));
  for (std::int64_t k : steps) {
    const Frame want = frame_at_step(snap, timing, k);
    for (std::size_t r = 0; r < scene.rbt_nodes.size(); ++r) {
      const int node = g.node_named(scene.rbt_nodes[r]->name());
      ASSERT_GE(node, 0) << scene.rbt_nodes[r]->name();
      const auto t = g.sample(node, "translation", static_cast<double>(k) / 60.0);
      const auto q = g.sample(node, "rotation", static_cast<double>(k) / 60.0);
      const Quat got(q[3], q[0], q[1], q[2]);
      EXPECT_LT(test::max_abs(Vec3(t[0], t[1], t[2]), want[r].t), 2e-5) << "step " << k << " " << r;
      EXPECT_LT(test::quat_distance_up_to_sign(got, want[r].r), 2e-5) << "step " << k << " " << r;
    }
  }
}

Animation read(const std::string& rel) {
  return read_animation_file(std::string(KEYFRAMER_TEST_DATA) + "/../" + rel, make_robot_scene().node_names());
}

TEST(Gltf, LinearChannelsReproducePlaybackAtSeveralSteps) {
  expect_reproduces_playback(read("assets/animations/wave.json"), 120, {0, 1, 59, 60, 61, 119, 120, 333, 719, 720});
}

TEST(Gltf, KeyframeIIsAtISOver60Seconds) {
  const Gltf g = exported(read("assets/animations/wave.json"), 90);
  const auto& sampler = g.doc["animations"][0]["samplers"][0];
  const auto times = g.floats(sampler["input"]);
  ASSERT_EQ(times.size(), 7u);  // keyframes 0 .. n-1 with n = 7
  for (std::size_t i = 0; i < times.size(); ++i)
    EXPECT_FLOAT_EQ(times[i], static_cast<float>(static_cast<double>(i) * 90 / 60.0));
}

TEST(Gltf, CatmullRomIsBakedAtEveryStep) {
  Animation anim = read("tests/data/square_path.json");
  anim.interpolation = Interpolation::catmull_rom;
  const Gltf g = exported(anim, 12);
  EXPECT_EQ(g.floats(g.doc["animations"][0]["samplers"][0]["input"]).size(), 4u * 12 + 1);
  expect_reproduces_playback(anim, 12, {0, 5, 12, 17, 30, 47, 48});
}

TEST(Gltf, NodesKeepTheirNamesHierarchyMeshesAndColours) {
  const Gltf g = exported(read("assets/animations/wave.json"), 120);
  const Scene scene = make_robot_scene();
  for (const auto& n : scene.rbt_nodes) EXPECT_GE(g.node_named(n->name()), 0) << n->name();
  const auto& robot1 = g.doc["nodes"][static_cast<std::size_t>(g.node_named("robot1"))];
  bool has_arm = false;
  for (const auto& c : robot1["children"])
    has_arm |= g.doc["nodes"][c.get<std::size_t>()]["name"] == "robot1_upper_right_arm";
  EXPECT_TRUE(has_arm);
  EXPECT_EQ(g.doc["scenes"][0]["nodes"].size(), 4u);
  EXPECT_EQ(g.doc["meshes"].size(), 5u);  // cube and sphere in red and blue, the green ground
  EXPECT_EQ(g.doc["materials"].size(), 3u);
  const auto& head = g.doc["nodes"][static_cast<std::size_t>(g.node_named("robot1_head_shape"))];
  EXPECT_EQ(head["scale"], json({0.35, 0.35, 0.35}));
  EXPECT_EQ(head["translation"], json({0.0, 0.525, 0.0}));
  EXPECT_EQ(g.doc["nodes"][static_cast<std::size_t>(g.node_named("sky"))]["camera"], 0);
}

// Keyframes at their own times (keyframe j at C_j / 60 s) and eased segments, a Bezier one too (baked at every
// step), in both modes.
TEST(Gltf, RetimedAndEasedSegmentsReproducePlayback) {
  Animation anim = read("assets/animations/wave.json");
  anim.timing.resize(anim.keyframes.size());
  anim.timing[1] = {30, Ease::linear};
  anim.timing[2] = {std::nullopt, Ease::in_out};
  anim.timing[3] = {45, Ease::hold};
  anim.timing[4] = {200, Ease::out};
  anim.timing[5] = {std::nullopt, Ease::bezier, {0.25, 1.5, 0.6, -0.4}};  // steps 395 .. 514, overshooting
  for (Interpolation mode : {Interpolation::linear, Interpolation::catmull_rom}) {
    anim.interpolation = mode;
    expect_reproduces_playback(
        anim, 120, {0, 1, 15, 30, 31, 90, 149, 150, 151, 194, 195, 196, 300, 394, 395, 420, 455, 514, 600, 755});
  }
  anim.interpolation = Interpolation::linear;
  const Gltf g = exported(anim, 120);
  // Linear segments keep one key at each keyframe: 30 / 60 s is keyframe 1's time.
  const auto& times = g.doc["accessors"][g.doc["animations"][0]["samplers"][0]["input"].get<std::size_t>()];
  EXPECT_DOUBLE_EQ(times["min"][0].get<double>(), 0.0);
  EXPECT_NEAR(times["max"][0].get<double>(), (30 + 120 + 45 + 200 + 2 * 120) / 60.0, 1e-5);  // 6 segments
}

TEST(Gltf, TheCameraIsTheEditorsProjection) {
  const Gltf g = exported(read("assets/animations/wave.json"), 120);
  const auto& p = g.doc["cameras"][0]["perspective"];
  const Projection editor = projection_for(512, 512);
  EXPECT_DOUBLE_EQ(p["yfov"].get<double>(), glm::radians(editor.fovy_degrees));
  EXPECT_DOUBLE_EQ(p["znear"].get<double>(), kNearPlane);
  EXPECT_DOUBLE_EQ(p["zfar"].get<double>(), kFarPlane);
  EXPECT_DOUBLE_EQ(p["aspectRatio"].get<double>(), 1.0);
}

TEST(Gltf, GlbContainerHasItsHeaderAndChunks) {
  const auto bytes = gltf_file_bytes(read("assets/animations/wave.json"), 120, true);
  ASSERT_GT(bytes.size(), 20u);
  EXPECT_EQ(std::memcmp(bytes.data(), "glTF", 4), 0);
  std::uint32_t total = 0;
  std::memcpy(&total, bytes.data() + 8, 4);
  EXPECT_EQ(total, bytes.size());
  EXPECT_EQ(std::memcmp(bytes.data() + 16, "JSON", 4), 0);
}

TEST(Gltf, Base64) {
  EXPECT_EQ(base64({'M', 'a', 'n'}), "TWFu");
  EXPECT_EQ(base64({'M', 'a'}), "TWE=");
  EXPECT_EQ(base64({'M'}), "TQ==");
}

// Keys of one node at a time: each node's channels hold only its own keys' times (plus every step of a span that
// eases); a node without keys has no channel; the export plays as the editor plays it; and imported again, every
// key is where it was.
TEST(Gltf, EachNodesChannelsHoldItsOwnKeyTimesAndImportBackKeepsEveryKey) {
  Animation anim;
  std::mt19937_64 rng(31);
  const Scene scene = make_robot_scene();
  const Frame rest = frame_from_scene(scene.rbt_nodes);
  for (int i = 0; i < 8; ++i) {  // keyframes -1 .. 6: shown 0 .. 5 at steps 0, 10, .., 50
    Frame f = rest;
    f[2] = RigTForm(test::random_vec(rng), test::random_unit_quat(rng));
    f[4] = RigTForm(test::random_vec(rng), test::random_unit_quat(rng));
    f[11] = RigTForm(test::random_vec(rng), test::random_unit_quat(rng));
    anim.keyframes.push_back(f);
  }
  for (const int j : {-1, 1, 2, 4, 6})
    anim.keyframes[static_cast<std::size_t>(j + 1)].set(2, kNoKey);  // robot1: 0, 3, 5
  for (int j = -1; j <= 6; ++j) {
    if (j != 2) anim.keyframes[static_cast<std::size_t>(j + 1)].set(4, kNoKey);  // node 4: keyframe 2 alone
  }
  anim.timing.assign(8, KeyTiming{});
  anim.timing[4] = {std::nullopt, Ease::in};  // keyframe 3 eases in: robot1's span 30 .. 50 is baked
  anim.steps_per_segment = 10;
  anim.rest = rest;
  std::vector<std::int64_t> all;
  for (std::int64_t k = 0; k <= 50; ++k) all.push_back(k);
  expect_reproduces_playback(anim, 10, all);

  const Gltf g = exported(anim, 10);
  const auto times_of = [&](int node) {
    for (const json& c : g.doc["animations"][0]["channels"]) {
      if (c["target"]["node"] != node) continue;
      return g.floats(g.doc["animations"][0]["samplers"][c["sampler"].get<std::size_t>()]["input"]);
    }
    return std::vector<float>{};
  };
  std::vector<float> robot1{0.0f / 60};
  for (int k = 30; k <= 50; ++k) robot1.push_back(static_cast<float>(k) / 60.0f);
  EXPECT_EQ(times_of(g.node_named("robot1")), robot1);
  EXPECT_EQ(times_of(g.node_named(scene.rbt_nodes[4]->name())), std::vector<float>{20.0f / 60});
  EXPECT_EQ(times_of(g.node_named("sky")).size(), 3u + 11u + 1u);  // 0, 10, 20; 30 .. 40 eased; 50

  // Without the ease, every key time is whole and LINEAR: one keyframe per distinct time, the same keys.
  anim.timing.clear();
  const std::vector<std::uint8_t> linear = gltf_file_bytes(anim, 10, true);
  const GltfImport again = import_gltf(std::string(linear.begin(), linear.end()), "back.glb", scene.node_names(), {});
  ASSERT_TRUE(again.exact);
  ASSERT_EQ(again.animation.keyframes.size(), anim.keyframes.size());
  for (std::size_t i = 1; i + 1 < anim.keyframes.size(); ++i) {
    for (std::size_t r = 0; r < scene.rbt_nodes.size(); ++r) {
      const RigTForm &want = anim.keyframes[i][r], &got = again.animation.keyframes[i][r];
      ASSERT_EQ(is_key(got), is_key(want)) << "keyframe " << i << " node " << r;
      if (!is_key(want)) continue;
      EXPECT_LT(test::max_abs(got.t, want.t), 1e-5) << i << " " << r;
      EXPECT_LT(test::quat_distance_up_to_sign(got.r, want.r), 1e-6) << i << " " << r;
    }
  }
}

}  // namespace
}  // namespace kf
