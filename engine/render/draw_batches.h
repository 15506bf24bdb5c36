#pragma once
// Instanced drawing's bookkeeping: a list of draws, each with a key (a robot's shape kind, a mesh's primitive), laid
// out as batches of one key, so that each batch is one instanced draw whose instances are consecutive in the
// instance buffer. No allocation once the scratch arrays have grown to the frame's size.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace kf {

struct DrawBatch {
  std::uint32_t key = 0;
  std::uint32_t first = 0;  // the batch's first instance
  std::uint32_t count = 0;
  bool operator==(const DrawBatch&) const = default;
};

class DrawBatches {
 public:
  // Lays out `count` draws (key(i) < key_count) from instance `next` on, calls emit(i, instance) once for each,
  // and returns the batches in the order they are to be drawn; `next` moves past them.
  // Grouped: one batch a key, keys in the order they first appear, and within a batch the list's order (opaque
  // draws: the depth test decides, and a tie goes to the earlier draw of a kind as before).
  // In order: one batch for each run of one key, so that what is drawn later is still drawn later (blended
  // ghosts, whose order shows).
  template <typename Key, typename Emit>
  const std::vector<DrawBatch>& lay_out(std::size_t count, std::size_t key_count, bool in_order, std::uint32_t& next,
                                        Key key, Emit emit) {
    batches_.clear();
    if (in_order) {
      for (std::size_t i = 0; i < count;) {
        const std::uint32_t k = key(i);
        DrawBatch b{k, next, 0};
        for (; i < count && key(i) == k; ++i, ++b.count) emit(i, next++);
        batches_.push_back(b);
      }
      return batches_;
    }
    constexpr std::uint32_t kUnseen = UINT32_MAX;
    slot_.assign(key_count, kUnseen);  // first the batch of each key, then the next instance of its batch
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint32_t k = key(i);
      if (slot_[k] == kUnseen) {
        slot_[k] = static_cast<std::uint32_t>(batches_.size());
        batches_.push_back({k, 0, 0});
      }
      ++batches_[slot_[k]].count;
    }
    for (DrawBatch& b : batches_) {
      b.first = next;
      slot_[b.key] = next;
      next += b.count;
    }
    for (std::size_t i = 0; i < count; ++i) emit(i, slot_[key(i)]++);
    return batches_;
  }

 private:
  std::vector<DrawBatch> batches_;
  std::vector<std::uint32_t> slot_;
};

}  // namespace kf
