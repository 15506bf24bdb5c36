#include "tools/diff/anim_diff.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <tuple>

#include "engine/runtime/animation_snapshot.h"
#include "engine/runtime/playback_clock.h"
#include "engine/runtime/sampler.h"
#include "engine/runtime/segment_timing.h"

namespace kf {

namespace {

// A file's playback: the snapshot and timing, and one pose buffer that every step is sampled into.
struct Player {
  SegmentTiming timing;
  AnimationSnapshot snap;
  Frame pose;
  Sampler sampler{snap, timing};  // steps in order find their segment at once
  Player(const Player&) = delete;
  Player(const Animation& a, const char* which)
      : timing(a.keyframes.size(), a.timing, a.steps_per_segment.value_or(PlaybackClock::kDefaultStepsPerSegment)),
        snap(a.keyframes, a.interpolation, timing, a.rest) {
    if (!snap.playable()) {
      throw std::invalid_argument(std::string(which) + " has " + std::to_string(a.keyframes.size()) +
                                  " keyframes; comparing playback needs at least 4");
    }
  }
  const Frame& at_step(std::int64_t k) {
    pose.resize(snap.nodes());
    sampler.sample_step(k, pose);
    return pose;
  }
};

double degrees_between(const Quat& a, const Quat& b) {
  return glm::degrees(2.0 * std::acos(std::min(1.0, std::abs(glm::dot(a, b)))));
}

}  // namespace

bool AnimationDiff::within() const {
  if (!mismatch.empty()) return false;
  return std::none_of(nodes.begin(), nodes.end(), [](const NodeDiff& n) { return n.first_past.has_value(); });
}

AnimationDiff diff_animations(const Animation& a, const Animation& b, const std::vector<std::string>& nodes,
                              const DiffOptions& options) {
  Player pa(a, "A"), pb(b, "B");
  AnimationDiff d;
  for (const std::string& name : nodes) d.nodes.push_back({name, 0, 0, std::nullopt});
  // The keys each has, per node: the steps of the shown keyframes that hold one.
  const auto keyed_steps = [](const Player& p, std::size_t node) {
    std::vector<std::int64_t> out;
    for (int j = 0; j < p.snap.n(); ++j) {
      if (p.snap.has_key(j, node)) out.push_back(p.timing.keyframe_step(j));
    }
    return out;
  };
  for (std::size_t r = 0; r < nodes.size(); ++r) {
    const std::vector<std::int64_t> in_a = keyed_steps(pa, r), in_b = keyed_steps(pb, r);
    std::vector<KeyOnlyIn> only;
    for (const auto& [mine, theirs, file] : {std::tuple(&in_a, &in_b, 'A'), std::tuple(&in_b, &in_a, 'B')}) {
      for (const std::int64_t k : *mine) {
        if (!std::binary_search(theirs->begin(), theirs->end(), k)) only.push_back({nodes[r], k, file});
      }
    }
    std::stable_sort(only.begin(), only.end(), [](const KeyOnlyIn& x, const KeyOnlyIn& y) { return x.step < y.step; });
    d.keys_only.insert(d.keys_only.end(), only.begin(), only.end());
  }
  auto compare = [&](std::int64_t at, const Frame& fa, const Frame& fb) {
    for (std::size_t r = 0; r < d.nodes.size(); ++r) {
      NodeDiff& n = d.nodes[r];
      const double rot = degrees_between(fa[r].r, fb[r].r);
      const double pos = glm::length(fa[r].t - fb[r].t);
      n.max_rotation_deg = std::max(n.max_rotation_deg, rot);
      n.max_position = std::max(n.max_position, pos);
      if (!n.first_past && (rot > options.tolerance_deg || pos > options.tolerance_pos)) n.first_past = at;
    }
  };
  if (options.keys) {
    if (pa.snap.n() != pb.snap.n()) {
      d.mismatch = "A has " + std::to_string(pa.snap.n()) + " shown keyframes, B has " + std::to_string(pb.snap.n());
      return d;
    }
    for (int j = 0; j < pa.snap.n(); ++j) compare(j, pa.snap.keyframe(j), pb.snap.keyframe(j));
    d.compared = pa.snap.n();
    return d;
  }
  const std::int64_t last = std::max(pa.timing.last_step(), pb.timing.last_step());
  for (std::int64_t k = 0; k <= last; ++k) compare(k, pa.at_step(k), pb.at_step(k));  // t_at clamps at the end
  d.compared = last + 1;
  if (pa.timing.last_step() != pb.timing.last_step()) {
    d.mismatch = "A ends at step " + std::to_string(pa.timing.last_step()) + ", B at step " +
                 std::to_string(pb.timing.last_step());
  }
  return d;
}

std::string diff_table(const AnimationDiff& d, const DiffOptions& o) {
  std::string out;
  char line[160];
  std::snprintf(line, sizeof line, "%-24s %14s %14s  %s\n", "node", "max rot (deg)", "max pos",
                o.keys ? "first keyframe past" : "first step past");
  out += line;
  std::size_t past = 0;
  for (const NodeDiff& n : d.nodes) {
    past += n.first_past ? std::size_t{1} : std::size_t{0};
    std::snprintf(line, sizeof line, "%-24s %14.6g %14.6g  %s\n", n.name.c_str(), n.max_rotation_deg, n.max_position,
                  n.first_past ? std::to_string(*n.first_past).c_str() : "-");
    out += line;
  }
  char tol[96];
  std::snprintf(tol, sizeof tol, "%g deg, %g", o.tolerance_deg, o.tolerance_pos);
  if (!d.mismatch.empty()) out += "differ: " + d.mismatch + "\n";
  for (const KeyOnlyIn& k : d.keys_only) {
    out += "key " + k.node + " at step " + std::to_string(k.step) + ": only in " + k.file + "\n";
  }
  out += (d.within() ? "within tolerance: " : "past tolerance: ") + std::to_string(past) + " of " +
         std::to_string(d.nodes.size()) + " nodes differ by more than " + tol + " over " + std::to_string(d.compared) +
         (o.keys ? " keyframes" : " steps") + "\n";
  return out;
}

std::string diff_json(const AnimationDiff& d, const DiffOptions& o) {
  nlohmann::json j = {{"within_tolerance", d.within()},       {"compared", d.compared},
                      {"unit", o.keys ? "keyframe" : "step"}, {"tolerance_deg", o.tolerance_deg},
                      {"tolerance_pos", o.tolerance_pos},     {"nodes", nlohmann::json::array()}};
  if (!d.mismatch.empty()) j["mismatch"] = d.mismatch;
  j["keys_only"] = nlohmann::json::array();
  for (const KeyOnlyIn& k : d.keys_only) {
    j["keys_only"].push_back({{"node", k.node}, {"step", k.step}, {"only_in", std::string(1, k.file)}});
  }
  for (const NodeDiff& n : d.nodes) {
    j["nodes"].push_back({{"name", n.name},
                          {"max_rotation_deg", n.max_rotation_deg},
                          {"max_position", n.max_position},
                          {"first_past", n.first_past ? nlohmann::json(*n.first_past) : nlohmann::json(nullptr)}});
  }
  return j.dump(1) + "\n";
}

}  // namespace kf
