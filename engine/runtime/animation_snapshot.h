#pragma once
// What playback samples: an indexed snapshot of the keyframes, so the frame at any t costs O(1).
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "engine/runtime/frame.h"
#include "engine/runtime/huge_page_allocator.h"
#include "engine/runtime/segment_timing.h"

namespace kf {

enum class Interpolation { linear, catmull_rom };

// The one spelling of each mode, in files and on command lines ("linear", "catmull_rom"), and its words on screen
// ("linear", "Catmull-Rom").
std::optional<Interpolation> interpolation_from_name(std::string_view name);
const char* interpolation_file_name(Interpolation mode);

// The Catmull-Rom segment from c0 to c1 with outer neighbours `before` and `after`, at alpha in [0, 1].
RigTForm catmull_rom(const RigTForm& before, const RigTForm& c0, const RigTForm& c1, const RigTForm& after,
                     double alpha);

class AnimationSnapshot {
 public:
  AnimationSnapshot() = default;
  // Keyframes that hold every node (one that leaves a node out is refused: std::logic_error).
  explicit AnimationSnapshot(const std::vector<Keyframe>& keyframes, Interpolation mode = Interpolation::linear);
  explicit AnimationSnapshot(const std::vector<Frame>& keyframes, Interpolation mode = Interpolation::linear);
  // Keyframes that may leave nodes out, with the timing they are played with (kept: a copy) and the rest pose (what
  // a node keeps when none of the shown keyframes holds a key of it). The nodes every keyframe keys are held
  // keyframe after keyframe; each node with gaps keeps only its own keys, its channel (docs/manual.md, "Keys of one
  // node at a time"), so the snapshot's memory is in proportion to the keys. keyframe(j) is the pose shown at
  // keyframe j. Keyframes that hold every node give the snapshot the constructor above gives.
  AnimationSnapshot(const std::vector<Keyframe>& keyframes, Interpolation mode, const SegmentTiming& timing,
                    const Frame& rest);
  AnimationSnapshot(const std::vector<Frame>& keyframes, Interpolation mode, const SegmentTiming& timing,
                    const Frame& rest);

  // Keyframes are numbered -1 .. n; the list's first element is -1. Shown t lies in [0, n - 1].
  int n() const { return static_cast<int>(count_) - 2; }
  double last_t() const { return n() - 1; }
  bool playable() const { return count_ >= 4; }
  Interpolation mode() const { return mode_; }
  // RBTs per keyframe: the number of RBT nodes of the scene the keyframes came from.
  std::size_t nodes() const { return per_frame_; }
  // Keyframe `number` in -1 .. n: its keys of the nodes without gaps (full_nodes(), or every node where there are
  // no gaps), in node order.
  std::span<const RigTForm> keyframe_rbts(int number) const { return {key(number), block_}; }
  // The pose shown at keyframe `number` (-1 .. n): a node with gaps where the keyframe holds no key of it takes its
  // channel's value at C_j (at -1 and n, its first or last key; its rest RBT when it has none).
  Frame keyframe(int number) const;

  // The pose at t (clamped to [0, n - 1]) into `out`, memory the caller owns: out.size() must be nodes(). Needs
  // playable(). A node with gaps is sampled from its own keys at step timing.step_of(t) (a scrub's). Allocates nothing,
  // so playback, batch renders and exports sample every step into one buffer.
  void sample(double t, std::span<RigTForm> out) const;
  // The same into a new Frame, for tests and one-off reads.
  Frame frame_at(double t) const;
  // Asks for the memory that frame_at(t) reads for t in segment j and the next one (a hint: no effect on results).
  void prefetch_segment(int j) const;

