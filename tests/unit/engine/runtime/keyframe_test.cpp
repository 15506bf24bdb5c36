// A keyframe holds only the keys it holds (docs/manual.md, "Keys of one node at a time"): what it reads back is the
// slot per node it was made from, bit for bit; one that holds every node is laid out as a Frame; and a list with
// gaps, in the list and in the snapshot playback samples, takes memory in proportion to its keys, not to its
// keyframes times its nodes.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "engine/anim/keyframe_list.h"
#include "engine/runtime/animation_snapshot.h"
#include "engine/runtime/sampler.h"
#include "test_util.h"

namespace kf {
namespace {

RigTForm random_key(std::mt19937_64& rng) { return {test::random_vec(rng), test::random_unit_quat(rng)}; }

// `keyframes` of `nodes` slots, each node keyed with probability `fraction` (node j % nodes always, so that no
// keyframe is empty and every node has keys).
std::vector<Frame> random_slots(std::size_t keyframes, std::size_t nodes, double fraction, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Frame> out;
  for (std::size_t j = 0; j < keyframes; ++j) {
    Frame f(nodes, kNoKey);
    for (std::size_t node = 0; node < nodes; ++node) {
      if (node == j % nodes || u(rng) < fraction) f[node] = random_key(rng);
    }
    out.push_back(std::move(f));
  }
  return out;
}

bool same_bits(const Frame& a, const Frame& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(RigTForm)) == 0;
}

TEST(Keyframe, ReadsBackTheSlotsItWasMadeFrom) {
  for (const double fraction : {0.0, 0.3, 1.0}) {
    for (const Frame& slots : random_slots(20, 9, fraction, 5)) {
      const Keyframe k(slots);
      EXPECT_EQ(k.size(), 9u);
      EXPECT_EQ(k.key_count(), key_count(slots));
      EXPECT_EQ(k.holds_every_node(), holds_every_node(slots));
      EXPECT_TRUE(same_bits(k.frame(), slots));
      for (std::size_t node = 0; node < 9; ++node) {
        EXPECT_EQ(k.has(node), is_key(slots[node]));
        EXPECT_EQ(std::memcmp(&k[node], &slots[node], sizeof(RigTForm)), 0) << node;
      }
      for (std::size_t i = 0; i < k.key_count(); ++i) {
        EXPECT_EQ(k.key_value(i), slots[k.key_node(i)]);
        if (i > 0) {
          EXPECT_LT(k.key_node(i - 1), k.key_node(i));  // node order
        }
      }
    }
  }
  EXPECT_THROW((void)Keyframe(Frame(3))[3], std::out_of_range);
}

TEST(Keyframe, SetAddsReplacesAndTakesOutKeys) {
  std::mt19937_64 rng(8);
  Frame slots(6);
  for (RigTForm& r : slots) r = random_key(rng);
  Keyframe k(slots);
  ASSERT_TRUE(k.holds_every_node());
  k.set(2, kNoKey);  // the first node left out
  slots[2] = kNoKey;
  EXPECT_FALSE(k.holds_every_node());
  EXPECT_EQ(k.key_count(), 5u);
  EXPECT_TRUE(same_bits(k.frame(), slots));
  k.set(5, kNoKey), k.set(0, kNoKey);
  slots[5] = slots[0] = kNoKey;
  const RigTForm changed = random_key(rng);
  k.set(3, changed);  // a key replaced
  slots[3] = changed;
  EXPECT_TRUE(same_bits(k.frame(), slots));
  EXPECT_EQ(k.key_count(), 3u);
  for (const std::size_t node : {0u, 2u, 5u}) {  // every node keyed again: laid out as a Frame
    slots[node] = random_key(rng);
    k.set(node, slots[node]);
  }
  EXPECT_TRUE(k.holds_every_node());
  EXPECT_EQ(k, Keyframe(slots));
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(k.key_node(i), i);
  EXPECT_EQ(k.bytes(), 6 * sizeof(RigTForm));  // nothing beside the keys
  k.set(1, kNoKey);
  k.set(1, kNoKey);  // taking out a key it does not hold changes nothing
  EXPECT_EQ(k.key_count(), 5u);
}

// The list (200 nodes, each keyed in about a tenth of the keyframes), at a tenth of its length: the list and
// the snapshot each hold at most 0.2x what the same keyframes hold with every node keyed.
TEST(Keyframe, AListWithGapsTakesMemoryInProportionToItsKeys) {
  constexpr std::size_t kNodes = 200, kKeyframes = 1000;
  const std::vector<Frame> gapped = random_slots(kKeyframes, kNodes, 0.1, 11);
  const std::vector<Frame> dense = random_slots(kKeyframes, kNodes, 1.0, 11);
  std::size_t keys = 0;
  for (const Frame& f : gapped) keys += key_count(f);
  KeyframeList sparse_list, dense_list;
  std::vector<Frame> a = gapped, b = dense;
  std::vector<Keyframe> ka = keyframes_of(a), kb = keyframes_of(b);
  sparse_list.swap_all(ka);
  dense_list.swap_all(kb);
  const double list_ratio = static_cast<double>(sparse_list.bytes()) / static_cast<double>(dense_list.bytes());
  EXPECT_GE(dense_list.bytes(), kNodes * kKeyframes * sizeof(RigTForm));
  EXPECT_LE(list_ratio, 0.2) << sparse_list.bytes() << " against " << dense_list.bytes();
  // About a key's RBT and its node's index a key.
  EXPECT_LE(sparse_list.bytes(), keys * (sizeof(RigTForm) + sizeof(std::uint32_t)) + kKeyframes * 128);

  const SegmentTiming timing(kKeyframes, {}, 10);
  const Frame rest(kNodes);
  const AnimationSnapshot sparse_snap(sparse_list.frames(), Interpolation::linear, timing, rest);
  const AnimationSnapshot dense_snap(dense_list.frames(), Interpolation::linear, timing, rest);
  ASSERT_TRUE(sparse_snap.has_gaps());
  ASSERT_FALSE(dense_snap.has_gaps());
  EXPECT_GE(dense_snap.bytes(), kNodes * kKeyframes * sizeof(RigTForm));
  EXPECT_LE(static_cast<double>(sparse_snap.bytes()) / static_cast<double>(dense_snap.bytes()), 0.2)
      << sparse_snap.bytes() << " against " << dense_snap.bytes();
  // The snapshot's keyframes are still the poses shown there: each key where the keyframe holds one.
  for (const int j : {-1, 0, 17, 998}) {
    const Frame shown = sparse_snap.keyframe(j);
    const Frame& slots = gapped[static_cast<std::size_t>(j + 1)];
    for (std::size_t node = 0; node < kNodes; ++node) {
      ASSERT_TRUE(is_key(shown[node]));
      if (is_key(slots[node])) {
        EXPECT_EQ(shown[node], slots[node]) << j << " " << node;
      }
    }
  }
}

// A scrub of a list with gaps through the snapshot (frame_at) gives what the one Sampler gives (sample_t), bit for
// bit: the nodes without gaps at t, the others from their own keys at step_of(t).
TEST(Keyframe, TheSnapshotsScrubIsTheSamplers) {
  const std::vector<Frame> slots = random_slots(12, 7, 0.4, 21);
  std::vector<KeyTiming> own(12);
  own[3].steps = 4, own[5].ease = Ease::in_out, own[7].steps = 31;
  const SegmentTiming timing(12, own, 10);
  const Frame rest(7);
  for (const Interpolation mode : {Interpolation::linear, Interpolation::catmull_rom}) {
    const AnimationSnapshot snap(slots, mode, timing, rest);
    ASSERT_TRUE(snap.has_gaps());
    Sampler sampler(snap, timing);
    Frame pose(7);
    for (double t = -0.5; t < snap.last_t() + 0.5; t += 0.137) {
      sampler.sample_t(t, pose);
      EXPECT_TRUE(same_bits(snap.frame_at(t), pose)) << t;
    }
  }
}

}  // namespace
}  // namespace kf
