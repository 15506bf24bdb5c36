// Motion capture onto a scene of your own (docs/manual.md, "Motion capture"): retargeting against what its rule
// guarantees (each mapped bone points where the take's bone points, the root moves by h times the take's root),
// on a target whose rest differs (other names, half the size, arms 60 degrees lower, a chest tilted); key reduction
// against playback of every step and against the fewest keys the bound allows (by dynamic programming); the
// animation written plays as the per-step keys do.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "engine/anim/animation_file.h"
#include "engine/anim/scene_frame.h"
#include "engine/mocap/bvh.h"
#include "engine/mocap/mocap_import.h"
#include "engine/runtime/playback_clock.h"
#include "engine/runtime/sampler.h"
#include "engine/scene/gltf_scene.h"
#include "tools/gltf/gltf_builder.h"

namespace kf {
namespace {

using json = nlohmann::json;

// The take: a small humanoid 10 high at the hips, its lowest End Sites at y = 0, facing +z, arms straight out.
std::string source_bvh(std::size_t frames, std::uint64_t seed) {
  std::ostringstream out;
  out.precision(17);
  out << "HIERARCHY\nROOT Hips\n{\nOFFSET 0 10 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
         "Yrotation\n"
         "JOINT Spine\n{\nOFFSET 0 3 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
         "JOINT Head\n{\nOFFSET 0 3 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 2 0\n}\n}\n"
         "JOINT LArm\n{\nOFFSET 2 2 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
         "JOINT LFore\n{\nOFFSET 3 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 3 0 0\n}\n}\n}\n"
         "JOINT RArm\n{\nOFFSET -2 2 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
         "JOINT RFore\n{\nOFFSET -3 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET -3 0 "
         "0\n}\n}\n}\n"
         "}\n"
         "JOINT LThigh\n{\nOFFSET 1 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
         "JOINT LShin\n{\nOFFSET 0 -5 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 -5 "
         "0\n}\n}\n}\n"
         "JOINT RThigh\n{\nOFFSET -1 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
         "JOINT RShin\n{\nOFFSET 0 -5 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 -5 "
         "0\n}\n}\n}\n"
         "}\nMOTION\nFrames: "
      << frames << "\nFrame Time: 0.05\n";
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-40, 40), shift(-3, 3);
  for (std::size_t f = 0; f < frames; ++f) {
    out << shift(rng) << " " << shift(rng) << " " << shift(rng);
    for (int i = 0; i < 33; ++i) out << " " << angle(rng);
    out << "\n";
  }
  return out.str();
}

// The target: other names, half the size, the arms 60 degrees lower, the chest tilted 10 degrees forward, the pelvis
// turned 20 degrees; feet (no joint drives them) at y = 0 below a pelvis at 5, so h = 5 / 10.
Scene target_scene() {
  GltfBuilder b("keyframer tests", false);
  auto quat = [](double degrees, const Vec3& axis) {
    const Quat q = glm::angleAxis(glm::radians(degrees), axis);
    return json::array({q.x, q.y, q.z, q.w});
  };
  auto node = [&](const char* name, Vec3 t, json extra = json::object()) {
    extra["translation"] = {t.x, t.y, t.z};
    return b.node(name, extra);
  };
  const int foot_l = node("foot_l", {0, -2.5, 0}), foot_r = node("foot_r", {0, -2.5, 0});
  const int knee_l = node("knee_l", {0, -2.5, 0}, {{"children", {foot_l}}});
  const int knee_r = node("knee_r", {0, -2.5, 0}, {{"children", {foot_r}}});
  const int thigh_l = node("thigh_l", {0.5, 0, 0}, {{"children", {knee_l}}});
  const int thigh_r = node("thigh_r", {-0.5, 0, 0}, {{"children", {knee_r}}});
  const int hand_l = node("hand_l", {1.5, 0, 0}), hand_r = node("hand_r", {-1.5, 0, 0});
  const int elbow_l = node("elbow_l", {1.5, 0, 0}, {{"children", {hand_l}}});
  const int elbow_r = node("elbow_r", {-1.5, 0, 0}, {{"children", {hand_r}}});
  const int arm_l = node("arm_l", {1, 1, 0}, {{"children", {elbow_l}}, {"rotation", quat(-60, {0, 0, 1})}});
  const int arm_r = node("arm_r", {-1, 1, 0}, {{"children", {elbow_r}}, {"rotation", quat(60, {0, 0, 1})}});
  const int skull = node("skull", {0, 1.5, 0});
  const int chest =
      node("chest", {0, 1.5, 0}, {{"children", {skull, arm_l, arm_r}}, {"rotation", quat(10, {1, 0, 0})}});
  const int pelvis =
      node("pelvis", {0, 5, 0}, {{"children", {chest, thigh_l, thigh_r}}, {"rotation", quat(20, {0, 1, 0})}});
  b.doc()["scenes"] = {{{"nodes", {pelvis}}}};
  return parse_gltf_scene(b.gltf(), "target.gltf");
}

const std::map<std::string, std::string> kMap = {{"Hips", "pelvis"},    {"Spine", "chest"},    {"Head", "skull"},
                                                 {"LArm", "arm_l"},     {"LFore", "elbow_l"},  {"RArm", "arm_r"},
                                                 {"RFore", "elbow_r"},  {"LThigh", "thigh_l"}, {"LShin", "knee_l"},
                                                 {"RThigh", "thigh_r"}, {"RShin", "knee_r"}};
// (joint, its first mapped child; node, its first mapped child): the bones whose direction the rule keeps.
const std::vector<std::array<const char*, 4>> kBones = {
    {"Hips", "Spine", "pelvis", "chest"},     {"Spine", "Head", "chest", "skull"},
    {"LArm", "LFore", "arm_l", "elbow_l"},    {"RArm", "RFore", "arm_r", "elbow_r"},
    {"LThigh", "LShin", "thigh_l", "knee_l"}, {"RThigh", "RShin", "thigh_r", "knee_r"}};

std::size_t joint_index(const MotionTake& take, const std::string& name) {
  for (std::size_t j = 0; j < take.joints.size(); ++j)
    if (take.joints[j].name == name) return j;
  ADD_FAILURE() << name;
  return 0;
}

class Retarget : public ::testing::TestWithParam<double> {};

TEST_P(Retarget, EachMappedBonePointsWhereTheTakesBonePointsAndTheRootMovesByH) {
  const double turn = GetParam();
  const MotionTake take = parse_bvh(source_bvh(4, 11), "take.bvh");
  const Scene scene = target_scene();
  RetargetOptions options;
  options.map = kMap;
  options.turn_degrees = turn;
  const Retargeted r = retarget(take, scene, options, "take.bvh");
  EXPECT_EQ(r.steps, 10u);  // 0.15 s at 60 steps a second: steps 0 .. 9
  EXPECT_DOUBLE_EQ(r.height_ratio, 0.5);
  EXPECT_EQ(r.nodes.size(), kMap.size());
  const Quat ry = glm::angleAxis(glm::radians(turn), Vec3(0, 1, 0));
  const Frame rest = frame_from_scene(scene.rbt_nodes);
  std::vector<WorldPlacement> rest_places, places;
  world_placements(scene, rest_places);
  std::vector<RigTForm> local, world, take_rest;
  take.world(take.rest(), take_rest);
  for (std::size_t k = 0; k < r.steps; ++k) {
    Frame frame = rest;
    for (std::size_t i = 0; i < r.nodes.size(); ++i) frame[r.nodes[i]] = r.local(k, i);
    world_placements(scene, frame, places);
    take.sample(static_cast<double>(k) / 60.0, local);
    take.world(local, world);
    for (const auto& [j, cj, m, cm] : kBones) {
      const Vec3 want = glm::normalize(ry * (world[joint_index(take, cj)].t - world[joint_index(take, j)].t));
      const std::size_t mi = *frame_index_of(scene, m), ci = *frame_index_of(scene, cm);
      const Vec3 got = glm::normalize(Vec3(places[ci].matrix[3]) - Vec3(places[mi].matrix[3]));
      EXPECT_LT(glm::length(got - want), 1e-9) << m << " at step " << k << " turned " << turn;
    }
    // The root: its rest position plus h times the take's root's displacement (turned).
    const std::size_t pelvis = *frame_index_of(scene, "pelvis");
    const Vec3 want = Vec3(rest_places[pelvis].matrix[3]) + 0.5 * (ry * (world[0].t - take_rest[0].t));
    EXPECT_LT(glm::length(Vec3(places[pelvis].matrix[3]) - want), 1e-9);
    // Nodes nothing drives keep their local rest (hands and feet), and every driven node but the root its
    // translation.
    for (const char* still : {"hand_l", "foot_r"})
      EXPECT_EQ(frame[*frame_index_of(scene, still)], rest[*frame_index_of(scene, still)]);
    EXPECT_EQ(frame[*frame_index_of(scene, "elbow_l")].t, rest[*frame_index_of(scene, "elbow_l")].t);
  }
}

INSTANTIATE_TEST_SUITE_P(Turns, Retarget, ::testing::Values(0.0, 90.0, -35.0));

TEST(Retarget, NamesThatMapToNothingAreSaidAndTwoJointsOnOneNodeAreRefused) {
  const MotionTake take = parse_bvh(source_bvh(2, 1), "take.bvh");
  const Scene scene = target_scene();
  RetargetOptions options;
  options.map = std::map<std::string, std::string>{{"Hips", "pelvis"}, {"Spine", "torso"}, {"Tail", "tail"}};
  const Retargeted r = retarget(take, scene, options, "take.bvh");
  EXPECT_EQ(r.nodes.size(), 1u);
  EXPECT_EQ(r.notes, (std::vector<std::string>{
                         "the map names joints the take lacks: 'Tail'",
                         "joints that drive no node: 'Head', 'LArm', 'LFore', 'RArm', 'RFore', 'LThigh', 'LShin', "
                         "'RThigh' and 'RShin'",
                         "mapped names the scene lacks: 'torso'"}));
  options.map = std::map<std::string, std::string>{{"Hips", "pelvis"}, {"Spine", "pelvis"}};
  try {
    retarget(take, scene, options, "take.bvh");
    ADD_FAILURE() << "two joints on one node";
  } catch (const MotionFileError& e) {
    EXPECT_STREQ(e.what(), "take.bvh: joints 'Hips' and 'Spine' both drive node 'pelvis'");
  }
  options.map = std::map<std::string, std::string>{{"Tail", "tail"}};
  EXPECT_THROW(retarget(take, scene, options, "take.bvh"), MotionFileError);
  // Without a map, by name: none of these names is the scene's.
  options.map.reset();
  EXPECT_THROW(retarget(take, scene, options, "take.bvh"), MotionFileError);
}

// Playback of an animation at every step, through the program's sampler.
std::vector<Frame> played(const Animation& a) {
  const SegmentTiming timing(a.keyframes.size(), a.timing, a.steps_per_segment.value_or(8));
  const AnimationSnapshot snap(a.keyframes, a.interpolation, timing, a.rest);
  Sampler sampler(snap, timing);
  std::vector<Frame> out;
  for (std::int64_t k = 0; k <= timing.last_step(); ++k) {
    Frame f(a.rest.size());
    sampler.sample_step(k, f);
    out.push_back(std::move(f));
  }
  return out;
}

std::size_t key_count(const Animation& a) {
  std::size_t n = 0;
  for (std::size_t j = 1; j + 1 < a.keyframes.size(); ++j) n += a.keyframes[j].key_count();
  return n;
}

const std::string kSource = KEYFRAMER_SOURCE_DIR;

TEST(KeyReduction, TheReducedWalkPlaysWithinTheToleranceOfEveryStepAtEveryNode) {
  const Scene scene = read_gltf_scene(kSource + "/assets/characters/mannequin.glb");
  const MotionTake take = read_motion_file(kSource + "/assets/motion/cmu_walk.bvh");
  MocapImportOptions options;
  options.retarget.map = read_joint_map(kSource + "/assets/maps/cmu_to_mannequin.json");
  const MocapImport reduced = import_motion(take, scene, options, "walk");
  options.reduce = false;
  const MocapImport every = import_motion(take, scene, options, "walk");
  EXPECT_EQ(every.keys_after, every.keys_before);
  EXPECT_EQ(every.keys_before, 16u * every.steps);  // 16 mapped nodes
  EXPECT_EQ(key_count(every.animation), every.keys_after);
  EXPECT_EQ(key_count(reduced.animation), reduced.keys_after);
  EXPECT_LT(reduced.keys_after * 4, reduced.keys_before);  // a walk keeps well under a quarter
  const KeyTolerance tol = default_key_tolerance(scene);
  EXPECT_DOUBLE_EQ(tol.radians, glm::radians(0.5));
  const auto a = played(reduced.animation), b = played(every.animation);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), every.steps);
  double worst_r = 0, worst_t = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (std::size_t n = 0; n < a[k].size(); ++n) {
      worst_r = std::max(worst_r, rotation_difference(a[k][n].r, b[k][n].r));
      worst_t = std::max(worst_t, glm::length(a[k][n].t - b[k][n].t));
    }
  }
  EXPECT_LE(worst_r, tol.radians + 1e-9);
  EXPECT_LE(worst_t, tol.length + 1e-12);
  // What the import says it left is what playback shows.
  EXPECT_NEAR(reduced.error.radians, worst_r, 1e-9);
  EXPECT_NEAR(reduced.error.length, worst_t, 1e-12);
}