  // Whether some keyframe leaves a node out; those nodes are sampled from their own keys (sample_channels).
  bool has_gaps() const { return !channels_.empty(); }
  // Each node with gaps at playback step k (a fraction between steps when scrubbing) into out[node], from its own
  // keys: `timing` must be the one the snapshot was made with. `cursors`, when given (a Sampler's, one per
  // channel, any values at first), remembers each channel's span of the step sampled before, so steps in playback
  // order find theirs in a compare or two; the result is the same without it, bit for bit.
  void sample_channels(double k, const SegmentTiming& timing, std::span<RigTForm> out,
                       std::vector<std::uint32_t>* cursors = nullptr) const;
  // The nodes without gaps alone at t, as sample(t, out) gives them (the others are left as they are).
  void sample_full_nodes(double t, std::span<RigTForm> out) const;
  // The heap memory its keys and channels hold (its copy of the timing, a few words a keyframe, aside).
  std::size_t bytes() const;
  std::size_t channel_count() const { return channels_.size(); }
  // Channel i's node, and where step k falls in it: a value it holds there (before its first shown key, after its
  // last, or its rest RBT when it has none), or the span from its key c0 to its next key c1 at eased alpha e (of
  // the keys' own timing). `cursor` as for sample_channels. sample_channels is, in linear mode, lerp(c0, c1, e) or
  // the value held.
  std::size_t channel_node(std::size_t i) const { return channels_[i].node; }
  struct ChannelAt {
    const RigTForm* hold = nullptr;  // the value, when the channel holds one at k
    const RigTForm* c0 = nullptr;    // else the span's two keys
    const RigTForm* c1 = nullptr;
    std::size_t span = 0;  // which span: the index of c0 in the channel's keys
    double e = 0.0;
    // The span's steps [at0, at1) and the keyframe whose ease it has: e is timing.ease_at(key, (k - at0) / (at1 -
    // at0)) for every k in it.
    // In the channel's first span k = at0 is not in it (the first key is held there).
    double at0 = 0.0, at1 = 0.0;
    int key = 0;
    bool first = false;
  };
  ChannelAt channel_at(std::size_t i, double k, const SegmentTiming& timing, std::uint32_t* cursor) const;
  // With gaps somewhere: the nodes every keyframe keys, ascending (without gaps: empty, every node is one).
  const std::vector<std::size_t>& full_nodes() const { return full_nodes_; }
  // Whether keyframe `number` (-1 .. n) holds a key of `node`.
  bool has_key(int number, std::size_t node) const;

 private:
  // (Where every node has gaps the block is empty: key() is then only ever a span of none.)
  const RigTForm* key(int number) const { return rbts_.data() + static_cast<std::size_t>(number + 1) * block_; }
  // Every keyframe into rbts_, frame after frame (each must hold every node, and all of one size).
  void copy_in(const std::vector<Keyframe>& keyframes);

  // The keys of the nodes without gaps in one block, keyframe after keyframe: a sample touches two (or four)
  // contiguous runs.
  std::vector<RigTForm, HugePageAllocator<RigTForm>> rbts_;
  std::size_t per_frame_ = 0;  // nodes
  std::size_t block_ = 0;      // RBTs a keyframe in rbts_: nodes without gaps
  std::size_t count_ = 0;
  Interpolation mode_ = Interpolation::linear;

  // A node some keyframe leaves out: the keyframes (-1 .. n, ascending) that hold its keys, and the RBT it keeps
  // when none of them is shown.
  struct Channel {
    std::size_t node;
    std::vector<int> keys;
    std::vector<RigTForm> values;  // each key's RBT
    RigTForm rest;
    std::size_t first_shown = 0;      // keys[first_shown ..] are the shown ones (keyframes 0 .. n - 1)
    std::vector<double> shown_steps;  // C_j of each shown key, with the timing the snapshot was made with
  };
  std::vector<Channel> channels_;
  std::vector<std::size_t> full_nodes_;   // with gaps somewhere: the nodes every keyframe keys
  std::vector<std::int32_t> channel_of_;  // with gaps somewhere: each node's index in channels_, or -1
  SegmentTiming timing_;                  // with gaps somewhere: the timing it was made with
  ChannelAt channel_at(const Channel& c, double k, const SegmentTiming& timing, std::uint32_t* cursor) const;
  RigTForm channel_value(const Channel& c, double k, const SegmentTiming& timing, std::uint32_t* cursor) const;
};

}  // namespace kf
