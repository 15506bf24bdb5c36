// Two-bone IK (engine/math/two_bone_ik.h) against the rules of docs/manual.md, "Posing by the end", over many
// random chains: the end reaches a reachable target, the bones keep their lengths, the knee stays on the pole's
// side, a straight chain bends towards B's local +z, an unreachable target gets a straight chain pointing at it,
// and degenerate targets give a defined pose.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/gtx/quaternion.hpp>

#include "engine/math/two_bone_ik.h"

namespace kf {
namespace {

struct Moved {
  Vec3 b, c;
};

// Where B and C go when A and B take their new world rotations (A fixed; each bone turns with its joint).
Moved apply(const TwoBoneChain& chain, const TwoBonePose& pose) {
  const Vec3 b = chain.a + (pose.ra * inv(chain.ra)) * (chain.b - chain.a);
  const Vec3 c = b + (pose.rb * inv(chain.rb)) * (chain.c - chain.b);
  return {b, c};
}

Quat random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return glm::normalize(Quat(g(rng), g(rng), g(rng), g(rng)));
}

Vec3 random_vec(std::mt19937& rng, double r) {
  std::uniform_real_distribution<double> u(-r, r);
  return Vec3(u(rng), u(rng), u(rng));
}

bool finite(const Quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

TEST(TwoBoneIk, ReachesAReachableTargetKeepingLengthsAndTheKneeOnThePolesSide) {
  std::mt19937 rng(71);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int round = 0; round < 5000; ++round) {
    TwoBoneChain chain;
    chain.a = random_vec(rng, 3);
    chain.b = chain.a + random_vec(rng, 2);
    chain.c = chain.b + random_vec(rng, 2);
    chain.ra = random_rotation(rng);
    chain.rb = random_rotation(rng);
    const double a = glm::length(chain.b - chain.a), b = glm::length(chain.c - chain.b);
    if (a < 0.05 || b < 0.05) continue;
    // A target at a distance strictly inside the reach, in a random direction.
    const double lo = std::abs(a - b), hi = a + b;
    const double d = lo + (hi - lo) * (0.02 + 0.96 * unit(rng));
    const Vec3 dir = glm::normalize(random_vec(rng, 1) + Vec3(1e-9));
    const Vec3 target = chain.a + d * dir;
    const Vec3 pole = chain_pole(chain);
    const TwoBonePose pose = solve_two_bone(chain, target, pole);
    const Moved m = apply(chain, pose);
    ASSERT_LT(glm::length(m.c - target), 1e-9) << "round " << round;
    ASSERT_LT(glm::length(pose.end - m.c), 1e-9) << "round " << round;
    ASSERT_NEAR(glm::length(m.b - chain.a), a, 1e-12) << "round " << round;
    ASSERT_NEAR(glm::length(m.c - m.b), b, 1e-9) << "round " << round;
    // The knee on the pole's side of the line from A to T (where both have a part off that line).
    const Vec3 axis = glm::normalize(target - chain.a);
    const Vec3 knee = (m.b - chain.a) - glm::dot(m.b - chain.a, axis) * axis;
    const Vec3 want = pole - glm::dot(pole, axis) * axis;
    if (glm::length(knee) > 1e-6 && glm::length(want) > 1e-6) {
      ASSERT_GT(glm::dot(knee, want), 0.0) << "round " << round;
      ++checked;
    }
  }
  EXPECT_GT(checked, 4000);
}

TEST(TwoBoneIk, AStraightChainBendsTowardsBsLocalZ) {
  for (const Quat rb : {Quat(1, 0, 0, 0), glm::normalize(Quat(0.9, 0.4, 0, 0))}) {  // +z world; or tilted about x
    TwoBoneChain chain{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, Quat(1, 0, 0, 0), rb};
    const Vec3 pole = chain_pole(chain);
    const Vec3 z = rb * Vec3(0, 0, 1);
    EXPECT_GT(glm::dot(pole, z), 0.0);
    EXPECT_NEAR(pole.x, 0.0, 1e-12);  // perpendicular to the chain
    const TwoBonePose pose = solve_two_bone(chain, {1.5, 0, 0}, pole);
    const Moved m = apply(chain, pose);
    EXPECT_LT(glm::length(m.c - Vec3(1.5, 0, 0)), 1e-9);
    EXPECT_GT(glm::dot(m.b, z), 0.1) << "the knee went the other way";
  }
}

// A random bent chain and a target beyond its reach in a random direction.
struct OutOfReach {
  TwoBoneChain chain;
  double reach;  // the bones' lengths together
  Vec3 dir;      // from A to the target, unit
  Vec3 target;
};
OutOfReach out_of_reach(std::mt19937& rng) {
  TwoBoneChain chain{random_vec(rng, 1), {}, {}, random_rotation(rng), random_rotation(rng)};
  chain.b = chain.a + random_vec(rng, 1) + Vec3(0.3, 0, 0);
  chain.c = chain.b + random_vec(rng, 1) + Vec3(0, 0.3, 0);
  const double reach = glm::length(chain.b - chain.a) + glm::length(chain.c - chain.b);
  const Vec3 dir = glm::normalize(random_vec(rng, 1) + Vec3(1e-9));
  return {chain, reach, dir, chain.a + (reach * 1.5 + 1.0) * dir};
}

TEST(TwoBoneIk, AnUnreachableTargetGetsAStraightChainPointingAtIt) {
  std::mt19937 rng(73);
  for (int round = 0; round < 500; ++round) {
    const auto [chain, reach, dir, target] = out_of_reach(rng);
    const Moved m = apply(chain, solve_two_bone(chain, target, chain_pole(chain)));
    ASSERT_LT(glm::length(m.c - (chain.a + reach * dir)), 1e-8) << "round " << round;
    // B on the line too, to acos's precision near a straight angle (about the square root of rounding).
    ASSERT_LT(glm::length(glm::cross(m.b - chain.a, dir)), 1e-7) << "round " << round;
  }
}

// An unreachable target straightens the chain; the straight chain has no knee, so it is not turned about its own
// axis to meet the pole. Against the manual's steps written here with glm alone: the lower bone turned straight
// about the normal of the plane of A, C and the pole, then the shortest turn of A onto the target, and nothing
// after (the pole turn used to act on the rounding the bend leaves across the axis, about the square root of
// rounding, and twist the chain by up to a hundredth of a radian).
TEST(TwoBoneIk, AStraightenedChainIsNotTwistedAboutItsAxis) {
  std::mt19937 rng(79);
  const auto perp = [](const Vec3& v, const Vec3& axis) { return v - glm::dot(v, axis) * axis; };
  for (int round = 0; round < 500; ++round) {
    const auto [chain, reach, dir, target] = out_of_reach(rng);
    const Vec3 pole = chain_pole(chain);
    const TwoBonePose got = solve_two_bone(chain, target, pole);
    // The reference: straighten in the plane of A, C and the pole, then aim.
    const Vec3 ac = glm::normalize(chain.c - chain.a);
    const Vec3 n = glm::normalize(glm::cross(ac, glm::normalize(perp(pole, ac))));
    const Vec3 u = chain.a - chain.b, v = chain.c - chain.b;
    const double now = std::atan2(glm::dot(glm::cross(u, v), n), glm::dot(u, v));
    const Quat straighten = glm::angleAxis(M_PI - now, n);
    const Vec3 c_straight = chain.b + straighten * v;
    const Quat aim = glm::rotation(glm::normalize(c_straight - chain.a), dir);
    const Quat want_a = aim * chain.ra, want_b = aim * straighten * chain.rb;
    const double twist_a = 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(got.ra, glm::normalize(want_a)))));
    const double twist_b = 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(got.rb, glm::normalize(want_b)))));
    ASSERT_LT(twist_a, 1e-6) << "round " << round;
    ASSERT_LT(twist_b, 1e-6) << "round " << round;
  }
}