// The fewest keys with which every step stays within the bound: a shortest path over "keys a and b alone play
// a .. b within it", by dynamic programming.
std::size_t fewest_keys(std::span<const RigTForm> keys, const KeyTolerance& tol) {
  auto fits = [&](std::size_t a, std::size_t b) {
    for (std::size_t i = a + 1; i < b; ++i) {
      const double alpha = static_cast<double>(i - a) / static_cast<double>(b - a);
      const Vec3 t = lerp(keys[a].t, keys[b].t, alpha);
      const Quat q = slerp(keys[a].r, keys[b].r, alpha);
      const double angle = 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(q, keys[i].r))));
      if (glm::length(t - keys[i].t) > tol.length || angle > tol.radians) return false;
    }
    return true;
  };
  if (keys.empty()) return 0;
  std::vector<std::size_t> best(keys.size(), SIZE_MAX);
  best.front() = 1;
  for (std::size_t b = 1; b < keys.size(); ++b)
    for (std::size_t a = 0; a < b; ++a)
      if (best[a] + 1 < best[b] && fits(a, b)) best[b] = best[a] + 1;
  return best.back();
}

TEST(KeyReduction, EachChannelKeepsAtMostATenthMoreThanTheFewestKeys) {
  const Scene scene = read_gltf_scene(kSource + "/assets/characters/mannequin.glb");
  const MotionTake take = read_motion_file(kSource + "/assets/motion/cmu_walk.bvh");
  RetargetOptions options;
  options.map = read_joint_map(kSource + "/assets/maps/cmu_to_mannequin.json");
  const Retargeted r = retarget(take, scene, options, "walk");
  const KeyTolerance tol = default_key_tolerance(scene);
  // The walk, and a noisy take (the walk with capture noise of a tenth of a degree on every rotation).
  std::mt19937_64 rng(8);
  std::normal_distribution<double> noise(0.0, glm::radians(0.1));
  std::size_t kept_all = 0, fewest_all = 0;
  for (const bool noisy : {false, true}) {
    for (std::size_t i = 0; i < r.nodes.size(); ++i) {
      std::vector<RigTForm> keys;
      for (std::size_t k = 0; k < r.steps; ++k) {
        RigTForm key = r.local(k, i);
        if (noisy) key.r = glm::normalize(glm::angleAxis(noise(rng), glm::normalize(Vec3(1, 2, 3))) * key.r);
        keys.push_back(key);
      }
      const std::vector<std::size_t> kept = reduce_keys(keys, tol);
      ASSERT_EQ(kept.front(), 0u);
      ASSERT_EQ(kept.back(), keys.size() - 1);
      const KeyError e = reduction_error(keys, kept);
      EXPECT_LE(e.radians, tol.radians);
      EXPECT_LE(e.length, tol.length);
      const std::size_t fewest = fewest_keys(keys, tol);
      EXPECT_LE(static_cast<double>(kept.size()), 1.1 * static_cast<double>(fewest))
          << scene.node_names()[r.nodes[i]] << (noisy ? " (noisy)" : "") << ": " << kept.size() << " kept, " << fewest
          << " fewest";
      kept_all += kept.size();
      fewest_all += fewest;
    }
  }
  RecordProperty("kept", static_cast<int>(kept_all));
  RecordProperty("fewest", static_cast<int>(fewest_all));
}

TEST(KeyReduction, AStillChannelKeepsItsEndsAndOneKeyIsKept) {
  const std::vector<RigTForm> still(500, RigTForm(Vec3(1, 2, 3)));
  EXPECT_EQ(reduce_keys(still, {0.01, 0.01}), (std::vector<std::size_t>{0, 499}));
  EXPECT_EQ(reduce_keys(std::vector<RigTForm>(1), {0.01, 0.01}), (std::vector<std::size_t>{0}));
}

}  // namespace
}  // namespace kf
