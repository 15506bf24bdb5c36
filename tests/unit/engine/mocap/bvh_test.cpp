// BVH in (docs/formats.md, "BVH"): the reader against forward kinematics written here from the format's rules, with
// glm's matrices (translation OFFSET plus the position channels; rotation the product of the rotation channels'
// turns in the order listed), for all six rotation orders, three and six channels, End Sites and one frame; and
// every error in one line with the file and the line.
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>

#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "engine/io/child_process.h"
#include "engine/io/file_io.h"
#include "engine/mocap/bvh.h"

namespace kf {
namespace {

struct RefJoint {
  std::string name;
  int parent;
  glm::dvec3 offset;
  std::vector<std::string> channels;
  std::vector<glm::dvec3> end_sites;
};

// Every order of three rotations, a joint with six channels in a mixed order, one without position channels and
// one with positions only.
std::vector<RefJoint> reference_skeleton() {
  return {
      {"root",
       -1,
       {0.5, 1.0, -0.25},
       {"Yrotation", "Xposition", "Zrotation", "Yposition", "Xrotation", "Zposition"},
       {}},
      {"xyz", 0, {1, 0, 0}, {"Xrotation", "Yrotation", "Zrotation"}, {}},
      {"xzy", 1, {0, 1, 0}, {"Xrotation", "Zrotation", "Yrotation"}, {{0.1, 0.2, 0.3}}},
      {"yxz", 0, {0, 0, 1}, {"Yrotation", "Xrotation", "Zrotation"}, {}},
      {"yzx", 3, {-1, 0.5, 0}, {"Yrotation", "Zrotation", "Xrotation"}, {{0, -1, 0}, {0.5, 0, 0}}},
      {"zxy", 0, {0, -1, 0}, {"Zrotation", "Xrotation", "Yrotation"}, {}},
      {"zyx", 5, {0.3, -0.7, 0.2}, {"Zrotation", "Yrotation", "Xrotation"}, {}},
      {"six",
       6,
       {0, 0, -0.5},
       {"Xposition", "Zrotation", "Zposition", "Xrotation", "Yposition", "Yrotation"},
       {{1, 1, 1}}},
      {"slide", 0, {2, 0, 0}, {"Zposition", "Xposition", "Yposition"}, {}},
  };
}

std::string bvh_text(const std::vector<RefJoint>& joints, const std::vector<std::vector<double>>& frames, double dt) {
  std::ostringstream out;
  out.precision(17);
  out << "HIERARCHY\n";
  // Written without recursion: open a joint, its children, then close.
  std::vector<int> stack;
  auto close_to = [&](int parent) {
    while (!stack.empty() && stack.back() != parent) {
      const RefJoint& j = joints[static_cast<std::size_t>(stack.back())];
      for (const glm::dvec3& e : j.end_sites)
        out << "End Site\n{\nOFFSET " << e.x << " " << e.y << " " << e.z << "\n}\n";
      out << "}\n";
      stack.pop_back();
    }
  };
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const RefJoint& j = joints[i];
    close_to(j.parent);
    out << (j.parent < 0 ? "ROOT " : "  JOINT ") << j.name << "\n{\n\tOFFSET " << j.offset.x << " " << j.offset.y << " "
        << j.offset.z << "\r\n\tCHANNELS " << j.channels.size();
    for (const std::string& c : j.channels) out << " " << c;
    out << "\n";
    stack.push_back(static_cast<int>(i));
  }
  close_to(-1);
  out << "MOTION\nFrames: " << frames.size() << "\nFrame Time: " << dt << "\n";
  for (const auto& f : frames) {
    for (std::size_t i = 0; i < f.size(); ++i) out << (i ? " " : "") << f[i];
    out << "\n";
  }
  return out.str();
}

// The reference: each joint's world matrix from its channels' numbers, by glm's matrices.
std::vector<glm::dmat4> reference_worlds(const std::vector<RefJoint>& joints, const std::vector<double>& numbers) {
  std::vector<glm::dmat4> world(joints.size());
  std::size_t at = 0;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    glm::dvec3 t = joints[i].offset;
    glm::dmat4 r(1.0);
    for (const std::string& c : joints[i].channels) {
      const double v = numbers[at++];
      const int axis = c[0] - 'X';
      if (c.find("position") != std::string::npos) {
        t[axis] += v;
      } else {
        glm::dvec3 a(0.0);
        a[axis] = 1.0;
        r = r * glm::rotate(glm::dmat4(1.0), glm::radians(v), a);
      }
    }
    const glm::dmat4 local = glm::translate(glm::dmat4(1.0), t) * r;
    world[i] = joints[i].parent < 0 ? local : world[static_cast<std::size_t>(joints[i].parent)] * local;
  }
  return world;
}

