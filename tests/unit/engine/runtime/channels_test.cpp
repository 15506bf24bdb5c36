// Keys of one node at a time (docs/manual.md, "Keys of one node at a time"): a list whose keyframes leave nodes out,
// played through the one Sampler, against an evaluator of the manual's formulas written here: its own step times
// C_j, its own eases (the named formulas, a Bezier curve solved by bisection), glm's slerp and angle-axis powers
// for the Catmull-Rom control points, and each node's own neighbouring keys. Nothing here calls the engine's
// interpolation. A list without gaps samples bit for bit as it did before keys per node existed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <random>

#include "engine/runtime/animation_snapshot.h"
#include "engine/runtime/sampler.h"
#include "test_util.h"

namespace kf {
namespace {

constexpr std::size_t kNodes = 5;
constexpr int kListSize = 9;  // keyframes -1 .. 7: n = 7 shown
constexpr int kS = 20;

// What the evaluator knows: each keyframe's keys (nothing: no key), its own steps and ease.
struct Model {
  std::vector<std::vector<std::optional<RigTForm>>> keys;  // [list position][node]
  std::vector<KeyTiming> timing;
  Frame rest;
  Interpolation mode = Interpolation::linear;
  int n() const { return kListSize - 2; }
  // C_j by the definition: C_0 = 0, C_{j+1} = C_j + s_j (s_j: keyframe j's steps, else S).
  double step(int j) const {
    double c = 0;
    for (int i = 0; i < j; ++i) c += timing[static_cast<std::size_t>(i + 1)].steps.value_or(kS);
    return c;
  }
  const std::optional<RigTForm>& key(int j, std::size_t node) const {
    return keys[static_cast<std::size_t>(j + 1)][node];
  }
};

double bezier_by_bisection(const BezierEase& c, double a) {
  const auto x = [&](double t) { return 3 * (1 - t) * (1 - t) * t * c.x1 + 3 * (1 - t) * t * t * c.x2 + t * t * t; };
  double lo = 0, hi = 1;
  for (int i = 0; i < 200; ++i) (x(0.5 * (lo + hi)) < a ? lo : hi) = 0.5 * (lo + hi);
  const double t = 0.5 * (lo + hi);
  return 3 * (1 - t) * (1 - t) * t * c.y1 + 3 * (1 - t) * t * t * c.y2 + t * t * t;
}

double ease(const KeyTiming& k, double a) {
  switch (k.ease) {
    case Ease::linear: return a;
    case Ease::in: return a * a;
    case Ease::out: return 1 - (1 - a) * (1 - a);
    case Ease::in_out: return a * a * (3 - 2 * a);
    case Ease::hold: return a < 1 ? 0 : 1;
    case Ease::bezier: return a <= 0 ? 0 : a >= 1 ? 1 : bezier_by_bisection(k.curve, a);
  }
  return a;
}

Quat power(Quat q, double x) {
  if (q.w < 0) q = -q;
  const double angle = glm::angle(q);
  if (angle == 0.0) return Quat(1, 0, 0, 0);
  return glm::angleAxis(angle * x, glm::axis(q));
}

Quat slerp_ref(const Quat& a, const Quat& b, double s) { return power(b * glm::conjugate(a), s) * a; }

RigTForm lerp_ref(const RigTForm& a, const RigTForm& b, double s) {
  return {a.t + (b.t - a.t) * s, slerp_ref(a.r, b.r, s)};
}

RigTForm catmull_rom_ref(const RigTForm& b, const RigTForm& c0, const RigTForm& c1, const RigTForm& a, double s) {
  const Vec3 d = c0.t + (c1.t - b.t) / 6.0, e = c1.t - (a.t - c0.t) / 6.0;
  const double u = 1 - s;
  const Vec3 t = u * u * u * c0.t + 3 * u * u * s * d + 3 * u * s * s * e + s * s * s * c1.t;
  const Quat qd = power(c1.r * glm::conjugate(b.r), 1.0 / 6) * c0.r;
  const Quat qe = power(a.r * glm::conjugate(c0.r), -1.0 / 6) * c1.r;
  const Quat q01 = slerp_ref(c0.r, qd, s), q12 = slerp_ref(qd, qe, s), q23 = slerp_ref(qe, c1.r, s);
  return {t, slerp_ref(slerp_ref(q01, q12, s), slerp_ref(q12, q23, s), s)};
}

// The manual's value of `node` at step k.
RigTForm value(const Model& m, std::size_t node, double k) {
  std::vector<int> all, shown;
  for (int j = -1; j <= m.n(); ++j) {
    if (!m.key(j, node)) continue;
    all.push_back(j);
    if (j >= 0 && j < m.n()) shown.push_back(j);
  }
  if (shown.empty()) return m.rest[node];
  if (k <= m.step(shown.front())) return *m.key(shown.front(), node);
  if (k >= m.step(shown.back())) return *m.key(shown.back(), node);
  std::size_t i = 0;
  while (!(m.step(shown[i]) <= k && k < m.step(shown[i + 1]))) ++i;
  const int j0 = shown[i], j1 = shown[i + 1];
  const double a = ease(m.timing[static_cast<std::size_t>(j0 + 1)], (k - m.step(j0)) / (m.step(j1) - m.step(j0)));
  const RigTForm &c0 = *m.key(j0, node), &c1 = *m.key(j1, node);
  if (m.mode == Interpolation::linear) return lerp_ref(c0, c1, a);
  // The channel's own neighbours, keyframes -1 and n included.
  const auto at = std::find(all.begin(), all.end(), j0) - all.begin();
  const RigTForm& before = at > 0 ? *m.key(all[static_cast<std::size_t>(at - 1)], node) : c0;
  const auto after_at = static_cast<std::size_t>(at + 2);
  const RigTForm& after = after_at < all.size() ? *m.key(all[after_at], node) : c1;
  return catmull_rom_ref(before, c0, c1, after, a);
}

// Node 0 keyed everywhere; node 1 in keyframes -1, 1, 2, 5, 7 (= n); node 2 only in -1 and n (no shown key: its
// rest); node 3 in keyframe 3 alone; node 4 in 0, 4 and 6. Segments: own steps, every named ease, a Bezier curve.
Model gapped_model(Interpolation mode, unsigned seed) {
  std::mt19937_64 rng(seed);
  Model m;
  m.mode = mode;
  const std::vector<std::vector<int>> keyed = {{-1, 0, 1, 2, 3, 4, 5, 6, 7}, {-1, 1, 2, 5, 7}, {-1, 7}, {3}, {0, 4, 6}};
  m.keys.assign(kListSize, std::vector<std::optional<RigTForm>>(kNodes));
  for (std::size_t node = 0; node < kNodes; ++node) {
    Quat q = test::random_unit_quat(rng);
    for (const int j : keyed[node]) {
      q = glm::normalize(quat_from_axis_angle(test::random_vec(rng), 50.0) * q);
      m.keys[static_cast<std::size_t>(j + 1)][node] = RigTForm(test::random_vec(rng), q);
    }
    m.rest.push_back(RigTForm(test::random_vec(rng), test::random_unit_quat(rng)));
  }
  m.timing.assign(kListSize, KeyTiming{});
  m.timing[1] = {7, Ease::in};
  m.timing[2] = {std::nullopt, Ease::out};
  m.timing[3] = {33, Ease::in_out};
  m.timing[4] = {5, Ease::hold};
  m.timing[5] = {std::nullopt, Ease::bezier, BezierEase{0.25, 1.5, 0.6, -0.4}};
  m.timing[6] = {12, Ease::linear};
  return m;
}

std::vector<Frame> frames_of(const Model& m) {
  std::vector<Frame> out;
  for (const auto& row : m.keys) {
    Frame f;
    for (const auto& k : row) f.push_back(k ? *k : kNoKey);
    out.push_back(f);
  }
  return out;
}

void expect_near(const RigTForm& got, const RigTForm& want, const std::string& where) {
  EXPECT_LT(test::max_abs(got.t, want.t), 1e-9) << where;
  EXPECT_LT(test::quat_distance_up_to_sign(got.r, want.r), 1e-9) << where;
}

void check_against_reference(Interpolation mode, unsigned seed) {
  const Model m = gapped_model(mode, seed);
  const SegmentTiming timing(kListSize, m.timing, kS);
  const AnimationSnapshot snap(frames_of(m), mode, timing, m.rest);
  ASSERT_TRUE(snap.has_gaps());
  Sampler sampler(snap, timing);
  Frame pose(kNodes);
  for (std::int64_t k = 0; k <= timing.last_step(); ++k) {
    sampler.sample_step(k, pose);
    for (std::size_t node = 0; node < kNodes; ++node) {
      expect_near(pose[node], value(m, node, static_cast<double>(k)),
                  "node " + std::to_string(node) + " step " + std::to_string(k));
    }
  }
  // Each keyframe holds every node's value there: at a shown one the channel's at C_j; at -1 and n a node without a
  // key takes its first or last key, or its rest when it has none.
  for (int j = 0; j < m.n(); ++j) {
    const Frame f = snap.keyframe(j);
    for (std::size_t node = 0; node < kNodes; ++node) {
      expect_near(f[node], value(m, node, m.step(j)),
                  "keyframe " + std::to_string(j) + " node " + std::to_string(node));
    }
  }
  EXPECT_EQ(snap.keyframe(-1)[3], *m.key(3, 3));  // node 3's first (and only) key
  EXPECT_EQ(snap.keyframe(-1)[4], *m.key(0, 4));
  EXPECT_EQ(snap.keyframe(m.n())[4], *m.key(6, 4));
  EXPECT_EQ(snap.keyframe(m.n())[2], *m.key(m.n(), 2));  // its own key there
  EXPECT_TRUE(snap.has_key(3, 3));
  EXPECT_FALSE(snap.has_key(2, 3));
  EXPECT_TRUE(snap.has_key(2, 0));
}

TEST(Channels, LinearChannelsWithGapsFollowTheManualsFormulas) { check_against_reference(Interpolation::linear, 5); }

TEST(Channels, CatmullRomChannelsUseEachNodesOwnNeighbours) { check_against_reference(Interpolation::catmull_rom, 6); }

// A node that no shown keyframe keys keeps its rest RBT at every step (node 2: keys only in -1 and n).
TEST(Channels, ANodeWithoutShownKeysKeepsItsRest) {
  const Model m = gapped_model(Interpolation::catmull_rom, 7);
  const SegmentTiming timing(kListSize, m.timing, kS);
  const AnimationSnapshot snap(frames_of(m), m.mode, timing, m.rest);
  for (std::int64_t k = 0; k <= timing.last_step(); k += 7) EXPECT_EQ(frame_at_step(snap, timing, k)[2], m.rest[2]);
}

// Every keyframe holding every node: the snapshot made with timing and rest samples bit for bit as the plain one,
// and has no channels.
TEST(Channels, AListWithoutGapsSamplesBitForBitAsBefore) {
  for (const Interpolation mode : {Interpolation::linear, Interpolation::catmull_rom}) {
    Model m = gapped_model(mode, 8);
    std::mt19937_64 rng(9);
    for (auto& row : m.keys) {
      for (auto& k : row) {
        if (!k) k = RigTForm(test::random_vec(rng), test::random_unit_quat(rng));
      }
    }
    const SegmentTiming timing(kListSize, m.timing, kS);
    const AnimationSnapshot plain(frames_of(m), mode);
    const AnimationSnapshot with(frames_of(m), mode, timing, m.rest);
    EXPECT_FALSE(with.has_gaps());
    Sampler a(plain, timing), b(with, timing);
    Frame pa(kNodes), pb(kNodes);
    for (std::int64_t k = 0; k <= timing.last_step(); ++k) {
      a.sample_step(k, pa);
      b.sample_step(k, pb);
      ASSERT_EQ(pa, pb) << "step " << k;
    }
  }
}

// The sampler's cursors (each channel's span of the step before) change nothing: steps backwards and at random
// give what a fresh evaluation gives, bit for bit.
TEST(Channels, CursorsGiveTheSamePoseInAnyOrder) {
  const Model m = gapped_model(Interpolation::catmull_rom, 11);
  const SegmentTiming timing(kListSize, m.timing, kS);
  const AnimationSnapshot snap(frames_of(m), m.mode, timing, m.rest);
  Sampler sampler(snap, timing);
  Frame pose(kNodes);
  std::mt19937_64 rng(12);
  std::vector<std::int64_t> order;
  for (std::int64_t k = timing.last_step(); k >= 0; --k) order.push_back(k);
  for (int i = 0; i < 200; ++i) order.push_back(static_cast<std::int64_t>(rng() % 120));
  for (const std::int64_t k : order) {
    sampler.sample_step(k, pose);
    ASSERT_EQ(std::memcmp(pose.data(), frame_at_step(snap, timing, k).data(), kNodes * sizeof(RigTForm)), 0) << k;
  }
}

// Keyframes that leave nodes out cannot be sampled without their timing: the plain constructor refuses them.
TEST(Channels, GapsWithoutTimingAreRefused) {
  const Model m = gapped_model(Interpolation::linear, 10);
  EXPECT_THROW(AnimationSnapshot(frames_of(m), m.mode), std::logic_error);
}

}  // namespace
}  // namespace kf
