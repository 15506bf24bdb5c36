// The editor's small state types (editor/editor_state.h): a cached value is made once per key and again only when
// the key changes or it is let go; the undo history records, caps, and moves steps between its two sides.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "editor/editor_state.h"

namespace kf {
namespace {

TEST(Cached, MadeOncePerKeyAgainWhenTheKeyChangesOrItIsLetGo) {
  Cached<std::pair<int, int>, std::string> c;
  int made = 0;
  const auto make = [&] { return "value " + std::to_string(++made); };
  EXPECT_EQ(c.last(), nullptr);
  EXPECT_EQ(c.get({1, 2}, make), "value 1");
  EXPECT_EQ(c.get({1, 2}, make), "value 1");  // the same key: kept
  EXPECT_EQ(c.makes(), 1);
  ASSERT_NE(c.find({1, 2}), nullptr);
  EXPECT_EQ(c.find({1, 3}), nullptr);
  EXPECT_EQ(c.get({1, 3}, make), "value 2");  // another key: made again
  EXPECT_EQ(c.find({1, 2}), nullptr);
  c.invalidate();
  EXPECT_EQ(c.last(), nullptr);
  EXPECT_EQ(c.find({1, 3}), nullptr);
  EXPECT_EQ(c.get({1, 3}, make), "value 3");  // let go: made again for the same key
  EXPECT_EQ(c.makes(), 3);
  c.set({7, 7}, "set");
  const std::string* found = c.find({7, 7});
  const std::string* last = c.last();
  ASSERT_TRUE(found && last);
  EXPECT_EQ(*found, "set");
  EXPECT_EQ(last, found);
  EXPECT_EQ(c.makes(), 3);  // set is not a make
}

TEST(History, RecordClearsRedoAndTheOldestGoesPastTheLimit) {
  History<int> h(3);
  using Side = History<int>::Side;
  EXPECT_FALSE(h.take(Side::undo));
  for (int i = 1; i <= 5; ++i) h.record(i);
  EXPECT_EQ(h.depth(), 3u);  // 1 and 2 went
  EXPECT_EQ(h.take(Side::undo), 5);
  h.put_reverse(Side::undo, 50);  // what redoes it
  EXPECT_EQ(h.depth(), 2u);
  EXPECT_EQ(h.take(Side::redo), 50);
  h.put_reverse(Side::redo, 5);  // back on the undo side
  EXPECT_EQ(h.depth(), 3u);
  EXPECT_EQ(h.take(Side::undo), 5);
  h.put_reverse(Side::undo, 50);
  h.record(6);  // a new edit lets the redo side go
  EXPECT_FALSE(h.take(Side::redo));
  EXPECT_EQ(h.take(Side::undo), 6);
  EXPECT_EQ(h.take(Side::undo), 4);
  EXPECT_EQ(h.take(Side::undo), 3);
  EXPECT_FALSE(h.take(Side::undo));
}

}  // namespace
}  // namespace kf
