// Instanced drawing's bookkeeping (engine/render/draw_batches.h): the batches and where each draw's instance goes.
#include "engine/render/draw_batches.h"

#include <gtest/gtest.h>

namespace kf {
namespace {

struct Laid {
  std::vector<DrawBatch> batches;
  std::vector<std::uint32_t> slot;  // each draw's instance
  std::uint32_t next = 0;
};

Laid lay_out(const std::vector<std::uint32_t>& keys, std::size_t key_count, bool in_order, std::uint32_t first) {
  DrawBatches b;
  Laid out;
  out.slot.assign(keys.size(), UINT32_MAX);
  out.next = first;
  out.batches = b.lay_out(
      keys.size(), key_count, in_order, out.next, [&](std::size_t i) { return keys[i]; },
      [&](std::size_t i, std::uint32_t instance) {
        EXPECT_EQ(out.slot[i], UINT32_MAX) << "draw " << i << " emitted twice";
        out.slot[i] = instance;
      });
  return out;
}

// Grouped: one batch a key, keys in the order they first appear, each batch's draws in the list's order.
TEST(DrawBatches, GroupedIsOneBatchAKeyInTheOrderKeysFirstAppear) {
  const Laid l = lay_out({1, 0, 1, 2, 0, 1}, 3, false, 10);
  const std::vector<DrawBatch> want = {{1, 10, 3}, {0, 13, 2}, {2, 15, 1}};
  EXPECT_EQ(l.batches, want);
  EXPECT_EQ(l.slot, (std::vector<std::uint32_t>{10, 13, 11, 15, 14, 12}));
  EXPECT_EQ(l.next, 16u);
}

// In order: each run of one key a batch, so that the list's order is the order drawn.
TEST(DrawBatches, InOrderIsOneBatchARun) {
  const Laid l = lay_out({1, 1, 0, 1, 2, 2}, 3, true, 0);
  const std::vector<DrawBatch> want = {{1, 0, 2}, {0, 2, 1}, {1, 3, 1}, {2, 4, 2}};
  EXPECT_EQ(l.batches, want);
  EXPECT_EQ(l.slot, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(l.next, 6u);
}

TEST(DrawBatches, NothingToDrawIsNoBatch) {
  for (const bool in_order : {false, true}) {
    const Laid l = lay_out({}, 3, in_order, 7);
    EXPECT_TRUE(l.batches.empty());
    EXPECT_EQ(l.next, 7u);
  }
}

}  // namespace
}  // namespace kf
