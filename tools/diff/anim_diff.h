#pragma once
// Two animations compared pose by pose (keyframer-diff): both evaluated at every playback step as playback shows
// them (their own S, timing, eases and interpolation; the shorter one holds its last pose), or at keyframes only;
// per node the largest rotation and position difference of its local RBT, and the first step past tolerance.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/anim/animation_file.h"

namespace kf {

struct DiffOptions {
  double tolerance_deg = 1e-3;
  double tolerance_pos = 1e-5;
  bool keys = false;  // keyframes 0 .. n-1 only
};

struct NodeDiff {
  std::string name;
  double max_rotation_deg = 0;
  double max_position = 0;
  std::optional<std::int64_t> first_past;  // the first step (or keyframe) past tolerance
};

// A key (a node's, at the step of a shown keyframe) that one file has and the other has not: files that key each
// node at its own times may play alike and still be keyed differently.
struct KeyOnlyIn {
  std::string node;
  std::int64_t step = 0;
  char file = 'A';  // 'A' or 'B': the one that has it
};

struct AnimationDiff {
  std::int64_t compared = 0;  // steps (or keyframes) compared
  std::string mismatch;       // non-empty when they cannot be compared pose by pose (keyframe counts differ)
  std::vector<NodeDiff> nodes;
  std::vector<KeyOnlyIn> keys_only;  // by node, then step; what the poses say is unaffected (within())
  bool within() const;
};

// Both need at least 4 keyframes (throws std::invalid_argument saying which does not).
AnimationDiff diff_animations(const Animation& a, const Animation& b, const std::vector<std::string>& nodes,
                              const DiffOptions& options);
// A table for a CI log, and the same as JSON for machines.
std::string diff_table(const AnimationDiff& diff, const DiffOptions& options);
std::string diff_json(const AnimationDiff& diff, const DiffOptions& options);

}  // namespace kf