std::vector<std::vector<double>> random_frames(const std::vector<RefJoint>& joints, std::size_t count,
                                               std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-180, 180), shift(-2, 2);
  std::vector<std::vector<double>> frames(count);
  for (auto& f : frames)
    for (const RefJoint& j : joints)
      for (const std::string& c : j.channels)
        f.push_back(c.find("position") != std::string::npos ? shift(rng) : angle(rng));
  return frames;
}

TEST(Bvh, EveryJointIsWhereForwardKinematicsPutsItInEveryRotationOrder) {
  std::mt19937_64 rng(37);
  const auto joints = reference_skeleton();
  const auto frames = random_frames(joints, 5, rng);
  const MotionTake take = parse_bvh(bvh_text(joints, frames, 1.0 / 120), "ref.bvh");
  ASSERT_EQ(take.joints.size(), joints.size());
  EXPECT_EQ(take.frames, 5u);
  EXPECT_DOUBLE_EQ(take.frame_time, 1.0 / 120);
  std::vector<RigTForm> world;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    std::vector<RigTForm> local(take.joints.size());
    for (std::size_t j = 0; j < local.size(); ++j) local[j] = take.local(f, j);
    take.world(local, world);
    const auto ref = reference_worlds(joints, frames[f]);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      EXPECT_EQ(take.joints[j].name, joints[j].name);
      EXPECT_EQ(take.joints[j].parent, joints[j].parent);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(world[j].t[k], ref[j][3][k], 1e-12) << joints[j].name << " frame " << f;
      // The rotation: the matrix's columns are the turned axes.
      const glm::dmat3 m = glm::mat3_cast(world[j].r);
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(m[c][k], ref[j][c][k], 1e-12) << joints[j].name;
      // End Sites hang below their joint.
      ASSERT_EQ(take.joints[j].end_sites.size(), joints[j].end_sites.size());
      for (std::size_t e = 0; e < joints[j].end_sites.size(); ++e) {
        const glm::dvec4 p = ref[j] * glm::dvec4(joints[j].end_sites[e], 1.0);
        const Vec3 ours = world[j].apply_to_point(take.joints[j].end_sites[e]);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(ours[k], p[k], 1e-12);
      }
    }
  }
  // Rest: every channel 0, the OFFSETs alone.
  for (std::size_t j = 0; j < joints.size(); ++j) EXPECT_EQ(take.joints[j].rest, RigTForm(joints[j].offset));
}

TEST(Bvh, BetweenFramesJointsAreLerpedAndSlerpedAndTheEndsHold) {
  std::mt19937_64 rng(5);
  const auto joints = reference_skeleton();
  const MotionTake take = parse_bvh(bvh_text(joints, random_frames(joints, 3, rng), 0.5), "ref.bvh");
  std::vector<RigTForm> at;
  take.sample(0.75, at);  // half way from frame 1 to frame 2
  for (std::size_t j = 0; j < joints.size(); ++j) {
    EXPECT_LT(glm::length(at[j].t - lerp(take.local(1, j).t, take.local(2, j).t, 0.5)), 1e-12);
    const Quat q = slerp(take.local(1, j).r, take.local(2, j).r, 0.5);
    EXPECT_NEAR(std::abs(glm::dot(at[j].r, q)), 1.0, 1e-12);
  }
  take.sample(5.0, at);
  EXPECT_EQ(at[3], take.local(2, 3));
  take.sample(-1.0, at);
  EXPECT_EQ(at[3], take.local(0, 3));
}

