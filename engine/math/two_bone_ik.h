#pragma once
// Two-bone IK with a pole (docs/manual.md, "Posing by the end"): pure maths on world transforms. A chain is a root
// joint A, a mid joint B and an end point C (B hangs from A, C from B); given a target T and a pole P (the way the
// knee should point), it returns new world rotations of A and B that bring C to T, or as near as the bones reach.
#include "engine/math/rigtform.h"

namespace kf {

struct TwoBoneChain {
  Vec3 a, b, c;  // world positions: A, B, and the end point C
  Quat ra, rb;   // world rotations of A and B
};

struct TwoBonePose {
  Quat ra, rb;  // the new world rotations of A and B (their positions, and so the bone lengths, unchanged)
  Vec3 end;     // where the end point now is
};

// The pole at the start of a drag: the part of B - A perpendicular to C - A; on a straight chain (no such part),
// the part of B's local +z axis (in world) perpendicular to C - A; zero when neither exists.
Vec3 chain_pole(const TwoBoneChain& chain);

// The three steps: bend B about the normal of the plane of A, C and P until the angle at B is the one that puts C
// at distance d = |T - A| (clamped to [|a - b|, a + b]) from A, with B on P's side of the line from A to C; aim A so
// that C - A points at T; turn A about T - A so that the knee points along P. No NaN for any input: a target at A,
// on the chain's line or out of reach gives a defined pose (out of reach: the chain straight at T).
TwoBonePose solve_two_bone(const TwoBoneChain& chain, const Vec3& target, const Vec3& pole);

}  // namespace kf