TEST(TwoBoneIk, DegenerateTargetsGiveADefinedPose) {
  const TwoBoneChain bent{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, Quat(1, 0, 0, 0), Quat(1, 0, 0, 0)};
  const TwoBoneChain straight{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, Quat(1, 0, 0, 0), Quat(1, 0, 0, 0)};
  const TwoBoneChain folded{{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, Quat(1, 0, 0, 0), Quat(1, 0, 0, 0)};  // C at A
  for (const TwoBoneChain& chain : {bent, straight, folded}) {
    for (const Vec3& target : {chain.a, Vec3(-3, 0, 0), Vec3(0.5, 0, 0), Vec3(5, 0, 0), chain.c}) {
      for (const Vec3& pole : {chain_pole(chain), Vec3(0, 0, 0), Vec3(1, 0, 0)}) {
        const TwoBonePose pose = solve_two_bone(chain, target, pole);
        ASSERT_TRUE(finite(pose.ra) && finite(pose.rb));
        const Moved m = apply(chain, pose);
        ASSERT_TRUE(std::isfinite(m.c.x) && std::isfinite(m.c.y) && std::isfinite(m.c.z));
        ASSERT_NEAR(glm::length(m.b - chain.a), 1.0, 1e-12);
      }
    }
  }
}

}  // namespace
}  // namespace kf