TEST(Bvh, OneFrameIsATake) {
  const MotionTake take = parse_bvh(
      "HIERARCHY\nROOT a\n{\n OFFSET 0 1 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n End Site\n {\n  OFFSET 0 1 0\n "
      "}\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.0333333\n90 0 0\n",
      "one.bvh");
  EXPECT_EQ(take.frames, 1u);
  std::vector<RigTForm> at;
  take.sample(3.0, at);
  EXPECT_NEAR(at[0].apply_to_vector(Vec3(1, 0, 0)).y, 1.0, 1e-12);  // 90 degrees about z
}

// Every joint's world position at `frames`, as three.js's BVHLoader reads the file
// (tools/mocap/three_bvh_positions.mjs), against ours, to 1e-5 of the skeleton's size (three.js computes in single
// precision).
void expect_three_js_agrees(const std::string& path, const std::vector<std::size_t>& frames) {
  const std::string out =
      std::string(KEYFRAMER_TEST_OUTPUT_DIR) + "/three_bvh_" + std::filesystem::path(path).stem().string() + ".json";
  std::filesystem::create_directories(KEYFRAMER_TEST_OUTPUT_DIR);
  std::vector<std::string> argv{"node", std::string(KEYFRAMER_SOURCE_DIR) + "/tools/mocap/three_bvh_positions.mjs",
                                path, out};
  for (const std::size_t f : frames) argv.push_back(std::to_string(f));
  ChildProcess node(argv);
  const std::string failed = node.finish();
  ASSERT_EQ(failed, "") << "three.js did not read " << path;
  const nlohmann::json three = nlohmann::json::parse(read_file(out));
  const MotionTake take = parse_bvh(read_file(path), path);
  ASSERT_EQ(three["joints"].size(), take.joints.size());
  std::vector<RigTForm> world;
  take.world(take.rest(), world);
  double lo = 1e300, hi = -1e300;
  for (const RigTForm& w : world) lo = std::min(lo, w.t.y), hi = std::max(hi, w.t.y);
  const double size = hi - lo;
  ASSERT_GT(size, 0.0);
  double worst = 0;
  for (const std::size_t f : frames) {
    std::vector<RigTForm> local(take.joints.size());
    for (std::size_t j = 0; j < local.size(); ++j) local[j] = take.local(f, j);
    take.world(local, world);
    const auto& at = three["frames"][std::to_string(f)];
    for (std::size_t j = 0; j < take.joints.size(); ++j) {
      EXPECT_EQ(three["joints"][j].get<std::string>(), take.joints[j].name);
      const Vec3 p(at[j][0].get<double>(), at[j][1].get<double>(), at[j][2].get<double>());
      worst = std::max(worst, glm::length(p - world[j].t));
      EXPECT_LT(glm::length(p - world[j].t), 1e-5 * size) << take.joints[j].name << " at frame " << f;
    }
  }
  ::testing::Test::RecordProperty("largest_difference", std::to_string(worst));
}

TEST(Bvh, ThreeJsReadsTheShippedWalkWithEveryJointWhereWeDo) {
  expect_three_js_agrees(std::string(KEYFRAMER_SOURCE_DIR) + "/assets/motion/cmu_walk.bvh", {0, 1, 77, 150, 264});
}

TEST(Bvh, ThreeJsReadsEveryRotationOrderWithEveryJointWhereWeDo) {
  std::mt19937_64 rng(99);
  const auto joints = reference_skeleton();
  const std::string path = std::string(KEYFRAMER_TEST_OUTPUT_DIR) + "/rotation_orders.bvh";
  std::filesystem::create_directories(KEYFRAMER_TEST_OUTPUT_DIR);
  write_file_atomically(path, bvh_text(joints, random_frames(joints, 4, rng), 1.0 / 30));
  expect_three_js_agrees(path, {0, 1, 2, 3});
}

// assimp reads BVH too (token by token, in single precision, without the line of an error: so not in the product);
// as a third reader it puts every joint of the shipped walk where we do, to 1e-5 of the skeleton's size, but for
// one difference: its root's position keys are the position channels alone, without the root's OFFSET (the BVH
// convention, three.js's and ours, adds them), so here the OFFSET is added back.
TEST(Bvh, AssimpReadsTheShippedWalkWithEveryJointWhereWeDo) {
  const std::string path = std::string(KEYFRAMER_SOURCE_DIR) + "/assets/motion/cmu_walk.bvh";
  const std::string text = read_file(path);
  const MotionTake take = parse_bvh(text, path);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFileFromMemory(text.data(), text.size(), 0, "bvh");
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumAnimations, 1u);
  const aiAnimation& anim = *scene->mAnimations[0];
  EXPECT_EQ(anim.mNumChannels, take.joints.size());
  std::map<std::string, const aiNodeAnim*> channel;
  for (unsigned c = 0; c < anim.mNumChannels; ++c) channel[anim.mChannels[c]->mNodeName.C_Str()] = anim.mChannels[c];
  std::vector<RigTForm> world;
  take.world(take.rest(), world);
  const double size = 35.0;  // the walk's skeleton: about 35 units from the toes to the head's End Site
  for (const std::size_t f : {std::size_t{0}, std::size_t{100}, std::size_t{264}}) {
    std::vector<RigTForm> local(take.joints.size());
    for (std::size_t j = 0; j < local.size(); ++j) local[j] = take.local(f, j);
    take.world(local, world);
    // assimp's: each joint's keys at frame f, composed down its nodes.
    std::map<const aiNode*, aiMatrix4x4> placed;
    std::vector<const aiNode*> todo{scene->mRootNode};
    std::size_t checked = 0;
    while (!todo.empty()) {
      const aiNode* n = todo.back();
      todo.pop_back();
      aiMatrix4x4 m = n->mTransformation;
      const auto it = channel.find(n->mName.C_Str());
      if (it != channel.end()) {
        const aiNodeAnim& ch = *it->second;
        ASSERT_GT(ch.mNumRotationKeys, f);
        aiVector3D p = ch.mPositionKeys[ch.mNumPositionKeys > f ? f : 0].mValue;
        if (take.joints[0].name == n->mName.C_Str()) {
          const Vec3& o = take.joints[0].rest.t;
          EXPECT_GT(glm::length(o), 1.0);  // the walk's root OFFSET is its height: what assimp leaves out
          p += aiVector3D(static_cast<float>(o.x), static_cast<float>(o.y), static_cast<float>(o.z));
        }
        m = aiMatrix4x4(aiVector3D(1, 1, 1), ch.mRotationKeys[f].mValue, p);
      }
      placed[n] = n->mParent ? placed[n->mParent] * m : m;
      for (unsigned i = 0; i < n->mNumChildren; ++i) todo.push_back(n->mChildren[i]);
      for (std::size_t j = 0; j < take.joints.size(); ++j) {
        if (take.joints[j].name != n->mName.C_Str()) continue;
        const aiMatrix4x4& w = placed[n];
        EXPECT_LT(glm::length(Vec3(w.a4, w.b4, w.c4) - world[j].t), 1e-5 * size)
            << take.joints[j].name << " frame " << f;
        ++checked;
      }
    }
    EXPECT_EQ(checked, take.joints.size());
  }
}

std::string error_of(const std::string& text) {
  try {
    parse_bvh(text, "bad.bvh");
  } catch (const MotionFileError& e) {
    return e.what();
  }
  return "(read without a word)";
}

const char* kHead = "HIERARCHY\nROOT hips\n{\n OFFSET 0 0 0\n";  // lines 1 to 4

TEST(Bvh, EveryErrorIsOneLineNamingTheFileAndTheLine) {
  const std::string tail = "}\nMOTION\nFrames: 1\nFrame Time: 0.01\n";
  const std::string good = std::string(kHead) + " CHANNELS 3 Xrotation Yrotation Zrotation\n" + tail + "1 2 3\n";
  EXPECT_EQ(error_of(good), "(read without a word)");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"HIERARCHY\nROOT hips\n OFFSET 0 0 0\n", "bad.bvh:3: expected '{' after ROOT hips, found 'OFFSET'"},
      {"HIERARCY\n", "bad.bvh:1: expected HIERARCHY, found 'HIERARCY'"},
      {std::string(kHead) + " CHANNELS 3 Xrotation Yrotation\n" + tail + "1 2\n",
       "bad.bvh:5: CHANNELS of hips says 3 but names 2"},
      {std::string(kHead) + " CHANNELS 2 Xrotation Xrotation\n" + tail + "1 2\n",
       "bad.bvh:5: CHANNELS of hips names Xrotation twice"},
      {std::string(kHead) + " CHANNELS 1 Xrotaton\n" + tail + "1\n",
       "bad.bvh:5: CHANNELS of hips: unknown channel 'Xrotaton' (Xposition, Yposition, Zposition, Xrotation, "
       "Yrotation or Zrotation)"},
      {std::string(kHead) + " CHANNELS 3 Xrotation Yrotation Zrotation\n" + tail + "1 2\n",
       "bad.bvh:10: frame 0 has 2 numbers, CHANNELS name 3"},
      {std::string(kHead) + " CHANNELS 3 Xrotation Yrotation Zrotation\n" + tail + "1 nan 3\n",
       "bad.bvh:10: number 2 'nan' is not a finite number"},
      {std::string(kHead) + " CHANNELS 3 Xrotation Yrotation Zrotation\n" + tail + "1 2 -inf\n",
       "bad.bvh:10: number 3 '-inf' is not a finite number"},
      {std::string(kHead) + " CHANNELS 3 Xrotation Yrotation Zrotation\n" + tail + "1 2 1e999\n",
       "bad.bvh:10: number 3 '1e999' is not a finite number"},
      {std::string(kHead) + " CHANNELS 3 Xrotation Yrotation Zrotation\n" + tail + "1 2 x\n",
       "bad.bvh:10: number 3 'x' is not a number"},
      {std::string(kHead) + " CHANNELS 3 Xrotation Yrotation Zrotation\n" + tail + "1 2 3\n4 5 6\n",
       "bad.bvh:11: Frames says 1 (line 8) but 2 frame lines follow"},
      {std::string(kHead) +
           " CHANNELS 3 Xrotation Yrotation Zrotation\n}\nMOTION\nFrames: 3\nFrame Time: 0.01\n1 2 3\n",
       "bad.bvh:10: Frames says 3 (line 8) but 1 frame line follows"},
      {std::string(kHead) + " CHANNELS 3 Xrotation Yrotation Zrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0\n1 2 3\n",
       "bad.bvh:9: Frame Time 0 is not above 0"},
      {std::string(kHead) +
           " CHANNELS 3 Xrotation Yrotation Zrotation\n}\nMOTION\nFrames: 1\nFrame Time: -0.1\n1 2 3\n",
       "bad.bvh:9: Frame Time -0.1 is not above 0"},
      {std::string(kHead) + " CHANNELS 0\n}\nMOTION\nFrames: 0\nFrame Time: 0.1\n",
       "bad.bvh:8: Frames: '0' is not a count of at least 1"},
      {std::string(kHead) + " CHANNELS 0\n JOINT\n", "bad.bvh:6: JOINT needs a name"},
      {std::string(kHead) + " CHANNELS 0\n End Site\n {\n OFFSET 1 2\n",
       "bad.bvh:8: OFFSET of End Site needs three numbers, found 2"},
      {std::string(kHead) + " CHANNELS 0\n", "bad.bvh:5: expected JOINT, End Site or '}', found the end of the file"},
      {std::string(kHead) + " CHANNELS 0\n}\n", "bad.bvh:6: expected MOTION, found the end of the file"},
      {std::string(kHead) + " CHANNELS 7 a\n", "bad.bvh:5: CHANNELS of hips: '7' is not a count from 0 to 6"},
  };
  for (const auto& [text, want] : cases) EXPECT_EQ(error_of(text), want) << text;
  // Nesting needs no stack: 20,000 joints one inside the other are refused by their count, at the 10,000th JOINT.
  std::string deep = "HIERARCHY\nROOT j\n{\nOFFSET 0 0 0\n";
  for (int i = 0; i < 20'000; ++i) deep += "JOINT j\n{\nOFFSET 0 1 0\n";
  EXPECT_EQ(error_of(deep), "bad.bvh:30002: more than 10000 joints");
}

}  // namespace
}  // namespace kf
